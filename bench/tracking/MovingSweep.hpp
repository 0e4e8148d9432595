// The moving sweep (issue 12): rendered 1920x1080 videos of markers that
// drift, move fast, spin, tilt out of plane, zoom, cross the image border,
// appear suddenly or join markers already tracked, clean or with motion
// blur, noise or JPEG. Each scenario's speeds, sizes and paths are drawn
// from a seed, so a run with another seed is material nothing was tuned on.
// Shared by bench/tracking/MovingSweepBench.cpp (the whole sweep) and
// tests/unit/tracking/VideoParityTest.cpp (a sampled subset): they compare
// the video fast path (tracker.video) with a full search of every frame.
//
//   te::moving::Video v = te::moving::makeVideo(te::moving::Scenario::Fast,
//                                                "DICT_4X4_50", 40, 7);
//   te::moving::Renderer r("DICT_4X4_50");
//   for (int i = 0; i < 40; ++i) {
//       cv::Mat img = r.render(v.frames[i], te::moving::Condition::MotionBlur, i);
//       ...
//   }
#pragma once

#include "PhaseSweep.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <opencv2/aruco.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/markers/Dictionary.hpp>
#include <thirdeye/tracking/Tracker.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>
#include <vector>

namespace te::moving {

enum class Scenario {
    Drift,   // slow drift (0.2-1 px per frame), slight turn
    Fast,    // 15-60 px per frame, bouncing off the image edges
    Jerky,   // velocity changing direction every few frames, up to 45 px per frame
    Spin,    // in-plane rotation 3-15 degrees per frame
    Tilt,    // out-of-plane rotation swinging up to 70 degrees
    Zoom,    // side 48 -> 400 px and back, 3-10 % per frame
    Border,  // enters across one image edge, leaves across the other
    Sudden,  // appears and vanishes at random places
    Joining, // two markers tracked, a third appears among them
    Several  // three markers moving fast at once
};
inline const std::vector<Scenario>& allScenarios() {
    static const std::vector<Scenario> all = {
        Scenario::Drift, Scenario::Fast,   Scenario::Jerky,  Scenario::Spin,    Scenario::Tilt,
        Scenario::Zoom,  Scenario::Border, Scenario::Sudden, Scenario::Joining, Scenario::Several};
    return all;
}
inline const char* name(Scenario s) {
    switch (s) {
    case Scenario::Drift:
        return "slow drift";
    case Scenario::Fast:
        return "fast motion";
    case Scenario::Jerky:
        return "jerky motion";
    case Scenario::Spin:
        return "in-plane spin";
    case Scenario::Tilt:
        return "out-of-plane tilt";
    case Scenario::Zoom:
        return "zoom in/out";
    case Scenario::Border:
        return "across the border";
    case Scenario::Sudden:
        return "sudden appearance";
    case Scenario::Joining:
        return "joins tracked markers";
    case Scenario::Several:
        return "three fast markers";
    }
    return "?";
}

enum class Condition { Clean, MotionBlur, Noise4, Jpeg75 };
inline const char* name(Condition c) {
    switch (c) {
    case Condition::Clean:
        return "clean";
    case Condition::MotionBlur:
        return "motion blur";
    case Condition::Noise4:
        return "noise s4";
    case Condition::Jpeg75:
        return "jpeg 75";
    }
    return "?";
}

/// One marker in one frame.
struct State {
    int id = 0;
    cv::Point2d centre;
    double side = 100;                    // px, the black square seen head-on
    double roll = 0;                      // degrees, in the image plane
    double tiltX = 0, tiltY = 0;          // degrees, out of plane (about the marker's x and y)
    cv::Point2d velocity;                 // px per frame (for motion blur)
    std::array<cv::Point2f, 4> corners{}; // OpenCV order, set by finish()
    bool fullyVisible = false;            // all corners 2 px inside the image
};

/// Projects the tilted, rolled square (a pinhole of focal length 1500 px
/// at the marker's distance) and sets the corners and visibility.
inline void finish(State& s, cv::Size image) {
    const double f = 1500, h = s.side / 2;
    const double ax = s.tiltX * CV_PI / 180, ay = s.tiltY * CV_PI / 180, az = s.roll * CV_PI / 180;
    const cv::Matx33d Rx(1, 0, 0, 0, std::cos(ax), -std::sin(ax), 0, std::sin(ax), std::cos(ax));
    const cv::Matx33d Ry(std::cos(ay), 0, std::sin(ay), 0, 1, 0, -std::sin(ay), 0, std::cos(ay));
    const cv::Matx33d Rz(std::cos(az), -std::sin(az), 0, std::sin(az), std::cos(az), 0, 0, 0, 1);
    const cv::Matx33d R = Rz * Ry * Rx;
    const cv::Vec3d local[4] = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
    s.fullyVisible = true;
    for (int k = 0; k < 4; ++k) {
        const cv::Vec3d p = R * local[k];
        const double z = f + p[2];
        const cv::Point2f c(static_cast<float>(s.centre.x + f * p[0] / z),
                            static_cast<float>(s.centre.y + f * p[1] / z));
        s.corners[static_cast<std::size_t>(k)] = c;
        s.fullyVisible = s.fullyVisible && c.x >= 2 && c.y >= 2 && c.x <= image.width - 3 &&
                         c.y <= image.height - 3;
    }
}

/// The smallest side of the projected quad, px.
inline double minSide(const State& s) {
    double m = 1e9;
    for (int k = 0; k < 4; ++k)
        m = std::min(
            m, static_cast<double>(cv::norm(s.corners[static_cast<std::size_t>(k)] -
                                            s.corners[static_cast<std::size_t>((k + 1) % 4)])));
    return m;
}

struct Video {
    Scenario scenario = Scenario::Drift;
    std::string dictionary;
    cv::Size image{1920, 1080};
    std::vector<std::vector<State>> frames; // the markers each frame shows
};

namespace detail {

// One marker's path: position, velocity and the other parameters, stepped
// frame by frame; bounces keep it inside `lane` unless `free`.
struct Mover {
    State s;
    cv::Rect2d lane;
    double rollRate = 0, zoomRate = 1, tiltAmp = 0, tiltPeriod = 40, tiltPhase = 0, tiltAxis = 0;
    double jerk = 0; // px/frame, velocity change every few frames
    bool bounce = true;
    void step(int frame, cv::RNG& rng) {
        if (jerk > 0 && frame % 4 == 0) {
            s.velocity += cv::Point2d(rng.uniform(-jerk, jerk), rng.uniform(-jerk, jerk));
            const double v = std::hypot(s.velocity.x, s.velocity.y);
            if (v > 45)
                s.velocity *= 45 / v;
        }
        s.centre += s.velocity;
        const double r = s.side * 0.75;
        if (bounce) {
            if (s.centre.x < lane.x + r || s.centre.x > lane.x + lane.width - r) {
                s.velocity.x = -s.velocity.x;
                s.centre.x = std::clamp(s.centre.x, lane.x + r, lane.x + lane.width - r);
            }
            if (s.centre.y < lane.y + r || s.centre.y > lane.y + lane.height - r) {
                s.velocity.y = -s.velocity.y;
                s.centre.y = std::clamp(s.centre.y, lane.y + r, lane.y + lane.height - r);
            }
        }
        s.roll += rollRate;
        s.side *= zoomRate;
        if (s.side > 400 || s.side < 48) {
            zoomRate = 1 / zoomRate;
            s.side = std::clamp(s.side, 48.0, 400.0);
        }
        if (tiltAmp > 0) {
            const double t = tiltAmp * std::sin(2 * CV_PI * frame / tiltPeriod + tiltPhase);
            s.tiltX = t * std::cos(tiltAxis);
            s.tiltY = t * std::sin(tiltAxis);
        }
    }
};

} // namespace detail

/// `frames` frames of `scenario` drawn from `seed` (ids from `dictionary`).
inline Video makeVideo(Scenario scenario, const std::string& dictionary, int frames,
                       std::uint64_t seed) {
    Video v;
    v.scenario = scenario;
    v.dictionary = dictionary;
    cv::RNG rng(seed * 7919 + static_cast<std::uint64_t>(scenario) * 104729 + 17);
    const int ids = arucoDictionary(dictionary)->bytesList.rows;
    const cv::Size im = v.image;
    const cv::Rect2d whole(0, 0, im.width, im.height);
    auto pick = [&](double lo, double hi) { return rng.uniform(lo, hi); };
    auto newMover = [&](double sideLo, double sideHi, double speedLo, double speedHi,
                        cv::Rect2d lane) {
        detail::Mover m;
        m.lane = lane;
        m.s.id = rng.uniform(0, ids);
        m.s.side = pick(sideLo, sideHi);
        const double r = m.s.side * 0.75;
        m.s.centre =
            cv::Point2d(pick(lane.x + r, std::max(lane.x + r + 1, lane.x + lane.width - r)),
                        pick(lane.y + r, std::max(lane.y + r + 1, lane.y + lane.height - r)));
        const double a = pick(0, 2 * CV_PI), sp = pick(speedLo, speedHi);
        m.s.velocity = cv::Point2d(sp * std::cos(a), sp * std::sin(a));
        m.s.roll = pick(0, 360);
        const double t = pick(0, 30), ta = pick(0, 2 * CV_PI);
        m.s.tiltX = t * std::cos(ta);
        m.s.tiltY = t * std::sin(ta);
        return m;
    };
    std::vector<detail::Mover> movers;
    // Frames in which each mover is shown (default: all).
    std::vector<std::vector<char>> shown;
    switch (scenario) {
    case Scenario::Drift:
        movers.push_back(newMover(48, 400, 0.2, 1.0, whole));
        movers.back().rollRate = pick(-0.3, 0.3);
        break;
    case Scenario::Fast:
        movers.push_back(newMover(60, 250, 15, 60, whole));
        break;
    case Scenario::Jerky:
        movers.push_back(newMover(60, 250, 5, 30, whole));
        movers.back().jerk = 20;
        break;
    case Scenario::Spin:
        movers.push_back(newMover(60, 350, 0.5, 5, whole));
        movers.back().rollRate = pick(3, 15) * (rng.uniform(0, 2) ? 1 : -1);
        break;
    case Scenario::Tilt:
        movers.push_back(newMover(80, 350, 0.5, 5, whole));
        movers.back().tiltAmp = pick(50, 70);
        movers.back().tiltPeriod = pick(24, 60);
        movers.back().tiltPhase = pick(0, 2 * CV_PI);
        movers.back().tiltAxis = pick(0, CV_PI);
        break;
    case Scenario::Zoom: {
        detail::Mover m = newMover(48, 60, 0.5, 3, cv::Rect2d(560, 140, 800, 800));
        m.zoomRate = pick(1.03, 1.10);
        m.s.centre = cv::Point2d(960 + pick(-40, 40), 540 + pick(-40, 40));
        m.bounce = false;
        movers.push_back(m);
        break;
    }
    case Scenario::Border: {
        detail::Mover m = newMover(60, 250, 10, 30, whole);
        m.bounce = false;
        const bool horizontal = rng.uniform(0, 2) == 1;
        const double sp = pick(10, 30), r = m.s.side;
        // Starts outside, crosses the whole image within the sequence.
        const double span = (horizontal ? im.width : im.height) + 2 * r;
        const double speed = std::max(sp, span / std::max(1, frames - 2));
        const double dir = rng.uniform(0, 2) ? 1 : -1;
        if (horizontal) {
            m.s.centre = cv::Point2d(dir > 0 ? -r : im.width + r, pick(r, im.height - r));
            m.s.velocity = cv::Point2d(dir * speed, pick(-2, 2));
        } else {
            m.s.centre = cv::Point2d(pick(r, im.width - r), dir > 0 ? -r : im.height + r);
            m.s.velocity = cv::Point2d(pick(-2, 2), dir * speed);
        }
        movers.push_back(m);
        break;
    }
    case Scenario::Sudden: {
        // A marker that jumps: shown for 5-15 frames, hidden for 0-6.
        movers.push_back(newMover(60, 300, 0.5, 8, whole));
        shown.emplace_back(static_cast<std::size_t>(frames), 0);
        break;
    }
    case Scenario::Joining:
        movers.push_back(newMover(60, 200, 2, 20, cv::Rect2d(0, 0, 960, 540)));
        movers.push_back(newMover(60, 200, 2, 20, cv::Rect2d(960, 0, 960, 540)));
        movers.push_back(newMover(60, 200, 2, 20, cv::Rect2d(0, 540, 1920, 540)));
        shown.assign(3, std::vector<char>(static_cast<std::size_t>(frames), 1));
        for (int i = 0; i < std::min(frames, rng.uniform(3, std::max(4, frames / 2))); ++i)
            shown[2][static_cast<std::size_t>(i)] = 0;
        break;
    case Scenario::Several:
        movers.push_back(newMover(60, 200, 15, 45, cv::Rect2d(0, 0, 640, 1080)));
        movers.push_back(newMover(60, 200, 15, 45, cv::Rect2d(640, 0, 640, 1080)));
        movers.push_back(newMover(60, 200, 15, 45, cv::Rect2d(1280, 0, 640, 1080)));
        break;
    }
    // Distinct ids: two markers with one id would be one track.
    for (std::size_t i = 1; i < movers.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (movers[i].s.id == movers[j].s.id) {
                movers[i].s.id = (movers[i].s.id + 1) % ids;
                j = static_cast<std::size_t>(-1);
            }
    if (scenario == Scenario::Sudden) {
        int i = rng.uniform(0, 4); // hidden at first, a few frames
        while (i < frames) {
            const int on = rng.uniform(5, 16), off = rng.uniform(0, 7);
            for (int k = i; k < std::min(frames, i + on); ++k)
                shown[0][static_cast<std::size_t>(k)] = 1;
            i += on + off;
        }
    }
    int shownBefore = 1;
    for (int f = 0; f < frames; ++f) {
        std::vector<State> now;
        for (std::size_t i = 0; i < movers.size(); ++i) {
            if (f > 0)
                movers[i].step(f, rng);
            const bool on = shown.size() <= i || shown[i][static_cast<std::size_t>(f)];
            if (scenario == Scenario::Sudden && on && !shownBefore) {
                // Reappears somewhere else.
                const double r = movers[i].s.side * 0.75;
                movers[i].s.centre = cv::Point2d(pick(r, im.width - r), pick(r, im.height - r));
            }
            if (scenario == Scenario::Sudden)
                shownBefore = on;
            if (!on)
                continue;
            State s = movers[i].s;
            finish(s, im);
            now.push_back(s);
        }
        v.frames.push_back(now);
    }
    return v;
}

/// Draws the frames of one dictionary: each marker on white paper (a
/// margin of two modules) over a grey background with a gentle gradient,
/// 3x supersampled; motion blur along each marker's velocity (half a frame
/// of exposure), noise or JPEG over the whole frame.
class Renderer {
public:
    explicit Renderer(const std::string& dictionary, cv::Size image = {1920, 1080})
        : m_dict(arucoDictionary(dictionary)), m_image(image) {
        m_background.create(image, CV_8UC1);
        for (int y = 0; y < image.height; ++y) {
            uchar* row = m_background.ptr<uchar>(y);
            for (int x = 0; x < image.width; ++x)
                row[x] = static_cast<uchar>(110 + 40.0 * x / image.width + 20.0 * y / image.height);
        }
    }

    cv::Mat render(const std::vector<State>& markers, Condition cond, unsigned seed) {
        cv::Mat img = m_background.clone();
        const int cells = m_dict->markerSize + 2, cellPx = 32, margin = 2 * cellPx;
        const int ss = 3;
        for (const State& s : markers) {
            const cv::Mat& tile = tileFor(s.id, cells, cellPx, margin);
            // The black square's outer corners in the tile (pixel centres at integers).
            const float a = static_cast<float>(margin) - 0.5f,
                        b = static_cast<float>(margin + cells * cellPx) - 0.5f;
            const std::array<cv::Point2f, 4> src = {cv::Point2f(a, a), cv::Point2f(b, a),
                                                    cv::Point2f(b, b), cv::Point2f(a, b)};
            // The paper's extent in the image: grow the quad by the margin.
            const cv::Point2f c =
                (s.corners[0] + s.corners[1] + s.corners[2] + s.corners[3]) * 0.25f;
            std::vector<cv::Point2f> paper;
            for (const auto& p : s.corners)
                paper.push_back(c + (p - c) * (1.0f + 4.2f / static_cast<float>(cells)));
            const double blur =
                cond == Condition::MotionBlur ? 0.5 * std::hypot(s.velocity.x, s.velocity.y) : 0;
            const int grow = 3 + static_cast<int>(std::ceil(blur));
            const cv::Rect box =
                (cv::boundingRect(paper) + cv::Size(2 * grow, 2 * grow) - cv::Point(grow, grow)) &
                cv::Rect(0, 0, img.cols, img.rows);
            if (box.width < 2 || box.height < 2)
                continue;
            std::array<cv::Point2f, 4> dst;
            for (int k = 0; k < 4; ++k) {
                const cv::Point2f& p = s.corners[static_cast<std::size_t>(k)];
                dst[static_cast<std::size_t>(k)] =
                    cv::Point2f((p.x - static_cast<float>(box.x) + 0.5f) * ss - 0.5f,
                                (p.y - static_cast<float>(box.y) + 0.5f) * ss - 0.5f);
            }
            const cv::Mat H = cv::getPerspectiveTransform(src.data(), dst.data());
            cv::Mat big;
            cv::resize(img(box), big, cv::Size(), ss, ss, cv::INTER_NEAREST);
            cv::warpPerspective(tile, big, H, big.size(), cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);
            cv::Mat small;
            cv::resize(big, small, box.size(), 0, 0, cv::INTER_AREA);
            if (blur >= 1.0) {
                // A line kernel along the motion: the exposure's smear.
                const int n = 2 * static_cast<int>(std::ceil(blur / 2)) + 1;
                cv::Mat k = cv::Mat::zeros(n, n, CV_32F);
                const double vx = s.velocity.x, vy = s.velocity.y, v = std::hypot(vx, vy);
                const cv::Point2d u(vx / v * blur / 2, vy / v * blur / 2);
                const cv::Point2d m(n / 2, n / 2);
                const int steps = 4 * n;
                for (int i = 0; i <= steps; ++i) {
                    const cv::Point2d p = m + u * (2.0 * i / steps - 1.0);
                    k.at<float>(cvRound(p.y), cvRound(p.x)) += 1.0f;
                }
                k /= cv::sum(k)[0];
                cv::filter2D(small, small, -1, k, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
            }
            small.copyTo(img(box));
        }
        switch (cond) {
        case Condition::Clean:
        case Condition::MotionBlur:
            break;
        case Condition::Noise4:
            sweep::addNoise(img, 4, seed);
            break;
        case Condition::Jpeg75:
            img = sweep::jpegRoundTrip(img, 75);
            break;
        }
        return img;
    }

private:
    const cv::Mat& tileFor(int id, int cells, int cellPx, int margin) {
        auto it = m_tiles.find(id);
        if (it != m_tiles.end())
            return it->second;
        cv::Mat marker;
        cv::aruco::drawMarker(m_dict, id, cells * cellPx, marker, 1);
        cv::Mat tile(marker.rows + 2 * margin, marker.cols + 2 * margin, CV_8UC1, cv::Scalar(255));
        marker.copyTo(tile(cv::Rect(margin, margin, marker.cols, marker.rows)));
        return m_tiles.emplace(id, tile).first->second;
    }
    cv::Ptr<cv::aruco::Dictionary> m_dict;
    cv::Size m_image;
    cv::Mat m_background;
    std::map<int, cv::Mat> m_tiles;
};

/// Index of the marker in `markers` that a detection (id, corners) is, or -1.
inline int match(const std::vector<State>& markers, int id, const std::array<cv::Point2f, 4>& c) {
    const cv::Point2f centre = (c[0] + c[1] + c[2] + c[3]) * 0.25f;
    for (std::size_t i = 0; i < markers.size(); ++i) {
        const State& s = markers[i];
        const cv::Point2f t = (s.corners[0] + s.corners[1] + s.corners[2] + s.corners[3]) * 0.25f;
        if (s.id == id && cv::norm(centre - t) < std::max(6.0, 0.3 * minSide(s)))
            return static_cast<int>(i);
    }
    return -1;
}

/// Per marker id the longest run of frames a follower (the fast path)
/// misses while the reference (a full search) finds it: a run starts at
/// such a miss and lasts until the follower finds the marker or the marker
/// leaves the video; frames of a run where the reference misses it too are
/// counted in its length but not as misses.
class LossRuns {
public:
    struct Seen {
        int id = 0;
        bool reference = false, follower = false;
    };
    /// One frame: every marker it shows, whether each found it.
    void frame(const std::vector<Seen>& seen) {
        for (auto it = m_runs.begin(); it != m_runs.end();) {
            bool shown = false;
            for (const Seen& s : seen)
                shown = shown || s.id == it->first;
            it = shown ? std::next(it) : m_runs.erase(it);
        }
        for (const Seen& s : seen) {
            Run& r = m_runs[s.id];
            if (s.follower) {
                r = Run{};
                continue;
            }
            if (s.reference) {
                ++misses;
                r.open = true;
                longestMisses = std::max(longestMisses, ++r.misses);
            }
            if (r.open)
                longest = std::max(longest, ++r.length);
        }
    }
    void endAll() { m_runs.clear(); } ///< a new video starts
    int misses = 0;                   ///< marker-frames the reference found and the follower not
    int longest = 0;                  ///< the longest run, frames
    /// The most misses in one run: frames of it where the reference found
    /// the marker (a run can be longer when the reference finds it only in
    /// some of its frames).
    int longestMisses = 0;

private:
    struct Run {
        int length = 0, misses = 0;
        bool open = false;
    };
    std::map<int, Run> m_runs;
};

/// What the fast path promises frame by frame, counted per marker: it
/// misses no marker that the reference (a full search) finds if it had the
/// marker in the last `interval` frames, nor in a frame it searched whole.
class PromiseCheck {
public:
    explicit PromiseCheck(int interval) : m_interval(static_cast<std::size_t>(interval)) {}
    /// One marker of frame `frame`: whether each found it, and whether the
    /// follower searched the whole frame.
    void marker(int id, std::size_t frame, bool reference, bool follower, bool searchedWhole) {
        const auto last = m_lastFound.find(id);
        const bool known = last != m_lastFound.end();
        if (reference && !follower) {
            missedRecent += known && frame - last->second <= m_interval ? 1 : 0;
            missedInFull += searchedWhole ? 1 : 0;
        }
        if (follower) {
            recovered += known && frame - last->second > 1 ? 1 : 0;
            m_lastFound[id] = frame;
        }
    }
    int missedRecent = 0; ///< missed, though the follower had it <= interval frames ago
    int missedInFull = 0; ///< missed in a frame the follower searched whole
    int recovered = 0;    ///< found again after a frame or more without it

private:
    std::size_t m_interval;
    std::map<int, std::size_t> m_lastFound; // frame where the follower last found the id
};

/// The trackers the sweep compares: the default (a full search of every
/// frame) for interval 0, else the video fast path with that
/// fullsearchinterval; a 60 degree camera at 1920x1080.
inline std::unique_ptr<Tracker> makeTracker(const std::string& dict, int interval) {
    std::vector<std::string> o = {"tracker.aruco.dictionary=" + dict};
    if (interval > 0) {
        o.push_back("tracker.video.enabled=true");
        o.push_back("tracker.video.fullsearchinterval=" + std::to_string(interval));
    }
    return te::makeTracker(optionsFrom<TrackerOptions>(o),
                           CameraModel::fromFieldOfView(60, cv::Size(1920, 1080)));
}

} // namespace te::moving
