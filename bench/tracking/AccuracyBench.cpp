// Tracking accuracy report: per backend and setting, on synthetic frames with
// exact ground truth —
//   detection rate and false positives, corner RMSE, median and 95th
//   percentile rotation and translation error (sweep: one marker 60-400 px
//   wide at 10-60 degrees per frame, 1280x720, noise, lighting gradient;
//   counted over the markers in that range — others of the table may show);
//   jitter (a static camera, noise only changing): frame-to-frame RMS of the
//   translation (mm) and rotation (deg), divided by sqrt(2) — the per-frame
//   noise of the pose.
//
//   bench_tracking_accuracy [--quick] [--frames N]
#include <bench/TrackingCommon.hpp>
#include <cmath>
#include <cstdio>

namespace {

using namespace te;

struct Row {
    std::string name;
    bench::Match match;
    std::vector<double> cornerSq, rotation, translation;
    double jitterT = 0, jitterR = 0; // mm, deg
};

void sweep(Row& row, const bench::Setting& s, int frames) {
    const SyntheticOptions so = bench::sweepScene({1280, 720}, s.dictionary, 21);
    SyntheticScene scene(so);
    auto t = makeTracker(bench::optionsFor(s, so.markerSize), CameraModel(scene.camera(), "s"));
    Frame f;
    std::vector<int> ids;
    for (int i = 0; i < frames; ++i) {
        scene.render(i, f);
        t->reset(); // independent views
        const auto& ms = t->findMarkers(f);
        ids.clear();
        for (const auto& m : ms)
            ids.push_back(m.id);
        const auto mt = bench::match(f, ids, true);
        row.match.expected += mt.expected;
        row.match.found += mt.found;
        row.match.falsePositives += mt.falsePositives;
        for (const auto& truth : f.truth->markers) {
            if (!bench::inDesignRange(truth))
                continue;
            for (const auto& m : ms) {
                if (m.id != truth.id)
                    continue;
                for (int k = 0; k < 4; ++k) {
                    const double d = cv::norm(m.corners[k] - truth.corners[k]);
                    row.cornerSq.push_back(d * d);
                }
                row.rotation.push_back(rotationAngleDeg(m.rvec, truth.rvec));
                row.translation.push_back(100 * cv::norm(m.tvec - truth.tvec) /
                                          cv::norm(truth.tvec));
                break;
            }
        }
    }
}

void jitter(Row& row, const bench::Setting& s, int frames) {
    SyntheticOptions so;
    so.size = {1280, 720};
    so.pixelFormat = PixelFormat::GRAY;
    so.dictionary = s.dictionary;
    so.ids = {5};
    so.trajectory.mode = SyntheticTrajectory::Mode::Static;
    so.trajectory.distance = 0.6;
    so.trajectory.elevation = 55;
    SyntheticScene scene(so);
    auto t = makeTracker(bench::optionsFor(s, so.markerSize), CameraModel(scene.camera(), "s"));
    Frame f;
    bool have = false;
    cv::Vec3d pr, pt;
    double st = 0, sr = 0;
    int n = 0;
    for (int i = 0; i < frames; ++i) {
        scene.render(i, f);
        const auto& ms = t->findMarkers(f);
        if (ms.size() != 1) {
            have = false;
            continue;
        }
        if (have && i > 5) { // after the filter settled
            st += std::pow(cv::norm(ms[0].tvec - pt), 2);
            sr += std::pow(rotationAngleDeg(ms[0].rvec, pr), 2);
            ++n;
        }
        pr = ms[0].rvec;
        pt = ms[0].tvec;
        have = true;
    }
    if (n > 0) {
        row.jitterT = 1000 * std::sqrt(st / n / 2);
        row.jitterR = std::sqrt(sr / n / 2);
    }
}

} // namespace

int main(int argc, char** argv) {
    const bool quick = bench::hasFlag(argc, argv, "--quick");
    const int frames = bench::intOption(argc, argv, "--frames", quick ? 6 : 96);
    const int still = quick ? 8 : 60;
    const std::string april = "DICT_APRILTAG_36h11";
    const std::vector<bench::Setting> settings = {
        {"aruco default (ArUco3, edges)", {}},
        {"aruco default, cornerrefinement=subpix", {"tracker.aruco.cornerrefinement=subpix"}},
        {"aruco default, cornerrefinement=none", {"tracker.aruco.cornerrefinement=none"}},
        {"aruco fast=false, edges", {"tracker.aruco.fast=false"}},
        {"aruco fast=false, subpix",
         {"tracker.aruco.fast=false", "tracker.aruco.cornerrefinement=subpix"}},
        {"aruco fast=false, contour",
         {"tracker.aruco.fast=false", "tracker.aruco.cornerrefinement=contour"}},
        {"aruco fast=false, apriltag refinement",
         {"tracker.aruco.fast=false", "tracker.aruco.cornerrefinement=apriltag"}},
        {"aruco default + filter", {"tracker.filter.enabled=true"}},
        {"apriltag default (detector fast)", {"tracker.backend=apriltag"}, april},
        {"apriltag3 (decimate 2)",
         {"tracker.backend=apriltag", "tracker.apriltag.detector=apriltag3"},
         april},
        {"apriltag3 decimate 1",
         {"tracker.backend=apriltag", "tracker.apriltag.detector=apriltag3",
          "tracker.apriltag.quaddecimate=1"},
         april},
        {"apriltag3 decimate 4",
         {"tracker.backend=apriltag", "tracker.apriltag.detector=apriltag3",
          "tracker.apriltag.quaddecimate=4"},
         april},
        {"apriltag default + filter",
         {"tracker.backend=apriltag", "tracker.filter.enabled=true"},
         april},
    };
    std::printf("tracking accuracy on synthetic frames (1280x720): sweep of %d views (one marker "
                "60-400 px, 10-60 deg), jitter over %d frames of a static camera\n",
                frames, still);
    std::printf("%-40s %9s %5s %7s %8s %8s %8s %8s %8s %8s\n", "setting", "detected", "false",
                "corner", "rot med", "rot p95", "trans", "trans", "jitter", "jitter");
    std::printf("%-40s %9s %5s %7s %8s %8s %8s %8s %8s %8s\n", "", "", "", "RMSE px", "deg", "deg",
                "med %", "p95 %", "mm", "deg");
    for (const auto& s : settings) {
        Row r;
        r.name = s.name;
        sweep(r, s, frames);
        jitter(r, s, still);
        double sum = 0;
        for (double v : r.cornerSq)
            sum += v;
        const double rmse = r.cornerSq.empty() ? 0 : std::sqrt(sum / r.cornerSq.size());
        char det[32];
        std::snprintf(det, sizeof det, "%d/%d", r.match.found, r.match.expected);
        std::printf("%-40s %9s %5d %7.3f %8.3f %8.3f %8.3f %8.3f %8.4f %8.4f\n", r.name.c_str(),
                    det, r.match.falsePositives, rmse, percentile(r.rotation, 50),
                    percentile(r.rotation, 95), percentile(r.translation, 50),
                    percentile(r.translation, 95), r.jitterT, r.jitterR);
    }
    return 0;
}
