// Every pixel format gives the same markers; bad input gives clear errors
// or empty results, never a crash.
#include "TrackingTestUtil.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/tracking/Tracker.hpp>

namespace te {
namespace {

using ::testing::HasSubstr;

const cv::Size kSize(320, 240);

cv::Mat markerImage() {
    cv::Mat g(kSize, CV_8UC1, cv::Scalar(150));
    const auto K = test::pinhole(300, kSize);
    test::renderMarker(g, K, "DICT_6X6_250", 77, 0.05, test::facing({0.3, 0.2, 0.4}),
                       {0.0, 0.0, 0.25});
    return g;
}

std::unique_ptr<Tracker> tracker(const std::vector<std::string>& o = {}) {
    return makeTracker(test::optionsWith(o),
                       CameraModel(CameraIntrinsics{test::pinhole(300, kSize), {}, kSize}));
}

Frame frameOf(const cv::Mat& pixels, PixelFormat format) {
    Frame f;
    f.pixels = pixels;
    f.format = format;
    f.size = kSize;
    f.origin = "test";
    return f;
}

// Y plane = the grey image; chroma neutral.
cv::Mat yuv420(const cv::Mat& gray) {
    cv::Mat m(gray.rows * 3 / 2, gray.cols, CV_8UC1, cv::Scalar(128));
    gray.copyTo(m.rowRange(0, gray.rows));
    return m;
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

TEST(TrackerInputTest, EveryPixelFormatGivesTheSameMarker) {
    const cv::Mat g = markerImage();
    cv::Mat bgr, rgb, bgra, rgba, yuyv;
    cv::cvtColor(g, bgr, cv::COLOR_GRAY2BGR);
    cv::cvtColor(g, rgb, cv::COLOR_GRAY2RGB);
    cv::cvtColor(g, bgra, cv::COLOR_GRAY2BGRA);
    cv::cvtColor(g, rgba, cv::COLOR_GRAY2RGBA);
    yuyv = cv::Mat(kSize, CV_8UC2);
    for (int y = 0; y < g.rows; ++y)
        for (int x = 0; x < g.cols; ++x)
            yuyv.at<cv::Vec2b>(y, x) = {g.at<uchar>(y, x), 128};
    auto t = tracker();
    const auto ref = t->findMarkers(frameOf(g, PixelFormat::GRAY));
    ASSERT_EQ(ref.size(), 1u);
    EXPECT_EQ(ref[0].id, 77);
    const std::vector<std::pair<cv::Mat, PixelFormat>> cases = {
        {bgr, PixelFormat::BGR},        {rgb, PixelFormat::RGB},
        {bgra, PixelFormat::BGRA},      {rgba, PixelFormat::RGBA},
        {yuv420(g), PixelFormat::NV21}, {yuv420(g), PixelFormat::NV12},
        {yuv420(g), PixelFormat::I420}, {yuyv, PixelFormat::YUYV}};
    for (const auto& [pixels, format] : cases) {
        t->reset();
        const auto& m = t->findMarkers(frameOf(pixels, format));
        ASSERT_EQ(m.size(), 1u) << static_cast<int>(format);
        EXPECT_EQ(m[0].id, 77);
        for (int k = 0; k < 4; ++k)
            EXPECT_LT(cv::norm(m[0].corners[k] - ref[0].corners[k]), 1e-3)
                << static_cast<int>(format);
    }
}

TEST(TrackerInputTest, AColourFrameWithoutSizeIsReadAtItsStorageSize) {
    // Hand-made frames may leave `size` empty; the colour-to-grey step (its
    // own kernel in the WASM SIMD build) must still convert every pixel.
    const cv::Mat g = markerImage();
    cv::Mat bgr;
    cv::cvtColor(g, bgr, cv::COLOR_GRAY2BGR);
    auto t = tracker();
    const auto ref = t->findMarkers(frameOf(g, PixelFormat::GRAY));
    ASSERT_EQ(ref.size(), 1u);
    Frame f = frameOf(bgr, PixelFormat::BGR);
    f.size = {};
    t->reset();
    const auto& m = t->findMarkers(f);
    ASSERT_EQ(m.size(), 1u);
    EXPECT_EQ(m[0].id, 77);
    for (int k = 0; k < 4; ++k)
        EXPECT_LT(cv::norm(m[0].corners[k] - ref[0].corners[k]), 1e-3);
}

TEST(TrackerInputTest, EmptyFrameGivesAnEmptyResult) {
    auto t = tracker();
    Frame empty;
    EXPECT_TRUE(t->findMarkers(empty).empty());
    EXPECT_FALSE(t->lastBoardPose().found);
}

TEST(TrackerInputTest, FrameWithoutMarkersGivesAnEmptyResult) {
    cv::Mat g(kSize, CV_8UC1);
    cv::randu(g, 0, 255);
    auto t = tracker({"tracker.video.enabled=true"});
    for (int i = 0; i < 3; ++i)
        EXPECT_TRUE(t->findMarkers(frameOf(g, PixelFormat::GRAY)).empty());
    auto a = tracker({"tracker.backend=apriltag"});
    EXPECT_TRUE(a->findMarkers(frameOf(g, PixelFormat::GRAY)).empty());
}

TEST(TrackerInputTest, MismatchedPixelsAreAnError) {
    auto t = tracker();
    const cv::Mat g = markerImage();
    EXPECT_THAT(errorOf([&] { t->findMarkers(frameOf(g, PixelFormat::BGR)); }),
                HasSubstr("says format bgr but its pixels are CV_8UC1"));
    EXPECT_THAT(errorOf([&] { t->findMarkers(frameOf(g, PixelFormat::NV21)); }),
                HasSubstr("expected 320x360"));
}

TEST(TrackerInputTest, FrameSizeChangeRescalesTheCamera) {
    auto t = tracker();
    cv::Mat big;
    cv::resize(markerImage(), big, {640, 480}, 0, 0, cv::INTER_LINEAR);
    Frame f = frameOf(big, PixelFormat::GRAY);
    f.size = big.size();
    const auto& m = t->findMarkers(f);
    ASSERT_EQ(m.size(), 1u);
    EXPECT_EQ(t->camera().imageSize(), cv::Size(640, 480));
    EXPECT_NEAR(t->camera().intrinsics().fx(), 600, 1e-9);
    EXPECT_NEAR(m[0].tvec[2], 0.25, 0.01);
}

TEST(TrackerInputTest, UnknownDictionaryListsTheValidNames) {
    TrackerOptions o = test::optionsWith();
    o.aruco.dictionary = "DICT_8X8_50";
    const std::string e = errorOf([&] { makeTracker(o, CameraModel()); });
    EXPECT_THAT(e, HasSubstr("DICT_8X8_50"));
    EXPECT_THAT(e, HasSubstr("DICT_6X6_250"));
    EXPECT_THAT(e, HasSubstr("DICT_APRILTAG_36h11"));
}

TEST(TrackerInputTest, UnknownFamilyListsTheValidNames) {
    TrackerOptions o = test::optionsWith({"tracker.backend=apriltag"});
    o.apriltag.family = "tag99h1";
    const std::string e = errorOf([&] { makeTracker(o, CameraModel()); });
    EXPECT_THAT(e, HasSubstr("tracker.apriltag.family"));
    EXPECT_THAT(e, HasSubstr("tag99h1"));
    EXPECT_THAT(e, HasSubstr("tag36h11, tag25h9, tag16h5, tagStandard41h12"));
}

TEST(TrackerInputTest, SchemaRejectsUnknownNamesToo) {
    Schema s;
    declareTrackerParameters(s);
    ParameterList pl;
    pl.applyOverride("tracker.aruco.dictionary=DICT_8X8_50");
    EXPECT_THAT(errorOf([&] { s.validate(pl); }), HasSubstr("DICT_6X6_250"));
}

TEST(TrackerInputTest, BoardIdsMustFitTheDictionary) {
    const std::string e = errorOf([] {
        test::optionsWith({"tracker.board.type=grid", "tracker.board.firstid=240"});
    });
    EXPECT_THAT(e, HasSubstr("tracker.board.firstid"));
    EXPECT_THAT(e, HasSubstr("DICT_6X6_250 has ids 0..249"));
}

TEST(TrackerInputTest, BoardDictionaryMustBeTheTrackers) {
    const TrackerOptions o =
        test::optionsWith({"tracker.board.type=grid", "tracker.board.dictionary=DICT_4X4_50"});
    EXPECT_THAT(errorOf([&] { makeTracker(o, CameraModel()); }),
                HasSubstr("differs from tracker.aruco.dictionary"));
    const TrackerOptions a =
        test::optionsWith({"tracker.backend=apriltag", "tracker.board.type=grid"});
    EXPECT_THAT(errorOf([&] { makeTracker(a, CameraModel()); }),
                HasSubstr("set it to DICT_APRILTAG_36h11"));
}

TEST(TrackerInputTest, IdsOutsideTheDictionaryAreAnError) {
    const TrackerOptions o = test::optionsWith({"tracker.ids=3, 250"});
    EXPECT_THAT(errorOf([&] { makeTracker(o, CameraModel()); }),
                HasSubstr("tracker.ids: id 250 does not exist in DICT_6X6_250"));
}

TEST(TrackerInputTest, GenericCameraWarns) {
    LogCapture log;
    const CameraModel cam = trackerCamera(test::optionsWith());
    EXPECT_TRUE(cam.isGeneric());
    EXPECT_TRUE(log.contains("no tracker.calibrationfile", LogLevel::Warning));
}

TEST(TrackerInputTest, ThesisKeysAreAcceptedAndExplained) {
    LogCapture log;
    const TrackerOptions o = test::optionsWith(
        {"tracker.threshold=158", "tracker.borderwidth=0.25", "tracker.patternwidth=2.0"});
    EXPECT_TRUE(log.contains("tracker.threshold = 158 has no effect", LogLevel::Warning));
    EXPECT_DOUBLE_EQ(o.patternWidth, 2.0);
    EXPECT_EQ(o.aruco.borderBits, 3); // 0.25 of the side with 6 data bits: 3-bit border
    EXPECT_EQ(test::optionsWith().aruco.borderBits, 1);
}

TEST(TrackerInputTest, PoseUnitsFollowPatternWidth) {
    auto a = tracker({"tracker.patternwidth=0.05"});
    auto b = tracker({"tracker.patternwidth=5"});
    const cv::Mat g = markerImage();
    const auto ma = a->findMarkers(frameOf(g, PixelFormat::GRAY));
    const auto mb = b->findMarkers(frameOf(g, PixelFormat::GRAY));
    ASSERT_EQ(ma.size(), 1u);
    ASSERT_EQ(mb.size(), 1u);
    EXPECT_NEAR(mb[0].tvec[2], 100 * ma[0].tvec[2], 1e-6 * mb[0].tvec[2]);
}

TEST(TrackerInputTest, BothIppeSolutionsAreKept) {
    auto t = tracker();
    const auto& m = t->findMarkers(frameOf(markerImage(), PixelFormat::GRAY));
    ASSERT_EQ(m.size(), 1u);
    EXPECT_EQ(m[0].solutionCount, 2);
    EXPECT_LE(m[0].solutions[0].reprojectionError, m[0].solutions[1].reprojectionError);
    EXPECT_GT(rotationAngleDeg(m[0].solutions[0].rvec, m[0].solutions[1].rvec), 1.0);
    EXPECT_DOUBLE_EQ(m[0].reprojectionError,
                     m[0].solutions[static_cast<std::size_t>(m[0].chosen)].reprojectionError);
}

} // namespace
} // namespace te
