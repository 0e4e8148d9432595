// Corner order, pixel convention and ids: both backends must report the
// same corners, in the same order, for the same printed marker.
#include "TrackingTestUtil.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <thirdeye/tracking/Tracker.hpp>

namespace te {
namespace {

using test::optionsWith;

struct Rendered {
    cv::Mat image;
    std::array<cv::Point2f, 4> corners;
    cv::Matx33d K;
};

Rendered render(const std::string& dict, int id, const cv::Vec3d& rvec, const cv::Vec3d& tvec,
                cv::Size size = {640, 480}) {
    Rendered r;
    r.K = test::pinhole(600, size);
    r.image = cv::Mat(size, CV_8UC1, cv::Scalar(160));
    test::renderMarker(r.image, r.K, dict, id, 0.05, rvec, tvec);
    r.corners = test::projectCorners(r.K, 0.05, rvec, tvec);
    return r;
}

double maxCornerError(const MarkerInfo& m, const std::array<cv::Point2f, 4>& truth) {
    double e = 0;
    for (int k = 0; k < 4; ++k)
        e = std::max(e, cv::norm(m.corners[k] - truth[k]));
    return e;
}

// A marker rotated in its plane and tilted, so that a wrong corner order or
// a half-pixel shift shows.
const cv::Vec3d kRvec = test::facing({0.35, -0.25, 0.6});
const cv::Vec3d kTvec(0.01, -0.005, 0.3);

TEST(ConventionTest, ArucoCornersMatchTheRenderedMarker) {
    const Rendered r = render("DICT_6X6_250", 23, kRvec, kTvec);
    auto tracker = makeTracker(optionsWith({"tracker.patternwidth=0.05"}),
                               CameraModel(CameraIntrinsics{r.K, {}, r.image.size()}));
    const auto& found = tracker->findMarkers(test::grayFrame(r.image));
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].id, 23);
    EXPECT_LT(maxCornerError(found[0], r.corners), 0.3);
}

TEST(ConventionTest, AprilTagCornersAndIdsMatchArucoDrawnTag36h11) {
    for (int id : {0, 7, 42, 586}) {
        const Rendered r = render("DICT_APRILTAG_36h11", id, kRvec, kTvec);
        auto tracker = makeTracker(
            optionsWith({"tracker.backend=apriltag", "tracker.apriltag.detector=apriltag3",
                         "tracker.patternwidth=0.05"}),
            CameraModel(CameraIntrinsics{r.K, {}, r.image.size()}));
        const auto& found = tracker->findMarkers(test::grayFrame(r.image));
        ASSERT_EQ(found.size(), 1u) << "id " << id;
        EXPECT_EQ(found[0].id, id);
        EXPECT_LT(maxCornerError(found[0], r.corners), 0.3) << "id " << id;
        // Same pose as the truth: same corner order means same rotation.
        EXPECT_LT(rotationAngleDeg(found[0].rvec, kRvec), 1.0);
    }
}

TEST(ConventionTest, BothBackendsAgreeOnTheSameTag) {
    const Rendered r = render("DICT_APRILTAG_36h11", 5, kRvec, kTvec);
    const CameraModel cam(CameraIntrinsics{r.K, {}, r.image.size()});
    auto aruco = makeTracker(
        optionsWith({"tracker.aruco.dictionary=DICT_APRILTAG_36h11", "tracker.patternwidth=0.05"}),
        cam);
    auto april =
        makeTracker(optionsWith({"tracker.backend=apriltag", "tracker.apriltag.detector=apriltag3",
                                 "tracker.patternwidth=0.05"}),
                    cam);
    const auto a = aruco->findMarkers(test::grayFrame(r.image));
    const auto b = april->findMarkers(test::grayFrame(r.image));
    ASSERT_EQ(a.size(), 1u);
    ASSERT_EQ(b.size(), 1u);
    EXPECT_EQ(a[0].id, b[0].id);
    for (int k = 0; k < 4; ++k)
        EXPECT_LT(cv::norm(a[0].corners[k] - b[0].corners[k]), 0.4) << k;
}

// tracker.apriltag.detector = fast (the default for these families) and
// AprilTag 3 report the same id, the same corners in the same order (within
// 0.4 px of each other, 0.3 px of the truth) and so the same pose, for every
// family both have (tag36h10 is not offered), at several ids and two views.
TEST(ConventionTest, FastAndAprilTag3DetectorsAgreeOnEveryFamily) {
    struct Family {
        const char* name;
        const char* dict;
        std::vector<int> ids;
    };
    const std::vector<Family> families = {{"tag16h5", "DICT_APRILTAG_16h5", {0, 11, 29}},
                                          {"tag25h9", "DICT_APRILTAG_25h9", {0, 13, 34}},
                                          {"tag36h11", "DICT_APRILTAG_36h11", {0, 42, 586}}};
    const std::vector<cv::Vec3d> views = {kRvec, test::facing({-0.3, 0.2, 2.4})};
    for (const Family& f : families)
        for (int id : f.ids)
            for (const cv::Vec3d& rvec : views) {
                const Rendered r = render(f.dict, id, rvec, kTvec);
                const CameraModel cam(CameraIntrinsics{r.K, {}, r.image.size()});
                const std::string fam = std::string("tracker.apriltag.family=") + f.name;
                auto fast = makeTracker(
                    optionsWith({"tracker.backend=apriltag", fam, "tracker.apriltag.detector=fast",
                                 "tracker.patternwidth=0.05"}),
                    cam);
                auto april = makeTracker(optionsWith({"tracker.backend=apriltag", fam,
                                                      "tracker.apriltag.detector=apriltag3",
                                                      "tracker.patternwidth=0.05"}),
                                         cam);
                const auto a = fast->findMarkers(test::grayFrame(r.image));
                const auto b = april->findMarkers(test::grayFrame(r.image));
                ASSERT_EQ(a.size(), 1u) << f.name << " id " << id;
                ASSERT_EQ(b.size(), 1u) << f.name << " id " << id;
                EXPECT_EQ(a[0].id, id) << f.name;
                EXPECT_EQ(b[0].id, id) << f.name;
                for (int k = 0; k < 4; ++k)
                    EXPECT_LT(cv::norm(a[0].corners[k] - b[0].corners[k]), 0.4)
                        << f.name << " id " << id << " corner " << k;
                EXPECT_LT(maxCornerError(a[0], r.corners), 0.3) << f.name << " id " << id;
                EXPECT_LT(rotationAngleDeg(a[0].rvec, rvec), 1.0) << f.name << " id " << id;
                EXPECT_LT(rotationAngleDeg(a[0].rvec, b[0].rvec), 1.0) << f.name << " id " << id;
            }
}

} // namespace
} // namespace te
