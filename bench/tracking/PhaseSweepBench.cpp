// The pixel-phase sweep (issue 12): does where a marker falls on the pixel
// grid decide whether it is found? Markers of DICT_4X4_50, 5X5_100, 6X6_250,
// 7X7_1000 and APRILTAG_36h11 (through the aruco backend), sides from the
// smallest the default settings promise (tracker.aruco.minmarkersize 0.025
// x 1920 = 48 px) to 600 px, at 8x8 sub-module offsets (axis-aligned) and
// at 0-90 degrees in 5 degree steps (8 offsets each), clean, blurred
// (sigma 1), noisy (sigma 4) and JPEG 75; spaced on grey, next to each
// other, touching the image border, and on white paper with a narrow quiet
// zone (1/8 of the side) on a darker background. Each detector sees the same
// 1920x1080 images; printed: markers missed per condition, and those
// OpenCV's default detectMarkers finds and ThirdEye's default misses (the
// goal: none).
//
//   bench_tracking_phase [--quick] [--dict DICT_4X4_50] [--size 3840x2160]
//                        [--set key=value]...
//
// --size: another image size, the sides scaled with its larger side (so the
// smallest is still the promised minmarkersize of it). --set: a setting for
// every ThirdEye detector of the sweep (what a change costs and recovers,
// compared marker by marker with OpenCV's default on the same images).
#include "PhaseSweep.hpp"

#include <bench/TrackingCommon.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <opencv2/core/utility.hpp>
#include <thirdeye/tracking/DetectorRegistry.hpp>

namespace {

using namespace te;
using Clock = std::chrono::steady_clock;

struct Detector {
    std::string name;
    std::vector<std::string> overrides; // empty name "opencv": OpenCV's default
    bool opencv = false;
};

struct Counts {
    int markers = 0;
    std::vector<int> missed; // per detector
    std::vector<int> wrong;  // ids reported that are not there
    int openCvOnly = 0;      // OpenCV's default found, ThirdEye's default missed
    std::vector<double> ms;  // per detector, summed
};

} // namespace

int main(int argc, char** argv) {
    const bool quick = bench::hasFlag(argc, argv, "--quick");
    cv::setNumThreads(1);
    std::vector<std::string> dicts = {"DICT_4X4_50", "DICT_5X5_100", "DICT_6X6_250",
                                      "DICT_7X7_1000", "DICT_APRILTAG_36h11"};
    const std::string only = bench::stringOption(argc, argv, "--dict", "");
    if (!only.empty())
        dicts = {only};
    else if (quick)
        dicts = {"DICT_4X4_50", "DICT_6X6_250"};
    cv::Size size;
    try {
        size = bench::parseSize(bench::stringOption(argc, argv, "--size", "1920x1080"));
    } catch (const Error& e) {
        std::fprintf(stderr, "bench_tracking_phase: %s\n", e.what());
        return 2;
    }
    std::vector<double> sides =
        quick ? std::vector<double>{48, 102, 196}
              : std::vector<double>{48, 56, 64, 80, 102, 128, 160, 196, 256, 320, 420, 600};
    for (double& s : sides)
        s = std::round(s * std::max(size.width, size.height) / 1920.0);
    const std::vector<sweep::Condition> conditions =
        quick ? std::vector<sweep::Condition>{sweep::Condition::Clean, sweep::Condition::Jpeg75}
              : std::vector<sweep::Condition>{sweep::Condition::Clean, sweep::Condition::Blur1,
                                              sweep::Condition::Noise4, sweep::Condition::Jpeg75};
    const std::vector<sweep::Arrangement> arrangements =
        quick ? std::vector<sweep::Arrangement>{sweep::Arrangement::Spaced,
                                                sweep::Arrangement::NarrowZone}
              : std::vector<sweep::Arrangement>{
                    sweep::Arrangement::Spaced, sweep::Arrangement::Adjacent,
                    sweep::Arrangement::Border, sweep::Arrangement::NarrowZone};
    const int phases = 8; // per module along each axis

    std::printf("pixel-phase sweep, %dx%d, one thread; %zu dictionaries, sides %.0f-%.0f px, "
                "%d sub-module offsets per axis, rotations 0-90 deg step 5\n",
                size.width, size.height, dicts.size(), sides.front(), sides.back(), phases);
    const std::vector<std::string> sets = bench::stringOptions(argc, argv, "--set");
    for (const auto& s : sets)
        std::printf("--set %s (every ThirdEye detector below)\n", s.c_str());
    std::map<std::string, Counts> total;
    int openCvOnlyAll = 0;
    for (const auto& dict : dicts) {
        const std::vector<Detector> detectors = {
            {"ThirdEye default", {"tracker.aruco.dictionary=" + dict}},
            {"ThirdEye default, secondlook=false",
             {"tracker.aruco.dictionary=" + dict, "tracker.aruco.secondlook=false"}},
            {"ThirdEye fast=false",
             {"tracker.aruco.dictionary=" + dict, "tracker.aruco.fast=false"}},
            {"OpenCV detectMarkers default", {}, true}};
        std::vector<std::unique_ptr<MarkerDetector>> te;
        try {
            for (const auto& d : detectors) {
                std::vector<std::string> overrides = d.overrides;
                overrides.insert(overrides.end(), sets.begin(), sets.end());
                te.push_back(d.opencv ? nullptr
                                      : findDetectorBackend("aruco").create(
                                            optionsFrom<TrackerOptions>(overrides)));
            }
        } catch (const Error& e) {
            std::fprintf(stderr, "bench_tracking_phase: --set: %s\n", e.what());
            return 2;
        }
        const auto cvDict = cv::aruco::getPredefinedDictionary(arucoDictionaryId(dict));
        const auto cvParams = cv::aruco::DetectorParameters::create();

        std::printf("\n%s\n%-18s %-8s %7s", dict.c_str(), "arrangement", "cond", "markers");
        for (const auto& d : detectors)
            std::printf(" %14.14s", d.name.c_str());
        std::printf(" %9s\n", "cv-only");
        for (auto arr : arrangements)
            for (auto cond : conditions) {
                Counts c;
                c.missed.assign(detectors.size(), 0);
                c.wrong.assign(detectors.size(), 0);
                c.ms.assign(detectors.size(), 0);
                for (double side : sides) {
                    std::vector<cv::Point2d> offsets;
                    std::vector<double> angles;
                    sweep::Layout l{dict, side, arr, size};
                    std::vector<std::vector<sweep::Placed>> batches;
                    const bool full = arr == sweep::Arrangement::Spaced && !quick;
                    // Axis-aligned: every offset pair.
                    for (int j = 0; j < phases; ++j)
                        for (int i = 0; i < phases; ++i)
                            if (full || i == j || quick)
                                offsets.emplace_back(double(i) / phases, double(j) / phases);
                    batches = sweep::placements(l, offsets, {0.0});
                    // Turned: 8 offsets per angle.
                    offsets.clear();
                    for (int i = 0; i < phases; ++i)
                        offsets.emplace_back(double(i) / phases, double((i * 3) % phases) / phases);
                    for (int a = 5; a <= 90; a += full ? 5 : quick ? 40 : 15)
                        angles.push_back(a);
                    for (auto& b : sweep::placements(l, offsets, angles))
                        batches.push_back(std::move(b));
                    unsigned seed = 1;
                    for (const auto& batch : batches) {
                        const cv::Mat img = sweep::render(l, batch, cond, seed++);
                        c.markers += static_cast<int>(batch.size());
                        std::vector<std::vector<char>> found(detectors.size(),
                                                             std::vector<char>(batch.size(), 0));
                        for (std::size_t k = 0; k < detectors.size(); ++k) {
                            std::vector<Detection> out;
                            const auto t0 = Clock::now();
                            if (detectors[k].opencv) {
                                std::vector<std::vector<cv::Point2f>> corners;
                                std::vector<int> ids;
                                cv::aruco::detectMarkers(img, cvDict, corners, ids, cvParams);
                                for (std::size_t i = 0; i < ids.size(); ++i) {
                                    Detection d;
                                    d.id = ids[i];
                                    for (int q = 0; q < 4; ++q)
                                        d.corners[q] = corners[i][q];
                                    out.push_back(d);
                                }
                            } else {
                                te[k]->detect(img, 0, {0, 0}, out);
                            }
                            c.ms[k] += std::chrono::duration<double, std::milli>(Clock::now() - t0)
                                           .count();
                            for (const auto& d : out) {
                                const int m = sweep::matchPlaced(batch, d.id, d.corners, side);
                                if (m < 0)
                                    ++c.wrong[k];
                                else
                                    found[k][m] = 1;
                            }
                        }
                        for (std::size_t i = 0; i < batch.size(); ++i) {
                            for (std::size_t k = 0; k < detectors.size(); ++k)
                                c.missed[k] += found[k][i] ? 0 : 1;
                            if (found.back()[i] && !found[0][i]) {
                                ++c.openCvOnly;
                                if (c.openCvOnly <= 3)
                                    std::printf("  cv-only: side %.0f angle %.0f centre (%.3f, "
                                                "%.3f) id %d\n",
                                                side, batch[i].angle, batch[i].centre.x,
                                                batch[i].centre.y, batch[i].id);
                            }
                        }
                    }
                }
                std::printf("%-18s %-8s %7d", sweep::name(arr), sweep::name(cond), c.markers);
                for (std::size_t k = 0; k < detectors.size(); ++k)
                    std::printf(" %8d miss%s", c.missed[k], c.wrong[k] ? "!" : " ");
                std::printf(" %9d\n", c.openCvOnly);
                openCvOnlyAll += c.openCvOnly;
                auto& t = total[dict];
                if (t.missed.empty()) {
                    t.missed.assign(detectors.size(), 0);
                    t.wrong.assign(detectors.size(), 0);
                    t.ms.assign(detectors.size(), 0);
                }
                t.markers += c.markers;
                for (std::size_t k = 0; k < detectors.size(); ++k) {
                    t.missed[k] += c.missed[k];
                    t.wrong[k] += c.wrong[k];
                    t.ms[k] += c.ms[k];
                }
            }
        const auto& t = total[dict];
        std::printf("%s total: %d markers;", dict.c_str(), t.markers);
        for (std::size_t k = 0; k < detectors.size(); ++k)
            std::printf(" %s: %d missed, %d false, %.0f ms;", detectors[k].name.c_str(),
                        t.missed[k], t.wrong[k], t.ms[k]);
        std::printf("\n");
    }
    std::printf("\nmarkers OpenCV's default finds and ThirdEye's default misses: %d (goal 0)\n",
                openCvOnlyAll);
    return 0;
}
