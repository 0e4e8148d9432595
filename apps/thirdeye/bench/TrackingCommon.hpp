// Shared pieces of the tracking benchmarks (`thirdeye bench` and the
// programs in bench/tracking): tracker settings by name (each a list of
// --set style overrides on the schema defaults), synthetic sequences, the
// OpenCV baseline every ratio is measured against, and matching detections
// against the ground truth.
#pragma once

#include <cstdio>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <string>
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Stats.hpp>
#include <thirdeye/input/SyntheticScene.hpp>
#include <thirdeye/markers/Dictionary.hpp>
#include <thirdeye/tracking/Pose.hpp>
#include <thirdeye/tracking/Tracker.hpp>
#include <vector>

namespace te::bench {

struct Setting {
    std::string name;
    std::vector<std::string> overrides;      // "tracker.key=value"
    std::string dictionary = "DICT_6X6_250"; // what the scene must draw for it
};

inline TrackerOptions optionsFor(const Setting& s, double markerSize) {
    std::vector<std::string> overrides = s.overrides;
    overrides.push_back("tracker.patternwidth=" + std::to_string(markerSize));
    return optionsFrom<TrackerOptions>(overrides);
}

/// One marker per frame from a random view: 60-400 px wide, 10-60 degrees
/// from the normal (the accuracy tests' range), noise and a light gradient.
inline SyntheticOptions sweepScene(cv::Size size, const std::string& dictionary,
                                   std::uint64_t seed = 5) {
    SyntheticOptions o;
    o.size = size;
    o.pixelFormat = PixelFormat::GRAY;
    o.dictionary = dictionary;
    o.ids = {1, 7, 23, 42, 99, 150};
    o.seed = seed;
    o.trajectory.mode = SyntheticTrajectory::Mode::Sweep;
    o.trajectory.angleMin = 10;
    o.trajectory.angleMax = 60;
    o.trajectory.widthMin = 60;
    o.trajectory.widthMax = 400;
    return o;
}

/// A camera orbiting a table with four markers: a video.
inline SyntheticOptions orbitScene(cv::Size size, const std::string& dictionary) {
    SyntheticOptions o;
    o.size = size;
    o.pixelFormat = PixelFormat::GRAY;
    o.dictionary = dictionary;
    o.ids = {3, 8, 21, 40};
    o.trajectory.mode = SyntheticTrajectory::Mode::Orbit;
    o.trajectory.period = 120;
    return o;
}

/// Frames rendered once and kept (the scene reuses its buffer), with the
/// camera and marker size they were rendered with.
struct Sequence {
    std::string name;
    std::vector<Frame> frames;
    CameraIntrinsics camera;
    double markerSize = 0.05;
};

inline Sequence renderSequence(const std::string& name, const SyntheticOptions& o, int n) {
    Sequence s;
    s.name = name;
    SyntheticScene scene(o);
    s.camera = scene.camera();
    s.markerSize = o.markerSize;
    s.frames.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        Frame& f = s.frames[static_cast<std::size_t>(i)];
        scene.render(i, f);
        f.pixels = f.pixels.clone();
    }
    return s;
}

/// The baseline: what an OpenCV user writes — default detectMarkers, then
/// one IPPE_SQUARE pose per marker.
class OpenCvBaseline {
public:
    OpenCvBaseline(const CameraIntrinsics& cam, double side, const std::string& dictionary)
        : m_dict(cv::aruco::getPredefinedDictionary(arucoDictionaryId(dictionary))),
          m_params(cv::aruco::DetectorParameters::create()), m_K(cam.K),
          m_D(cam.distortion.clone()) {
        const auto obj = markerObjectPoints(side);
        m_obj.assign(obj.begin(), obj.end());
    }
    /// The ids found in `f` (valid until the next call).
    const std::vector<int>& run(const Frame& f) {
        m_corners.clear();
        m_ids.clear();
        cv::aruco::detectMarkers(f.pixels, m_dict, m_corners, m_ids, m_params);
        for (const auto& c : m_corners) {
            cv::Vec3d r, t;
            cv::solvePnP(m_obj, c, m_K, m_D, r, t, false, cv::SOLVEPNP_IPPE_SQUARE);
        }
        return m_ids;
    }

private:
    cv::Ptr<cv::aruco::Dictionary> m_dict;
    cv::Ptr<cv::aruco::DetectorParameters> m_params;
    cv::Mat m_K, m_D;
    std::vector<cv::Point3f> m_obj;
    std::vector<std::vector<cv::Point2f>> m_corners;
    std::vector<int> m_ids;
};

struct Match {
    int expected = 0, found = 0, falsePositives = 0;
};

/// The accuracy targets' population: fully visible, 60-400 px wide, 10-60
/// degrees from the normal (a sweep frame may show other markers, steeper).
inline bool inDesignRange(const MarkerTruth& t) {
    return t.fullyVisible && t.viewAngle >= 10 && t.viewAngle <= 60 && t.apparentWidth >= 60 &&
           t.apparentWidth <= 400;
}

/// Counts the truth markers found (by id) — the fully visible ones, or with
/// `designRangeOnly` those inDesignRange — and the ids reported that the
/// frame does not contain.
inline Match match(const Frame& f, const std::vector<int>& ids, bool designRangeOnly = false) {
    Match m;
    for (const auto& t : f.truth->markers) {
        if (designRangeOnly ? !inDesignRange(t) : !t.fullyVisible)
            continue;
        ++m.expected;
        for (int id : ids)
            if (id == t.id) {
                ++m.found;
                break;
            }
    }
    for (int id : ids) {
        bool known = false;
        for (const auto& t : f.truth->markers)
            known = known || t.id == id;
        m.falsePositives += known ? 0 : 1;
    }
    return m;
}

inline bool hasFlag(int argc, char** argv, const char* flag) {
    for (int i = 1; i < argc; ++i)
        if (std::string(argv[i]) == flag)
            return true;
    return false;
}

inline int intOption(int argc, char** argv, const char* flag, int fallback) {
    for (int i = 1; i + 1 < argc; ++i)
        if (std::string(argv[i]) == flag)
            return std::stoi(argv[i + 1]);
    return fallback;
}

inline std::string stringOption(int argc, char** argv, const char* flag,
                                const std::string& fallback) {
    for (int i = 1; i + 1 < argc; ++i)
        if (std::string(argv[i]) == flag)
            return argv[i + 1];
    return fallback;
}

/// Every value given after `flag` (a repeatable option, e.g. --set k=v).
inline std::vector<std::string> stringOptions(int argc, char** argv, const char* flag) {
    std::vector<std::string> out;
    for (int i = 1; i + 1 < argc; ++i)
        if (std::string(argv[i]) == flag)
            out.emplace_back(argv[++i]);
    return out;
}

/// "WIDTHxHEIGHT" (16..16384 each); throws Error naming `flag` otherwise.
inline cv::Size parseSize(const std::string& s, const std::string& flag = "--size") {
    int w = 0, h = 0;
    char x = 0, extra = 0;
    if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') ||
        w < 16 || h < 16 || w > 16384 || h > 16384)
        throw Error(flag + ": '" + s + "' is not WIDTHxHEIGHT (16..16384 each), e.g. 1920x1080");
    return {w, h};
}

} // namespace te::bench
