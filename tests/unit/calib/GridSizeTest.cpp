// A wrong chessboard size must not pass silently: corners that are part of a
// larger grid are caught (chessboardContinuation), the calibration stops
// naming the real size, and --size auto finds it (detectChessboardSize).
// Rendered boards with known sizes and OpenCV's 9x6 sample photos, on which
// cv::findChessboardCorners finds an 8x6 sub-grid in 5 of the 6 views.
#include "CalibTestSupport.hpp"
#include "SharedData.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <thirdeye/calib/CalibrationJob.hpp>
#include <thirdeye/calib/Calibrator.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>

using te::test::ScratchDir;
using ::testing::HasSubstr;

namespace {

const cv::Matx33d kK(800, 0, 319.5, 0, 800, 239.5, 0, 0, 1);
const cv::Size kImage(640, 480);
const double kSquare = 0.03;

cv::Mat view(cv::Size inner, int i) {
    cv::Vec3d r, t;
    te::test::syntheticPose(i, inner, kSquare, r, t);
    return te::test::renderChessboardView(inner, kSquare, kK, r, t, kImage);
}

// The corners of the sub-grid of `size` at (x0, y0) of a `full` grid.
std::vector<cv::Point2f> subGrid(const std::vector<cv::Point2f>& c, cv::Size full, int x0, int y0,
                                 cv::Size size) {
    std::vector<cv::Point2f> out;
    for (int y = y0; y < y0 + size.height; ++y)
        for (int x = x0; x < x0 + size.width; ++x)
            out.push_back(c[static_cast<std::size_t>(y * full.width + x)]);
    return out;
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const te::Error& e) {
        return e.what();
    }
    return "(no te::Error thrown)";
}

} // namespace

// On rendered 7x7 boards seen from ten poses: the whole grid does not
// continue (the white margin is there), every sub-grid continues exactly as
// far as the board does.
TEST(GridContinuation, SubGridsOfRenderedBoards) {
    const cv::Size full(7, 7);
    for (int i = 0; i < 10; ++i) {
        const cv::Mat g = view(full, i);
        std::vector<cv::Point2f> c;
        ASSERT_TRUE(cv::findChessboardCorners(g, full, c)) << i;
        cv::cornerSubPix(
            g, c, {5, 5}, {-1, -1},
            cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.01));
        const te::GridContinuation all = te::chessboardContinuation(g, full, c);
        EXPECT_FALSE(all.continues())
            << "view " << i << ": " << all.left << all.right << all.top << all.bottom;
        const te::GridContinuation top =
            te::chessboardContinuation(g, {7, 6}, subGrid(c, full, 0, 0, {7, 6}));
        EXPECT_EQ(top.bottom, 1) << i;
        EXPECT_EQ(top.top + top.left + top.right, 0) << i;
        EXPECT_EQ(top.size({7, 6}), full) << i;
        const te::GridContinuation inner =
            te::chessboardContinuation(g, {4, 3}, subGrid(c, full, 2, 1, {4, 3}));
        EXPECT_EQ(inner.left, 2) << i;
        EXPECT_EQ(inner.right, 1) << i;
        EXPECT_EQ(inner.top, 1) << i;
        EXPECT_EQ(inner.bottom, 3) << i;
    }
}

// A board whose pattern runs out of the image: the sides beyond the image
// cannot be judged and do not count as continuing.
TEST(GridContinuation, NothingBeyondTheImageOrOnAFlatImage) {
    const cv::Mat flat(kImage, CV_8UC1, cv::Scalar(128));
    std::vector<cv::Point2f> c;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 5; ++x)
            c.emplace_back(200.0f + 30 * x, 150.0f + 30 * y);
    EXPECT_FALSE(te::chessboardContinuation(flat, {5, 4}, c).continues());
    EXPECT_FALSE(te::chessboardContinuation(flat, {5, 4}, {}).continues());
}

TEST(ChessboardSize, FoundOnRenderedBoards) {
    for (cv::Size inner : {cv::Size(7, 7), cv::Size(9, 6), cv::Size(6, 4)})
        for (int i : {0, 3, 7})
            EXPECT_EQ(te::detectChessboardSize(view(inner, i)), inner)
                << inner.width << "x" << inner.height << " view " << i;
    EXPECT_EQ(te::detectChessboardSize(cv::Mat(kImage, CV_8UC1, cv::Scalar(200))), cv::Size());
}

// The case, rendered: a 7x7 board calibrated as 7x6. Every view's
// corners are rejected as part of a larger grid (directly: the classic
// detector does not find 7x6 on these clean renders, so the views come in
// through the same check the Calibrator runs on what it finds) and --size
// auto calibrates the camera that rendered the views.
TEST(CalibrateGridSize, AutoSizeOnRenderedBoards) {
    te::CalibratorOptions o;
    o.pattern.size = {0, 0};
    o.pattern.squareSize = kSquare;
    o.flags = cv::CALIB_FIX_K3;
    te::Calibrator cal(o);
    te::LogCapture log;
    for (int i = 0; i < 6; ++i)
        EXPECT_TRUE(cal.addView(view({7, 7}, i), "view" + std::to_string(i)).used()) << i;
    EXPECT_TRUE(log.contains("--size auto: view0 shows a chessboard of 7x7 inner corners"));
    const te::CalibrationResult r = cal.calibrate();
    EXPECT_EQ(r.pattern.size, cv::Size(7, 7));
    EXPECT_EQ(r.usedViews, 6);
    EXPECT_NEAR(r.camera.fx(), 800.0, 800.0 * 0.01);
    EXPECT_NEAR(r.camera.cy(), 239.5, 3.0);
}

TEST(CalibrateGridSize, AutoSizeWithoutAnyBoard) {
    te::CalibratorOptions o;
    o.pattern.size = {0, 0};
    te::Calibrator cal(o);
    cv::RNG rng(3);
    for (int i = 0; i < 2; ++i) {
        cv::Mat noise(kImage, CV_8UC1);
        rng.fill(noise, cv::RNG::UNIFORM, 0, 255);
        EXPECT_EQ(cal.addView(noise, "noise" + std::to_string(i)).status,
                  te::ViewReport::Status::NotFound);
    }
    EXPECT_THAT(errorOf([&] { cal.calibrate(); }),
                HasSubstr("--size auto: no chessboard was found in any of the 2 views"));
}

// OpenCV's 9x6 sample photos with --size 8x6: cv::findChessboardCorners
// finds 8x6 in 5 of the 6 views. The calibration stops and names 9x6.
TEST(CalibrateGridSize, SubGridOnRealPhotosStopsWithTheRealSize) {
    TE_REQUIRE_SHARED(dir, "calibration/chessboard_9x6");
    ScratchDir out;
    te::CalibrationJob job;
    job.input.images = {dir.string()};
    job.output = out / "camera.yml";
    job.calibrator.pattern.size = {8, 6};
    te::LogCapture log;
    const std::string msg = errorOf([&] { te::runCalibration(job); });
    // Measured: 1 of the 5 sub-grid views is caught (left02); on the others
    // the outer column's squares, bent by the lens, fail the 80 % test. One
    // is enough to stop.
    EXPECT_THAT(msg, HasSubstr("the chessboard continues past the 8x6 inner corners found in "));
    EXPECT_THAT(msg, HasSubstr("The board probably has 9x6 inner corners: calibrate with --size "
                               "9x6 (or --size auto)"));
    EXPECT_THAT(msg, HasSubstr("1 more column"));
    EXPECT_EQ(te::test::fileCount(out.path()), 0);
}

TEST(CalibrateGridSize, AutoSizeOnRealPhotos) {
    TE_REQUIRE_SHARED(dir, "calibration/chessboard_9x6");
    ScratchDir out;
    te::CalibrationJob job;
    job.input.images = {dir.string()};
    job.output = out / "camera.yml";
    job.calibrator.pattern.size = {0, 0};
    te::LogCapture log;
    const te::CalibrationResult r = te::runCalibration(job);
    EXPECT_EQ(r.pattern.size, cv::Size(9, 6));
    EXPECT_EQ(r.usedViews, 6);
    EXPECT_NEAR(r.camera.fx(), 534.0, 534.0 * 0.02);
    EXPECT_TRUE(log.contains("shows a chessboard of 9x6 inner corners"));
}
