// Real photographs with known answers (../shared/data/README.md).
#include "TrackingTestUtil.hpp"

#include <SharedData.hpp>
#include <algorithm>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/tracking/Tracker.hpp>

namespace te {
namespace {

Frame load(const std::filesystem::path& p) {
    Frame f;
    f.pixels = cv::imread(p.string(), cv::IMREAD_COLOR);
    f.format = PixelFormat::BGR;
    f.size = f.pixels.size();
    f.origin = p.string();
    return f;
}

std::set<int> ids(const std::vector<MarkerInfo>& ms) {
    std::set<int> s;
    for (const auto& m : ms)
        s.insert(m.id);
    return s;
}

CameraModel tutorialCamera() {
    auto dir = test::findSharedData();
    return CameraModel::fromFile(*dir / "calibration/opencv_tutorial_camera_charuco.yml");
}

const std::vector<std::string> kCharuco = {
    "tracker.board.type=charuco",    "tracker.board.columns=5",       "tracker.board.rows=7",
    "tracker.board.squaresize=0.04", "tracker.board.markersize=0.02", "tracker.patternwidth=0.02"};

TEST(PhotoTest, SingleMarkersGiveExactlyTheSixIds) {
    TE_REQUIRE_SHARED(path, "photos/singlemarkersoriginal.jpg");
    for (const char* fast : {"true", "false"}) {
        auto t = makeTracker(test::optionsWith({std::string("tracker.aruco.fast=") + fast}),
                             tutorialCamera());
        const auto& found = t->findMarkers(load(path));
        EXPECT_EQ(ids(found), (std::set<int>{23, 40, 62, 98, 124, 203})) << "fast=" << fast;
        EXPECT_EQ(found.size(), 6u);
        for (const auto& m : found) {
            EXPECT_LT(m.reprojectionError, 1.0) << m.id;
            EXPECT_GT(m.tvec[2], 0) << m.id;
        }
    }
}

TEST(PhotoTest, CalibrationWithoutSizeIsAssumedAtTheFrameSizeOnce) {
    TE_REQUIRE_SHARED(path, "photos/singlemarkersoriginal.jpg");
    TE_REQUIRE_SHARED(calib, "calibration/opencv_tutorial_camera.yml");
    LogCapture log;
    auto t = makeTracker(test::optionsWith(), CameraModel::fromFile(calib));
    EXPECT_EQ(t->findMarkers(load(path)).size(), 6u);
    EXPECT_EQ(t->findMarkers(load(path)).size(), 6u);
    int warnings = 0;
    for (const auto& e : log.entries())
        warnings += e.text.find("has no image_width/image_height") != std::string::npos ? 1 : 0;
    EXPECT_EQ(warnings, 1);
    EXPECT_TRUE(log.contains("frame size 640x480"));
    EXPECT_NEAR(t->camera().intrinsics().fx(), 628.158, 1e-3);
}

TEST(PhotoTest, IdsOptionRestrictsReportedMarkers) {
    TE_REQUIRE_SHARED(path, "photos/singlemarkersoriginal.jpg");
    auto t = makeTracker(test::optionsWith({"tracker.ids=40, 203, 7"}), tutorialCamera());
    EXPECT_EQ(ids(t->findMarkers(load(path))), (std::set<int>{40, 203}));
}

TEST(PhotoTest, CharucoBoardGivesAllIdsAndABoardPose) {
    TE_REQUIRE_SHARED(path, "photos/choriginal.jpg");
    auto t = makeTracker(test::optionsWith(kCharuco), tutorialCamera());
    const auto& result = t->track(load(path));
    std::set<int> want;
    for (int i = 0; i <= 16; ++i)
        want.insert(i);
    EXPECT_EQ(ids(result.markers), want);
    ASSERT_TRUE(result.board.found);
    EXPECT_TRUE(result.board.fromCharucoCorners);
    EXPECT_EQ(result.board.markersUsed, 17);
    EXPECT_GE(result.board.pointsUsed, 20); // 24 inner corners, most of them found
    EXPECT_LT(result.board.reprojectionError, 1.0);
    // A board a few tens of centimetres in front of the camera.
    EXPECT_GT(result.board.tvec[2], 0.1);
    EXPECT_LT(result.board.tvec[2], 2.0);
    // Every marker's pose agrees with the board's plane normal.
    const cv::Matx44d B = poseMatrix(result.board.rvec, result.board.tvec);
    const cv::Vec3d nb(B(0, 2), B(1, 2), B(2, 2));
    int agree = 0;
    for (const auto& m : result.markers) {
        const cv::Matx44d M = poseMatrix(m.rvec, m.tvec);
        const cv::Vec3d nm(M(0, 2), M(1, 2), M(2, 2));
        agree += nb.dot(nm) > std::cos(15.0 * CV_PI / 180) ? 1 : 0;
    }
    EXPECT_GE(agree, 15);
}

TEST(PhotoTest, OccludedCharucoBoardStillGivesAPose) {
    TE_REQUIRE_SHARED(path, "photos/chocclusion_original.jpg");
    TE_REQUIRE_SHARED(full, "photos/choriginal.jpg");
    auto t = makeTracker(test::optionsWith(kCharuco), tutorialCamera());
    const auto& r = t->track(load(path));
    const std::set<int> want = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 12, 15};
    EXPECT_EQ(ids(r.markers), want);
    ASSERT_TRUE(r.board.found);
    EXPECT_LT(r.board.reprojectionError, 1.0);
    EXPECT_EQ(r.board.markersUsed, 13);
}

TEST(PhotoTest, CharucoMarkersAsAGridBoardAreRejectedHonestly) {
    // The README's warning: the ChArUco photo is not a grid board. With a
    // grid definition the ids match but the layout does not: the fit is
    // found and visibly wrong (tens of pixels), which the reprojection error
    // reports — no crash, no silent good-looking pose.
    TE_REQUIRE_SHARED(path, "photos/choriginal.jpg");
    auto t = makeTracker(test::optionsWith({"tracker.board.type=grid"}), tutorialCamera());
    const auto& r = t->track(load(path));
    EXPECT_EQ(r.markers.size(), 17u);
    ASSERT_TRUE(r.board.found);
    EXPECT_GT(r.board.reprojectionError, 10.0);
}

TEST(PhotoTest, OldGridBoardDecodesNoIds) {
    TE_REQUIRE_SHARED(path, "photos/gboriginal.png");
    for (const char* dict : {"DICT_6X6_250", "DICT_6X6_1000", "DICT_4X4_50", "DICT_5X5_100",
                             "DICT_7X7_1000", "DICT_ARUCO_ORIGINAL"}) {
        auto t = makeTracker(test::optionsWith({std::string("tracker.aruco.dictionary=") + dict}),
                             tutorialCamera());
        EXPECT_TRUE(t->findMarkers(load(path)).empty()) << dict;
    }
}

TEST(PhotoTest, AprilTagFindsNoTagsInArucoPhotos) {
    TE_REQUIRE_SHARED(path, "photos/singlemarkersoriginal.jpg");
    auto t = makeTracker(test::optionsWith({"tracker.backend=apriltag"}), tutorialCamera());
    EXPECT_TRUE(t->findMarkers(load(path)).empty());
}

} // namespace
} // namespace te
