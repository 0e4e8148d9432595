// Tracking speed against what an OpenCV user writes: default
// cv::aruco::detectMarkers, then one IPPE_SQUARE pose per marker — the
// approach of bench/tracking/SpeedBench.cpp in a smaller form: the same
// synthetic orbit video for every setting, interleaved frame by frame so
// load changes hit every setting alike; ratios from this run only.
#include <bench/BenchRunner.hpp>
#include <memory>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/core/Stats.hpp>
#include <thirdeye/input/SyntheticScene.hpp>
#include <thirdeye/markers/Dictionary.hpp>
#include <thirdeye/tracking/Pose.hpp>
#include <thirdeye/tracking/Tracker.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>

namespace te::bench {

namespace {

struct Setting {
    std::string name;
    std::vector<std::string> overrides; // tracker.* on the schema defaults
    std::string dictionary = "DICT_6X6_250";
};

TrackerOptions optionsFor(const Setting& s, double markerSize) {
    std::vector<std::string> overrides = s.overrides;
    overrides.push_back("tracker.patternwidth=" + std::to_string(markerSize));
    return optionsFrom<TrackerOptions>(overrides);
}

struct Sequence {
    std::vector<Frame> frames;
    CameraIntrinsics camera;
    double markerSize = 0.05;
};

Sequence orbit(cv::Size size, const std::string& dictionary, int n) {
    SyntheticOptions o;
    o.size = size;
    o.pixelFormat = PixelFormat::GRAY;
    o.dictionary = dictionary;
    o.ids = {3, 8, 21, 40};
    o.trajectory.mode = SyntheticTrajectory::Mode::Orbit;
    o.trajectory.period = 120;
    SyntheticScene scene(o);
    Sequence s;
    s.camera = scene.camera();
    s.markerSize = o.markerSize;
    s.frames.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        Frame& f = s.frames[static_cast<std::size_t>(i)];
        scene.render(i, f);
        f.pixels = f.pixels.clone(); // the scene reuses its buffer
    }
    return s;
}

class Baseline {
public:
    Baseline(const Sequence& s)
        : m_dict(cv::aruco::getPredefinedDictionary(arucoDictionaryId("DICT_6X6_250"))),
          m_params(cv::aruco::DetectorParameters::create()), m_K(s.camera.K),
          m_D(s.camera.distortion.clone()) {
        const auto obj = markerObjectPoints(s.markerSize);
        m_obj.assign(obj.begin(), obj.end());
    }
    std::size_t run(const Frame& f) {
        m_corners.clear();
        m_ids.clear();
        cv::aruco::detectMarkers(f.pixels, m_dict, m_corners, m_ids, m_params);
        for (const auto& c : m_corners) {
            cv::Vec3d r, t;
            cv::solvePnP(m_obj, c, m_K, m_D, r, t, false, cv::SOLVEPNP_IPPE_SQUARE);
        }
        return m_ids.size();
    }

private:
    cv::Ptr<cv::aruco::Dictionary> m_dict;
    cv::Ptr<cv::aruco::DetectorParameters> m_params;
    cv::Mat m_K, m_D;
    std::vector<cv::Point3f> m_obj;
    std::vector<std::vector<cv::Point2f>> m_corners;
    std::vector<int> m_ids;
};

struct Result {
    std::string name;
    std::vector<double> ms;
    std::size_t found = 0;
};

nlohmann::json row(const Result& r, double baselineMedian, std::size_t frames) {
    const double median = percentile(r.ms, 50);
    return {{"name", r.name},
            {"median_ms", median},
            {"p95_ms", percentile(r.ms, 95)},
            {"speedup_vs_baseline", median > 0 ? baselineMedian / median : 0.0},
            {"markers_found", r.found},
            {"frames", frames}};
}

} // namespace

nlohmann::json trackingBenchmark(cv::Size size, int frames) {
    const Sequence aruco = orbit(size, "DICT_6X6_250", frames);
    const std::vector<Setting> settings = {
        {"ThirdEye aruco, defaults", {}},
        {"ThirdEye aruco, tracker.aruco.fast = false", {"tracker.aruco.fast=false"}},
        {"ThirdEye aruco, video fast path (tracker.video.enabled)", {"tracker.video.enabled=true"}},
    };
    Result base{"OpenCV detectMarkers, default parameters, + IPPE pose (baseline)", {}, 0};
    Baseline baseline(aruco);
    std::vector<Result> results;
    std::vector<std::unique_ptr<Tracker>> trackers;
    for (const auto& s : settings) {
        results.push_back({s.name, {}, 0});
        trackers.push_back(
            makeTracker(optionsFor(s, aruco.markerSize), CameraModel(aruco.camera, "synthetic")));
    }
    for (const Frame& f : aruco.frames) {
        double t0 = nowSeconds();
        base.found += baseline.run(f);
        base.ms.push_back((nowSeconds() - t0) * 1e3);
        for (std::size_t i = 0; i < trackers.size(); ++i) {
            t0 = nowSeconds();
            results[i].found += trackers[i]->track(f).markers.size();
            results[i].ms.push_back((nowSeconds() - t0) * 1e3);
        }
    }
    // AprilTag needs tag36h11 codes: the same views drawn with them, its
    // ratio against the ArUco baseline above.
    {
        const Sequence tags = orbit(size, "DICT_APRILTAG_36h11", frames);
        Setting s{"AprilTag 3, defaults", {"tracker.backend=apriltag"}, "DICT_APRILTAG_36h11"};
        auto t = makeTracker(optionsFor(s, tags.markerSize), CameraModel(tags.camera, "synthetic"));
        Result r{s.name + " (tag36h11 frames of the same views)", {}, 0};
        for (const Frame& f : tags.frames) {
            const double t0 = nowSeconds();
            r.found += t->track(f).markers.size();
            r.ms.push_back((nowSeconds() - t0) * 1e3);
        }
        results.push_back(r);
    }
    const double baseMedian = percentile(base.ms, 50);
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& r : results)
        rows.push_back(row(r, baseMedian, aruco.frames.size()));
    return {{"scene", "synthetic orbit, 4 markers, gray"},
            {"size", {size.width, size.height}},
            {"baseline", row(base, baseMedian, aruco.frames.size())},
            {"settings", rows}};
}

} // namespace te::bench
