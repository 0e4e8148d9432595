// The apriltag backend's fast detector (tracker.apriltag.detector): which
// detector each setting gives, the errors for settings that cannot work, and
// its recall against AprilTag 3 at quaddecimate 1 on a sampled pixel-phase
// sweep (bench_tracking_apriltag runs the whole sweep). Its corner and id
// conventions are in ConventionTest.
#include "PhaseSweep.hpp"
#include "TrackingTestUtil.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/tracking/DetectorRegistry.hpp>
#include <thirdeye/tracking/Tracker.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>

namespace te {
namespace {

using ::testing::HasSubstr;

std::unique_ptr<MarkerDetector> aprilTag(std::vector<std::string> overrides) {
    overrides.insert(overrides.begin(), "tracker.backend=apriltag");
    return findDetectorBackend("apriltag").create(test::optionsWith(overrides));
}

template <class F>
std::string errorOf(F&& fn) {
    try {
        fn();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

// One rendered tag; the detections of `det` on it.
std::vector<Detection> detectOne(MarkerDetector& det, const std::string& dict, int id) {
    sweep::Layout l{dict, 120, sweep::Arrangement::Spaced, {640, 480}};
    auto batches = sweep::placements(l, {{0.3, 0.6}}, {20});
    batches[0][0].id = id;
    const cv::Mat img = sweep::render(l, batches[0], sweep::Condition::Clean);
    std::vector<Detection> out;
    det.detect(img, 0, {0, 0}, out);
    return out;
}

// AprilTag 3 reports its decision margin in grey levels (above 100 for a
// clean tag), the fast detector the aruco backend's (0..1): that tells which
// of the two `auto` chose.
TEST(AprilTagFast, AutoIsFastWhereOpenCvHasTheFamily) {
    for (const char* fam : {"tag36h11", "tag25h9", "tag16h5"}) {
        const std::string dict = std::string("DICT_APRILTAG_") + (fam + 3);
        auto det = aprilTag({std::string("tracker.apriltag.family=") + fam});
        EXPECT_EQ(det->markerSet(), fam);
        const auto out = detectOne(*det, dict, 3);
        ASSERT_EQ(out.size(), 1u) << fam;
        EXPECT_EQ(out[0].id, 3);
        EXPECT_LE(out[0].decisionMargin, 1.0f) << fam << ": not the fast detector";
    }
    auto april3 = aprilTag({"tracker.apriltag.detector=apriltag3"});
    const auto out = detectOne(*april3, "DICT_APRILTAG_36h11", 3);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_GT(out[0].decisionMargin, 1.0f) << "apriltag3 must be AprilTag 3";
}

TEST(AprilTagFast, AutoKeepsAprilTag3ForFamiliesOpenCvLacks) {
    // tagStandard41h12 has no OpenCV dictionary: auto must not fail.
    auto det = aprilTag({"tracker.apriltag.family=tagStandard41h12"});
    EXPECT_EQ(det->markerSet(), "tagStandard41h12");
}

TEST(AprilTagFast, FastForAFamilyOpenCvLacksNamesTheKey) {
    const std::string e = errorOf([] {
        test::optionsWith({"tracker.backend=apriltag", "tracker.apriltag.family=tagStandard41h12",
                           "tracker.apriltag.detector=fast"});
    });
    EXPECT_THAT(e, HasSubstr("tracker.apriltag.detector = fast"));
    EXPECT_THAT(e, HasSubstr("tagStandard41h12"));
    EXPECT_THAT(e, HasSubstr("tag36h11"));
    EXPECT_THAT(e, HasSubstr("set tracker.apriltag.detector = apriltag3 or auto"));
}

TEST(AprilTagFast, UnknownDetectorListsTheValidNames) {
    const std::string e = errorOf([] { test::optionsWith({"tracker.apriltag.detector=quick"}); });
    EXPECT_THAT(e, HasSubstr("tracker.apriltag.detector"));
    EXPECT_THAT(e, HasSubstr("quick"));
    EXPECT_THAT(e, HasSubstr("auto, fast, apriltag3"));
}

TEST(AprilTagFast, BoardMustBeTheFamilysDictionary) {
    const TrackerOptions o =
        test::optionsWith({"tracker.backend=apriltag", "tracker.board.type=grid",
                           "tracker.board.dictionary=DICT_4X4_50"});
    const std::string e = errorOf([&] { makeTracker(o, CameraModel()); });
    EXPECT_THAT(e, HasSubstr("tracker.apriltag.family (tag36h11)"));
    EXPECT_THAT(e, HasSubstr("set it to DICT_APRILTAG_36h11"));
}

struct Tally {
    int markers = 0, refFound = 0, oursFound = 0, refOnly = 0, wrong = 0;
};

// Markers `ours` misses that `ref` finds on the sampled sweep of one side.
Tally compare(MarkerDetector& ours, MarkerDetector& ref, double side, sweep::Condition cond,
              bool report, sweep::Arrangement arr = sweep::Arrangement::Spaced) {
    const std::string dict = "DICT_APRILTAG_36h11";
    sweep::Layout l{dict, side, arr, {1920, 1080}};
    std::vector<cv::Point2d> offsets;
    for (int i = 0; i < 8; ++i)
        offsets.emplace_back(i / 8.0, ((i * 3) % 8) / 8.0);
    Tally t;
    unsigned seed = 1;
    for (const auto& batch : sweep::placements(l, offsets, {0, 5, 30, 45, 60, 85})) {
        const cv::Mat img = sweep::render(l, batch, cond, seed++);
        std::vector<char> a(batch.size(), 0), b(batch.size(), 0);
        std::vector<Detection> out;
        ours.detect(img, 0, {0, 0}, out);
        for (const auto& d : out) {
            const int m = sweep::matchPlaced(batch, d.id, d.corners, side);
            if (m < 0)
                ++t.wrong;
            else
                a[static_cast<std::size_t>(m)] = 1;
        }
        out.clear();
        ref.detect(img, 0, {0, 0}, out);
        for (const auto& d : out) {
            const int m = sweep::matchPlaced(batch, d.id, d.corners, side);
            if (m >= 0)
                b[static_cast<std::size_t>(m)] = 1;
        }
        for (std::size_t i = 0; i < batch.size(); ++i) {
            ++t.markers;
            t.oursFound += a[i];
            t.refFound += b[i];
            bool inside = true;
            for (const auto& c : batch[i].corners)
                inside = inside && c.x >= -0.5f && c.y >= -0.5f && c.x <= img.cols - 0.5f &&
                         c.y <= img.rows - 0.5f;
            if (b[i] && !a[i] && inside) {
                ++t.refOnly;
                if (report)
                    ADD_FAILURE() << "tag36h11 side " << side << " " << sweep::name(cond)
                                  << ": missed at (" << batch[i].centre.x << ", "
                                  << batch[i].centre.y << ") turned " << batch[i].angle
                                  << " deg, which AprilTag 3 at quaddecimate 1 finds";
            }
        }
    }
    return t;
}

TEST(AprilTagFast, FindsEveryTagAprilTag3AtDecimate1FindsOnASampledPhaseSweep) {
    auto ours = aprilTag({});
    auto ref = aprilTag({"tracker.apriltag.detector=apriltag3", "tracker.apriltag.quaddecimate=1"});
    for (double side : {48.0, 56.0, 64.0, 102.0, 196.0})
        for (auto cond : {sweep::Condition::Clean, sweep::Condition::Blur1,
                          sweep::Condition::Noise4, sweep::Condition::Jpeg75}) {
            const Tally t = compare(*ours, *ref, side, cond, true);
            EXPECT_EQ(t.markers, 48);
            EXPECT_EQ(t.refOnly, 0) << side << " " << sweep::name(cond);
            EXPECT_EQ(t.wrong, 0) << side << " " << sweep::name(cond);
            // The comparison means something only where the reference finds.
            EXPECT_GE(t.refFound, 44) << side << " " << sweep::name(cond);
        }
}

// Tags touching the image border (their bounding box 1 px from it), wholly
// inside the image: AprilTag 3 finds them, so must the fast detector.
TEST(AprilTagFast, FindsTagsTouchingTheImageBorder) {
    auto ours = aprilTag({});
    auto ref = aprilTag({"tracker.apriltag.detector=apriltag3", "tracker.apriltag.quaddecimate=1"});
    for (double side : {48.0, 56.0, 102.0})
        for (auto cond : {sweep::Condition::Clean, sweep::Condition::Blur1}) {
            const Tally t = compare(*ours, *ref, side, cond, true, sweep::Arrangement::Border);
            EXPECT_EQ(t.refOnly, 0) << side << " " << sweep::name(cond);
            EXPECT_EQ(t.wrong, 0) << side << " " << sweep::name(cond);
        }
}

// The comparison above can fail: a fast detector told not to look for tags
// below 192 px (minmarkersize 0.1 at 1920; it searches to 0.6 of that,
// 115 px) misses the 64 px ones AprilTag 3 finds, and compare() counts them.
TEST(AprilTagFast, RecallComparisonSeesMisses) {
    auto ours = aprilTag({"tracker.aruco.minmarkersize=0.1"});
    auto ref = aprilTag({"tracker.apriltag.detector=apriltag3", "tracker.apriltag.quaddecimate=1"});
    const Tally t = compare(*ours, *ref, 64, sweep::Condition::Clean, false);
    EXPECT_GE(t.refOnly, 20) << "found " << t.oursFound << " of " << t.markers;
}

} // namespace
} // namespace te
