// Tracking speed against what an OpenCV user writes: default
// cv::aruco::detectMarkers, then one IPPE_SQUARE pose per marker — the
// approach of bench/tracking/SpeedBench.cpp in a smaller form (the pieces
// they share are in TrackingCommon.hpp): the same
// synthetic orbit video for every setting, interleaved frame by frame so
// load changes hit every setting alike; ratios from this run only.
#include <bench/BenchRunner.hpp>
#include <bench/TrackingCommon.hpp>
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
    const Sequence aruco = renderSequence("orbit", orbitScene(size, "DICT_6X6_250"), frames);
    const std::vector<Setting> settings = {
        {"ThirdEye aruco, defaults", {}},
        {"ThirdEye aruco, tracker.aruco.fast = false", {"tracker.aruco.fast=false"}},
        {"ThirdEye aruco, video fast path (tracker.video.enabled)", {"tracker.video.enabled=true"}},
    };
    Result base{"OpenCV detectMarkers, default parameters, + IPPE pose (baseline)", {}, 0};
    OpenCvBaseline baseline(aruco.camera, aruco.markerSize, "DICT_6X6_250");
    std::vector<Result> results;
    std::vector<std::unique_ptr<Tracker>> trackers;
    for (const auto& s : settings) {
        results.push_back({s.name, {}, 0});
        trackers.push_back(
            makeTracker(optionsFor(s, aruco.markerSize), CameraModel(aruco.camera, "synthetic")));
    }
    for (const Frame& f : aruco.frames) {
        double t0 = nowSeconds();
        base.found += baseline.run(f).size();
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
        const Sequence tags =
            renderSequence("orbit", orbitScene(size, "DICT_APRILTAG_36h11"), frames);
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
