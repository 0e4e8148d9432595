// Tracking speed at 1920x1080: ms per frame (detection + pose, median and
// 95th percentile) and detection rate for OpenCV's cv::aruco::detectMarkers
// with default parameters (the baseline, followed by the same IPPE pose per
// marker) next to each ThirdEye setting, all measured in the same run on the
// same frames, interleaved frame by frame so that load changes hit every
// setting alike. Prints each setting's speed-up over the baseline.
//
//   bench_tracking_speed [--quick] [--frames N] [--threads N]
//
// Two synthetic sequences: "sweep" (independent views, one marker 60-400 px
// wide at 10-60 degrees per frame: still images) and "orbit" (a camera
// moving around four markers: video). OpenCV runs on --threads threads
// (default 1). Times are per frame: the process's CPU time (what the work
// costs; the ratios' main figure) and wall time; "detect" and "pose" are the
// tracker's own split (wall, ms). A third sequence draws the sweep's views
// with tag36h11 codes: the apriltag backend's default (the fast detector)
// against AprilTag 3 at decimate 2, 1 and 4 and OpenCV's default.
#include <bench/TrackingCommon.hpp>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <memory>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/utility.hpp>

namespace {

using namespace te;
using Clock = std::chrono::steady_clock;

// Wall time and the process's CPU time (all threads). On a shared machine
// the scheduler preempts long calls more than short ones, so wall time
// inflates the slower setting; CPU time is what the work costs.
struct Timer {
    Clock::time_point wall = Clock::now();
    double cpu = cpuMs();
    static double cpuMs() {
        timespec t{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
        return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
    }
    double wallMs() const {
        return std::chrono::duration<double, std::milli>(Clock::now() - wall).count();
    }
    double cpuMsSince() const { return cpuMs() - cpu; }
};

using bench::Sequence;

struct Result {
    std::string name;
    std::vector<double> ms, cpu, detect, pose;
    bench::Match match;
    void record(const Timer& t) {
        cpu.push_back(t.cpuMsSince());
        ms.push_back(t.wallMs());
    }
};

void add(bench::Match& a, const bench::Match& b) {
    a.expected += b.expected;
    a.found += b.found;
    a.falsePositives += b.falsePositives;
}

// Runs the baseline and every setting over the sequence, interleaved.
std::vector<Result> measure(const Sequence& seq, const std::vector<bench::Setting>& settings,
                            int repeats, const std::string& dictionary = "DICT_6X6_250") {
    std::vector<Result> results(settings.size() + 1);
    results[0].name = "OpenCV detectMarkers, default parameters (baseline)";
    bench::OpenCvBaseline baseline(seq.camera, seq.markerSize, dictionary);
    std::vector<std::unique_ptr<Tracker>> trackers;
    for (std::size_t i = 0; i < settings.size(); ++i) {
        results[i + 1].name = settings[i].name;
        trackers.push_back(makeTracker(bench::optionsFor(settings[i], seq.markerSize),
                                       CameraModel(seq.camera, "synthetic")));
    }
    std::vector<int> ids;
    for (int rep = 0; rep < repeats; ++rep) {
        for (auto& t : trackers)
            t->reset();
        for (const Frame& f : seq.frames) {
            Timer t0;
            const auto& bids = baseline.run(f);
            results[0].record(t0);
            if (rep == 0)
                add(results[0].match, bench::match(f, bids));
            for (std::size_t i = 0; i < trackers.size(); ++i) {
                Timer t1;
                const auto& r = trackers[i]->track(f);
                results[i + 1].record(t1);
                results[i + 1].detect.push_back(r.detectMs);
                results[i + 1].pose.push_back(r.poseMs);
                if (rep == 0) {
                    ids.clear();
                    for (const auto& m : r.markers)
                        ids.push_back(m.id);
                    add(results[i + 1].match, bench::match(f, ids));
                }
            }
        }
    }
    return results;
}

void print(const Sequence& seq, const std::vector<Result>& results) {
    std::printf("\n%s: %zu frames %dx%d\n", seq.name.c_str(), seq.frames.size(),
                seq.frames.front().size.width, seq.frames.front().size.height);
    std::printf("%-62s %8s %8s %8s %7s %7s %9s %6s %8s %8s\n", "setting", "cpu ms", "cpu p95",
                "wall ms", "detect", "pose", "detected", "false", "x (cpu)", "x (wall)");
    const double baseCpu = percentile(results[0].cpu, 50), baseWall = percentile(results[0].ms, 50);
    for (const auto& r : results) {
        const double cpu = percentile(r.cpu, 50), wall = percentile(r.ms, 50);
        char det[32];
        std::snprintf(det, sizeof det, "%d/%d", r.match.found, r.match.expected);
        char dm[16] = "-", pm[16] = "-";
        if (!r.detect.empty()) {
            std::snprintf(dm, sizeof dm, "%.2f", percentile(r.detect, 50));
            std::snprintf(pm, sizeof pm, "%.2f", percentile(r.pose, 50));
        }
        std::printf("%-62s %8.2f %8.2f %8.2f %7s %7s %9s %6d %7.1fx %7.1fx\n", r.name.c_str(), cpu,
                    percentile(r.cpu, 95), wall, dm, pm, det, r.match.falsePositives, baseCpu / cpu,
                    baseWall / wall);
    }
}

void ratio(const char* what, const std::vector<Result>& rs, std::size_t i, double target) {
    const double cpu = percentile(rs[0].cpu, 50) / percentile(rs[i].cpu, 50);
    const double wall = percentile(rs[0].ms, 50) / percentile(rs[i].ms, 50);
    std::printf("  %s: %.1fx cpu, %.1fx wall (target >= %.0fx); detected %d/%d, baseline %d/%d\n",
                what, cpu, wall, target, rs[i].match.found, rs[i].match.expected, rs[0].match.found,
                rs[0].match.expected);
}

} // namespace

int main(int argc, char** argv) {
    const bool quick = bench::hasFlag(argc, argv, "--quick");
    const int frames = bench::intOption(argc, argv, "--frames", quick ? 4 : 48);
    const int threads = bench::intOption(argc, argv, "--threads", 1);
    const int repeats = quick ? 1 : 2;
    cv::setNumThreads(threads);
    const cv::Size size(1920, 1080);
    std::printf("tracking speed, 1920x1080 GRAY frames, OpenCV threads %d, %d repeat(s); "
                "detection + pose per frame; cpu = the process CPU time, wall = elapsed\n",
                threads, repeats);

    const Sequence sweep = bench::renderSequence("sweep (still images)",
                                                 bench::sweepScene(size, "DICT_6X6_250"), frames);
    const Sequence orbit =
        bench::renderSequence("orbit (video)", bench::orbitScene(size, "DICT_6X6_250"), frames);

    const std::vector<bench::Setting> still = {
        {"ThirdEye default (aruco, ArUco3 minmarkersize 0.025, edges)", {}},
        {"ThirdEye aruco fast=false (OpenCV full-res search, edges)", {"tracker.aruco.fast=false"}},
        {"ThirdEye aruco minmarkersize 0.04", {"tracker.aruco.minmarkersize=0.04"}},
        {"ThirdEye aruco minmarkersize 0.015", {"tracker.aruco.minmarkersize=0.015"}},
    };
    std::vector<bench::Setting> video = still;
    video.push_back({"ThirdEye video fast path (default + tracker.video.enabled)",
                     {"tracker.video.enabled=true"}});
    video.push_back({"ThirdEye video fast path, full search every 30 frames",
                     {"tracker.video.enabled=true", "tracker.video.fullsearchinterval=30"}});

    const auto sweepResults = measure(sweep, still, repeats);
    print(sweep, sweepResults);
    const auto orbitResults = measure(orbit, video, repeats);
    print(orbit, orbitResults);

    // AprilTag families: the same views drawn with tag36h11 codes, every
    // detector interleaved on the same frames, against OpenCV's default
    // detectMarkers with DICT_APRILTAG_36h11 on them.
    const Sequence tags = bench::renderSequence(
        "sweep, tag36h11 codes", bench::sweepScene(size, "DICT_APRILTAG_36h11"), frames);
    const std::vector<bench::Setting> april = {
        {"AprilTag default (apriltag backend, detector auto = fast)", {"tracker.backend=apriltag"}},
        {"AprilTag 3 decimate 2 (detector apriltag3, refine edges)",
         {"tracker.backend=apriltag", "tracker.apriltag.detector=apriltag3"}},
        {"AprilTag 3 decimate 1",
         {"tracker.backend=apriltag", "tracker.apriltag.detector=apriltag3",
          "tracker.apriltag.quaddecimate=1"}},
        {"AprilTag 3 decimate 4",
         {"tracker.backend=apriltag", "tracker.apriltag.detector=apriltag3",
          "tracker.apriltag.quaddecimate=4"}},
    };
    const auto tagResults = measure(tags, april, repeats, "DICT_APRILTAG_36h11");
    print(tags, tagResults);

    std::printf("\nratios (median baseline ms / median setting ms):\n");
    ratio("default still-image setting on the sweep", sweepResults, 1, 4);
    ratio("video fast path on the orbit", orbitResults, still.size() + 1, 12);
    ratio("AprilTag default (fast) against OpenCV's default on tag36h11", tagResults, 1, 4);
    // The same figures against AprilTag 3 itself (its median over ours).
    for (std::size_t i : {std::size_t{2}, std::size_t{3}}) {
        const double cpu = percentile(tagResults[i].cpu, 50) / percentile(tagResults[1].cpu, 50);
        const double wall = percentile(tagResults[i].ms, 50) / percentile(tagResults[1].ms, 50);
        std::printf("  AprilTag default (fast) against %s: %.1fx cpu, %.1fx wall; detected %d/%d, "
                    "AprilTag 3 %d/%d\n",
                    tagResults[i].name.c_str(), cpu, wall, tagResults[1].match.found,
                    tagResults[1].match.expected, tagResults[i].match.found,
                    tagResults[i].match.expected);
    }
    return 0;
}
