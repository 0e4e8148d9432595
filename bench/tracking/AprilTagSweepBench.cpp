// Recall of the apriltag backend's fast detector (tracker.apriltag.detector
// = fast, the default for tag16h5/25h9/36h10/36h11) against AprilTag 3
// itself at quaddecimate 1 (its best recall) and 2, case by case, on
//   - the pixel-phase sweep (PhaseSweep.hpp: 1920x1080, sides 48-600 px,
//     8 sub-module offsets per axis, 0-90 degrees, clean / blur sigma 1 /
//     noise sigma 4 / JPEG 75; spaced, adjacent, at the border, narrow quiet
//     zone), and
//   - the accuracy sweep (bench::sweepScene, 1280x720, one marker 60-400 px
//     at 10-60 degrees per frame, noise and a light gradient).
// Printed: markers each detector misses per condition, and every marker
// AprilTag 3 at decimate 1 finds that the fast default misses (the goal:
// none; tags with a corner outside the image are counted apart), with the
// time each detector took over the same images.
//
//   bench_tracking_apriltag [--quick] [--family tag36h11] [--frames N]
//                           [--arrangements spaced,adjacent,border,narrow]
#include "PhaseSweep.hpp"

#include <algorithm>
#include <bench/TrackingCommon.hpp>
#include <chrono>
#include <cstdio>
#include <memory>
#include <opencv2/core/utility.hpp>
#include <thirdeye/markers/MarkerFamily.hpp>
#include <thirdeye/tracking/DetectorRegistry.hpp>

namespace {

using namespace te;
using Clock = std::chrono::steady_clock;

struct Detector {
    std::string name;
    std::vector<std::string> overrides;
};

// Index of the reference detector (AprilTag 3 at decimate 1) and ours.
constexpr std::size_t kOurs = 0, kRef = 1;

} // namespace

int main(int argc, char** argv) {
    const bool quick = bench::hasFlag(argc, argv, "--quick");
    const std::string family = bench::stringOption(argc, argv, "--family", "tag36h11");
    const int frames = bench::intOption(argc, argv, "--frames", quick ? 8 : 96);
    cv::setNumThreads(1);
    const std::string dict = MarkerFamily::byName(family).openCvDictionary();
    const std::string fam = "tracker.apriltag.family=" + family;
    const std::vector<Detector> detectors = {
        {"fast (default)", {"tracker.backend=apriltag", fam}},
        {"AprilTag 3 dec 1",
         {"tracker.backend=apriltag", fam, "tracker.apriltag.detector=apriltag3",
          "tracker.apriltag.quaddecimate=1"}},
        {"AprilTag 3 dec 2",
         {"tracker.backend=apriltag", fam, "tracker.apriltag.detector=apriltag3"}},
    };
    std::vector<std::unique_ptr<MarkerDetector>> det;
    for (const auto& d : detectors)
        det.push_back(
            findDetectorBackend("apriltag").create(optionsFrom<TrackerOptions>(d.overrides)));

    const std::vector<double> sides =
        quick ? std::vector<double>{48, 102, 196}
              : std::vector<double>{48, 56, 64, 80, 102, 128, 160, 196, 256, 320, 420, 600};
    const std::vector<sweep::Condition> conditions =
        quick ? std::vector<sweep::Condition>{sweep::Condition::Clean, sweep::Condition::Jpeg75}
              : std::vector<sweep::Condition>{sweep::Condition::Clean, sweep::Condition::Blur1,
                                              sweep::Condition::Noise4, sweep::Condition::Jpeg75};
    std::vector<sweep::Arrangement> arrangements =
        quick ? std::vector<sweep::Arrangement>{sweep::Arrangement::Spaced}
              : std::vector<sweep::Arrangement>{
                    sweep::Arrangement::Spaced, sweep::Arrangement::Adjacent,
                    sweep::Arrangement::Border, sweep::Arrangement::NarrowZone};
    // --arrangements spaced,adjacent,border,narrow: a subset (to split a run).
    const std::string only = bench::stringOption(argc, argv, "--arrangements", "");
    if (!only.empty()) {
        std::vector<sweep::Arrangement> picked;
        const std::pair<const char*, sweep::Arrangement> keys[] = {
            {"spaced", sweep::Arrangement::Spaced},
            {"adjacent", sweep::Arrangement::Adjacent},
            {"border", sweep::Arrangement::Border},
            {"narrow", sweep::Arrangement::NarrowZone}};
        for (const auto& [key, a] : keys)
            if (only.find(key) != std::string::npos)
                picked.push_back(a);
        arrangements = picked;
    }
    const int phases = 8;
    std::printf("apriltag backend, %s (%s): fast detector against AprilTag 3, one thread\n",
                family.c_str(), dict.c_str());
    std::printf("\npixel-phase sweep, 1920x1080, sides %.0f-%.0f px, %d sub-module offsets per "
                "axis, rotations 0-90 deg\n",
                sides.front(), sides.back(), phases);
    std::printf("%-18s %-8s %7s", "arrangement", "cond", "markers");
    for (const auto& d : detectors)
        std::printf(" %16s", d.name.c_str());
    std::printf(" %9s\n", "ref-only");
    std::vector<int> totalMissed(detectors.size(), 0), totalWrong(detectors.size(), 0);
    std::vector<double> totalMs(detectors.size(), 0);
    int totalMarkers = 0, refOnlyAll = 0, clippedAll = 0, images = 0;
    for (auto arr : arrangements)
        for (auto cond : conditions) {
            int markers = 0, refOnly = 0, refOnlyClipped = 0;
            std::vector<int> missed(detectors.size(), 0), wrong(detectors.size(), 0);
            for (double side : sides) {
                sweep::Layout l{dict, side, arr, {1920, 1080}};
                const bool full = arr == sweep::Arrangement::Spaced && !quick;
                std::vector<cv::Point2d> offsets;
                for (int j = 0; j < phases; ++j)
                    for (int i = 0; i < phases; ++i)
                        if (full || i == j || quick)
                            offsets.emplace_back(double(i) / phases, double(j) / phases);
                auto batches = sweep::placements(l, offsets, {0.0});
                offsets.clear();
                for (int i = 0; i < phases; ++i)
                    offsets.emplace_back(double(i) / phases, double((i * 3) % phases) / phases);
                std::vector<double> angles;
                for (int a = 5; a <= 90; a += full ? 5 : quick ? 40 : 15)
                    angles.push_back(a);
                for (auto& b : sweep::placements(l, offsets, angles))
                    batches.push_back(std::move(b));
                unsigned seed = 1;
                for (const auto& batch : batches) {
                    const cv::Mat img = sweep::render(l, batch, cond, seed++);
                    ++images;
                    markers += static_cast<int>(batch.size());
                    std::vector<std::vector<char>> found(detectors.size(),
                                                         std::vector<char>(batch.size(), 0));
                    for (std::size_t k = 0; k < detectors.size(); ++k) {
                        std::vector<Detection> out;
                        const auto t0 = Clock::now();
                        det[k]->detect(img, 0, {0, 0}, out);
                        totalMs[k] +=
                            std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
                        for (const auto& d : out) {
                            const int m = sweep::matchPlaced(batch, d.id, d.corners, side);
                            if (m < 0)
                                ++wrong[k];
                            else
                                found[k][static_cast<std::size_t>(m)] = 1;
                        }
                    }
                    for (std::size_t i = 0; i < batch.size(); ++i) {
                        for (std::size_t k = 0; k < detectors.size(); ++k)
                            missed[k] += found[k][i] ? 0 : 1;
                        if (found[kRef][i] && !found[kOurs][i]) {
                            // A corner outside the image (the layout's
                            // sub-module offset can push a turned marker
                            // over the edge): AprilTag 3 extrapolates such
                            // quads, ArUco needs the whole contour. Counted
                            // apart from the goal's fully visible tags.
                            bool inside = true;
                            for (const auto& c : batch[i].corners)
                                inside = inside && c.x >= -0.5f && c.y >= -0.5f &&
                                         c.x <= img.cols - 0.5f && c.y <= img.rows - 0.5f;
                            if (!inside) {
                                ++refOnlyClipped;
                                continue;
                            }
                            ++refOnly;
                            if (refOnly <= 5)
                                std::printf("  ref-only: side %.0f angle %.0f centre (%.3f, "
                                            "%.3f) id %d\n",
                                            side, batch[i].angle, batch[i].centre.x,
                                            batch[i].centre.y, batch[i].id);
                        }
                    }
                }
            }
            std::printf("%-18s %-8s %7d", sweep::name(arr), sweep::name(cond), markers);
            for (std::size_t k = 0; k < detectors.size(); ++k)
                std::printf(" %10d miss%s", missed[k], wrong[k] ? "!" : " ");
            std::printf(" %9d", refOnly);
            if (refOnlyClipped)
                std::printf(" (+%d with a corner outside the image)", refOnlyClipped);
            std::printf("\n");
            clippedAll += refOnlyClipped;
            std::fflush(stdout);
            totalMarkers += markers;
            refOnlyAll += refOnly;
            for (std::size_t k = 0; k < detectors.size(); ++k) {
                totalMissed[k] += missed[k];
                totalWrong[k] += wrong[k];
            }
        }
    std::printf("phase sweep total: %d markers in %d images;", totalMarkers, images);
    for (std::size_t k = 0; k < detectors.size(); ++k)
        std::printf(" %s: %d missed, %d false, %.1f ms/image;", detectors[k].name.c_str(),
                    totalMissed[k], totalWrong[k], totalMs[k] / std::max(1, images));
    std::printf("\nphase sweep: markers AprilTag 3 at decimate 1 finds and the fast default "
                "misses: %d (goal 0); and %d with a corner outside the image\n",
                refOnlyAll, clippedAll);

    // The accuracy sweep's views, by id per frame (one tracker per detector,
    // reset per frame: independent views).
    const SyntheticOptions so = bench::sweepScene({1280, 720}, dict, 21);
    SyntheticScene scene(so);
    std::vector<std::unique_ptr<Tracker>> trackers;
    for (const auto& d : detectors) {
        const bench::Setting s{d.name, d.overrides, dict};
        trackers.push_back(
            makeTracker(bench::optionsFor(s, so.markerSize), CameraModel(scene.camera(), "s")));
    }
    std::vector<bench::Match> match(detectors.size());
    int refOnlySweep = 0;
    Frame f;
    for (int i = 0; i < frames; ++i) {
        scene.render(i, f);
        std::vector<std::vector<int>> ids(detectors.size());
        for (std::size_t k = 0; k < detectors.size(); ++k) {
            trackers[k]->reset();
            for (const auto& m : trackers[k]->findMarkers(f))
                ids[k].push_back(m.id);
            const auto mt = bench::match(f, ids[k]);
            match[k].expected += mt.expected;
            match[k].found += mt.found;
            match[k].falsePositives += mt.falsePositives;
        }
        for (const auto& t : f.truth->markers) {
            if (!t.fullyVisible)
                continue;
            auto has = [&](std::size_t k) {
                return std::find(ids[k].begin(), ids[k].end(), t.id) != ids[k].end();
            };
            if (has(kRef) && !has(kOurs)) {
                ++refOnlySweep;
                std::printf("  ref-only: frame %d id %d, %.0f px wide, %.0f deg\n", i, t.id,
                            t.apparentWidth, t.viewAngle);
            }
        }
    }
    std::printf("\naccuracy sweep, 1280x720, %d views:", frames);
    for (std::size_t k = 0; k < detectors.size(); ++k)
        std::printf(" %s %d/%d found, %d false;", detectors[k].name.c_str(), match[k].found,
                    match[k].expected, match[k].falsePositives);
    std::printf("\naccuracy sweep: markers AprilTag 3 at decimate 1 finds and the fast default "
                "misses: %d (goal 0)\n",
                refOnlySweep);
    return 0;
}
