// Accuracy with known answers: synthetic frames from the input module's
// SyntheticScene (ground truth exact), per backend with its default settings.
// The sweep draws one marker per frame, 60-400 px wide, seen at 10-60 degrees
// from its normal, with noise, a lighting gradient and lens distortion.
#include "TrackingTestUtil.hpp"

#include <cmath>
#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <thirdeye/core/Stats.hpp>
#include <thirdeye/input/SyntheticScene.hpp>
#include <thirdeye/tracking/Tracker.hpp>

namespace te {
namespace {

struct Errors {
    std::vector<double> corner, rotation, translation, projection;
    int expected = 0, found = 0, falseIds = 0;
};

SyntheticOptions sweep(const std::string& dictionary, std::vector<int> ids) {
    SyntheticOptions o;
    o.size = {960, 540};
    o.pixelFormat = PixelFormat::GRAY;
    o.dictionary = dictionary;
    o.ids = std::move(ids);
    o.seed = 11;
    o.trajectory.mode = SyntheticTrajectory::Mode::Sweep;
    o.trajectory.angleMin = 10;
    o.trajectory.angleMax = 60;
    o.trajectory.widthMin = 60;
    o.trajectory.widthMax = 400;
    o.distortion = {0.08, -0.12, 0.0005, -0.0003, 0.0};
    return o;
}

const MarkerInfo* findId(const std::vector<MarkerInfo>& ms, int id) {
    for (const auto& m : ms)
        if (m.id == id)
            return &m;
    return nullptr;
}

// Pixel where projection * modelMatrix puts a marker point (OpenCV convention).
cv::Point2d projectGl(const glm::mat4& P, const glm::mat4& M, const cv::Point3f& p, cv::Size s) {
    const glm::vec4 c = P * M * glm::vec4(p.x, p.y, p.z, 1);
    return {(c.x / c.w + 1) * 0.5 * s.width - 0.5, (1 - c.y / c.w) * 0.5 * s.height - 0.5};
}

Errors measure(const SyntheticOptions& so, const std::vector<std::string>& overrides, int frames) {
    SyntheticScene scene(so);
    std::vector<std::string> o = overrides;
    o.push_back("tracker.patternwidth=" + std::to_string(so.markerSize));
    auto tracker = makeTracker(test::optionsWith(o), CameraModel(scene.camera(), "synthetic"));
    Errors e;
    Frame f;
    const auto obj = markerObjectPoints(so.markerSize);
    for (int i = 0; i < frames; ++i) {
        scene.render(i, f);
        tracker->reset(); // independent views: no temporal help
        const auto& found = tracker->findMarkers(f);
        for (const MarkerInfo& m : found) {
            bool known = false;
            for (const auto& t : f.truth->markers)
                known = known || t.id == m.id;
            e.falseIds += known ? 0 : 1;
        }
        for (const MarkerTruth& t : f.truth->markers) {
            // The population: 60-400 px wide, 10-60 degrees from the
            // normal (other markers of the table may show, steeper).
            if (!t.fullyVisible || t.viewAngle < 10 || t.viewAngle > 60 || t.apparentWidth < 60 ||
                t.apparentWidth > 400)
                continue;
            ++e.expected;
            const MarkerInfo* m = findId(found, t.id);
            if (!m)
                continue;
            ++e.found;
            for (int k = 0; k < 4; ++k)
                e.corner.push_back(cv::norm(m->corners[k] - t.corners[k]));
            e.rotation.push_back(rotationAngleDeg(m->rvec, t.rvec));
            e.translation.push_back(cv::norm(m->tvec - t.tvec) / cv::norm(t.tvec));
            // projection * modelMatrix against the detected corners, in the
            // undistorted image the projection describes.
            std::vector<cv::Point2f> und;
            tracker->camera().undistortPoints({m->corners.begin(), m->corners.end()}, und);
            const glm::mat4 P = tracker->projectionMatrix();
            for (int k = 0; k < 4; ++k)
                e.projection.push_back(cv::norm(projectGl(P, m->modelMatrix, obj[k], f.size) -
                                                cv::Point2d(und[k].x, und[k].y)));
        }
    }
    return e;
}

// Upper bounds on the errors, per backend: 2-3x what the sweep measures
// (the measured figure is written beside each), so a real loss of accuracy
// fails while a different but equally good refinement passes.
struct Bounds {
    double cornerMedian;      // px
    double cornerWorst;       // px: a corner several pixels off is a visibly wrong pose
    double rotationMedian;    // degrees
    double translationMedian; // fraction of the distance
    double projectionWorst;   // px, projection * modelMatrix vs the detected corners
};

void expectAccurate(const Errors& e, const char* what, const Bounds& b) {
    ASSERT_GT(e.expected, 0) << what;
    std::cout << what << ": found " << e.found << "/" << e.expected << ", corner median "
              << percentile(e.corner, 50) << " px (worst " << percentile(e.corner, 100)
              << "), rotation median " << percentile(e.rotation, 50) << " deg, translation median "
              << 100 * percentile(e.translation, 50) << " %, projection max "
              << percentile(e.projection, 100) << " px\n";
    EXPECT_GE(e.found, e.expected * 9 / 10) << what << ": detection rate";
    EXPECT_EQ(e.falseIds, 0) << what;
    EXPECT_LE(percentile(e.corner, 50), b.cornerMedian) << what << ": median corner error, px";
    EXPECT_LE(percentile(e.corner, 100), b.cornerWorst) << what << ": worst corner error, px";
    EXPECT_LE(percentile(e.rotation, 50), b.rotationMedian)
        << what << ": median rotation error, deg";
    EXPECT_LE(percentile(e.translation, 50), b.translationMedian)
        << what << ": median translation error / distance";
    EXPECT_LE(percentile(e.projection, 100), b.projectionWorst)
        << what << ": projection * modelMatrix vs corners, px";
}

TEST(AccuracyTest, ArucoDefaultsOnSyntheticSweep) {
    expectAccurate(measure(sweep("DICT_6X6_250", {3, 17, 42}), {}, 24), "aruco",
                   {.cornerMedian = 0.2,        // measured 0.077 px
                    .cornerWorst = 1.0,         // measured 0.49 px
                    .rotationMedian = 0.2,      // measured 0.068 deg
                    .translationMedian = 0.001, // measured 0.042 %
                    .projectionWorst = 0.5});   // measured 0.42 px (kept: already 1.2x)
}

TEST(AccuracyTest, AprilTag3DefaultsOnTag36h11Sweep) {
    expectAccurate(measure(sweep("DICT_APRILTAG_36h11", {0, 9, 300}),
                           {"tracker.backend=apriltag", "tracker.apriltag.detector=apriltag3"}, 24),
                   "apriltag",
                   {.cornerMedian = 0.2,         // measured 0.071 px
                    .cornerWorst = 1.0,          // measured 0.40 px
                    .rotationMedian = 0.15,      // measured 0.054 deg
                    .translationMedian = 0.0012, // measured 0.049 %
                    .projectionWorst = 0.3});    // measured 0.11 px
}

// The apriltag backend's default detector (fast: the aruco search with
// DICT_APRILTAG_36h11) holds the aruco default's bounds.
TEST(AccuracyTest, AprilTagFastDefaultOnTag36h11Sweep) {
    expectAccurate(
        measure(sweep("DICT_APRILTAG_36h11", {0, 9, 300}), {"tracker.backend=apriltag"}, 24),
        "apriltag fast",
        {.cornerMedian = 0.2,        // measured 0.074 px
         .cornerWorst = 1.0,         // measured 0.49 px
         .rotationMedian = 0.2,      // measured 0.068 deg
         .translationMedian = 0.001, // measured 0.042 %
         .projectionWorst = 0.5});   // measured 0.42 px
}

TEST(AccuracyTest, FilterLowersJitterOfAStaticCamera) {
    SyntheticOptions so;
    so.size = {640, 360};
    so.pixelFormat = PixelFormat::GRAY;
    so.ids = {4};
    so.trajectory.mode = SyntheticTrajectory::Mode::Static;
    so.trajectory.distance = 0.5;
    so.trajectory.elevation = 60;
    so.degrade.noise = 6;
    SyntheticScene scene(so);
    const CameraModel cam(scene.camera(), "synthetic");
    auto off = makeTracker(test::optionsWith({"tracker.patternwidth=0.05"}), cam);
    auto on = makeTracker(
        test::optionsWith({"tracker.patternwidth=0.05", "tracker.filter.enabled=true"}), cam);
    std::vector<cv::Vec3d> tOff, tOn;
    Frame f;
    for (int i = 0; i < 40; ++i) {
        scene.render(i, f); // same view, fresh noise each frame
        const auto& a = off->findMarkers(f);
        const auto& b = on->findMarkers(f);
        ASSERT_EQ(a.size(), 1u);
        ASSERT_EQ(b.size(), 1u);
        EXPECT_TRUE(b[0].filtered);
        if (i < 10)
            continue; // let the filter settle
        tOff.push_back(a[0].tvec);
        tOn.push_back(b[0].tvec);
    }
    auto jitter = [](const std::vector<cv::Vec3d>& v) {
        cv::Vec3d mean(0, 0, 0);
        for (const auto& x : v)
            mean += x;
        mean *= 1.0 / static_cast<double>(v.size());
        double s = 0;
        for (const auto& x : v)
            s += cv::norm(x - mean) * cv::norm(x - mean);
        return std::sqrt(s / static_cast<double>(v.size()));
    };
    const double jOff = jitter(tOff), jOn = jitter(tOn);
    std::cout << "translation jitter: filter off " << jOff * 1000 << " mm, on " << jOn * 1000
              << " mm\n";
    EXPECT_GT(jOff, 0.0);
    EXPECT_LT(jOn, 0.6 * jOff);
}

TEST(AccuracyTest, VideoFastPathFindsWhatTheFullSearchFinds) {
    SyntheticOptions so;
    so.size = {960, 540};
    so.pixelFormat = PixelFormat::GRAY;
    so.ids = {1, 2, 3, 4};
    so.trajectory.mode = SyntheticTrajectory::Mode::Orbit;
    so.trajectory.period = 40;
    SyntheticScene scene(so);
    const CameraModel cam(scene.camera(), "synthetic");
    auto full = makeTracker(test::optionsWith({"tracker.patternwidth=0.05"}), cam);
    auto fast =
        makeTracker(test::optionsWith({"tracker.patternwidth=0.05", "tracker.video.enabled=true",
                                       "tracker.video.fullsearchinterval=8"}),
                    cam);
    Frame f;
    int nFull = 0, nFast = 0, fastFrames = 0;
    double worst = 0;
    for (int i = 0; i < 24; ++i) {
        scene.render(i, f);
        const auto a = full->findMarkers(f);
        const auto& r = fast->track(f);
        nFull += static_cast<int>(a.size());
        nFast += static_cast<int>(r.markers.size());
        fastFrames += r.fullSearch ? 0 : 1;
        for (const auto& m : r.markers)
            if (const MarkerInfo* ref = findId(a, m.id))
                for (int k = 0; k < 4; ++k)
                    worst = std::max(worst, cv::norm(m.corners[k] - ref->corners[k]));
    }
    EXPECT_GT(nFull, 0);
    EXPECT_EQ(nFast, nFull);
    EXPECT_GE(fastFrames, 15); // most frames took the fast path
    EXPECT_LT(worst, 0.5);     // same corners, up to refinement differences
}

} // namespace
} // namespace te

namespace te {
namespace {

// A marker seen head-on: its two IPPE poses fit almost equally well and the
// better fit alternates between them with the noise — the pose "flips". The
// tracker keeps the branch nearest the previous frame's pose. A flip is
// counted when the pose reported is the farther of the two solutions from
// the previous frame's pose.
TEST(AccuracyTest, HeadOnMarkerDoesNotFlip) {
    SyntheticOptions so;
    so.size = {640, 360};
    so.pixelFormat = PixelFormat::GRAY;
    so.ids = {4};
    so.trajectory.mode = SyntheticTrajectory::Mode::Static;
    so.trajectory.distance = 0.5;
    so.trajectory.elevation = 90;
    so.degrade.noise = 4;
    SyntheticScene scene(so);
    const CameraModel cam(scene.camera(), "synthetic");
    auto tracker = makeTracker(test::optionsWith({"tracker.patternwidth=0.05"}), cam);
    auto bestFit = makeTracker(
        test::optionsWith({"tracker.patternwidth=0.05", "tracker.pose.ambiguityratio=1"}), cam);
    auto flipped = [](const MarkerInfo& m, const cv::Vec3d& previous) {
        if (m.solutionCount < 2)
            return false;
        const auto& other = m.solutions[static_cast<std::size_t>(1 - m.chosen)];
        return rotationAngleDeg(m.rvec, previous) > rotationAngleDeg(other.rvec, previous);
    };
    int flips = 0, bestFitFlips = 0, ambiguous = 0;
    cv::Vec3d previous, previousBest;
    Frame f;
    const int n = 50;
    for (int i = 0; i < n; ++i) {
        scene.render(i, f);
        const auto& a = tracker->findMarkers(f);
        const auto& b = bestFit->findMarkers(f);
        ASSERT_EQ(a.size(), 1u);
        ASSERT_EQ(b.size(), 1u);
        ambiguous += a[0].ambiguous ? 1 : 0;
        if (i > 0) {
            flips += flipped(a[0], previous) ? 1 : 0;
            bestFitFlips += flipped(b[0], previousBest) ? 1 : 0;
        }
        previous = a[0].rvec;
        previousBest = b[0].rvec;
    }
    std::cout << "head-on: ambiguous " << ambiguous << "/" << n << ", flips: tracker " << flips
              << ", best fit " << bestFitFlips << "\n";
    EXPECT_GT(ambiguous, n / 2);
    EXPECT_GE(bestFitFlips, 10); // the problem is real here
    EXPECT_LE(flips, 3);         // left: frames not flagged ambiguous
    EXPECT_LE(5 * flips, bestFitFlips);
}

} // namespace
} // namespace te
