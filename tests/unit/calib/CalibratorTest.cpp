// Calibrator, CalibrationJob, CameraFile, ImageList, CoverageReport: the real
// calibration photos (../shared/data/calibration), synthetic views from a
// known camera, and every kind of bad input.
#include "CalibTestSupport.hpp"
#include "SharedData.hpp"

#include <thirdeye/calib/CalibrationJob.hpp>
#include <thirdeye/calib/Calibrator.hpp>
#include <thirdeye/calib/CameraFile.hpp>
#include <thirdeye/calib/CoverageReport.hpp>
#include <thirdeye/calib/ImageList.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#ifdef TE_HAVE_TRACKING
#include <thirdeye/core/CameraModel.hpp>
#endif

#include <algorithm>
#include <cmath>
#include <fstream>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/core/persistence.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

using te::test::ScratchDir;
using ::testing::HasSubstr;

namespace {

const cv::Matx33d kSyntheticK(800, 0, 319.5, 0, 800, 239.5, 0, 0, 1);
const cv::Size kImage(640, 480);
const cv::Size kInner(9, 6);
const double kSquare = 0.03;

cv::Mat syntheticView(int i) {
    cv::Vec3d r, t;
    te::test::syntheticPose(i, kInner, kSquare, r, t);
    return te::test::renderChessboardView(kInner, kSquare, kSyntheticK, r, t, kImage);
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const te::Error& e) {
        return e.what();
    }
    return "(no te::Error thrown)";
}

te::CalibrationJob chessboardJob(const std::filesystem::path& dir, const ScratchDir& out) {
    te::CalibrationJob job;
    job.input.images = {dir.string()};
    job.output = out / "camera.yml";
    return job;
}

} // namespace

// The thesis's pattern on OpenCV's own sample photos: a plain OpenCV fit
// gives RMS 0.52 px and fx 539; sub-pixel windows sized to the board keep
// left02 (small squares) accurate, so the RMS is lower here.
TEST(CalibrateReal, ChessboardSamplePhotos) {
    TE_REQUIRE_SHARED(dir, "calibration/chessboard_9x6");
    ScratchDir out;
    te::CalibrationJob job = chessboardJob(dir, out);
    te::LogCapture log;
    const te::CalibrationResult r = te::runCalibration(job);

    std::cout << "chessboard photos: rms " << r.rms << " px, fx " << r.camera.fx() << ", fy "
              << r.camera.fy() << ", cx " << r.camera.cx() << ", cy " << r.camera.cy() << ", k1 "
              << r.camera.distortion.at<double>(0, 0) << "\n";
    EXPECT_EQ(r.usedViews, 6);
    EXPECT_LE(r.rms, 0.45); // measured 0.174 px
    EXPECT_NEAR(r.camera.fx(), 539.0, 539.0 * 0.02);
    EXPECT_NEAR(r.camera.fy(), 539.0, 539.0 * 0.02);
    EXPECT_NEAR(r.camera.cx(), 320.0, 40.0);
    EXPECT_NEAR(r.camera.cy(), 240.0, 40.0);
    EXPECT_EQ(r.camera.imageSize, cv::Size(640, 480));
    for (const auto& v : r.views) {
        EXPECT_TRUE(v.used()) << v.name << ": " << v.reason;
        EXPECT_EQ(v.corners, 54);
        EXPECT_GT(v.error, 0.0);
        EXPECT_LT(v.error, 0.6);
        EXPECT_GT(v.edgeWidth, 1.0);
        EXPECT_LT(v.edgeWidth, 4.0);
    }
    // Progress and the coverage advice were logged.
    EXPECT_TRUE(log.contains("[6/6] left12.jpg: accepted"));
    EXPECT_TRUE(log.contains("corners cover"));

    // The file reloads with plain OpenCV, with every documented node.
    cv::FileStorage fs(job.output.string(), cv::FileStorage::READ);
    ASSERT_TRUE(fs.isOpened());
    cv::Mat K, D;
    fs["camera_matrix"] >> K;
    fs["distortion_coefficients"] >> D;
    ASSERT_EQ(K.rows, 3);
    ASSERT_EQ(K.cols, 3);
    EXPECT_NEAR(K.at<double>(0, 0), r.camera.fx(), 1e-9);
    EXPECT_NEAR(K.at<double>(1, 2), r.camera.cy(), 1e-9);
    EXPECT_EQ(D.total(), 5u);
    EXPECT_EQ(static_cast<int>(fs["image_width"]), 640);
    EXPECT_EQ(static_cast<int>(fs["image_height"]), 480);
    EXPECT_NEAR(static_cast<double>(fs["avg_reprojection_error"]), r.rms, 1e-12);
    EXPECT_FALSE(static_cast<std::string>(fs["calibration_time"]).empty());
    EXPECT_EQ(static_cast<std::string>(fs["board_type"]), "chessboard");
    EXPECT_EQ(static_cast<int>(fs["board_width"]), 9);
    EXPECT_EQ(static_cast<int>(fs["nr_of_frames"]), 6);
    cv::Mat perView;
    fs["per_view_reprojection_errors"] >> perView;
    EXPECT_EQ(perView.total(), 6u);

    // The coverage picture lies beside it.
    const cv::Mat cov = cv::imread((out / "camera.coverage.png").string());
    EXPECT_EQ(cov.size(), cv::Size(640, 480));
    EXPECT_EQ(te::test::fileCount(out.path()), 3); // + camera.report.json; no temporary left

#ifdef TE_HAVE_TRACKING
    const te::CameraModel cam = te::CameraModel::fromFile(job.output);
    EXPECT_NEAR(cam.intrinsics().fx(), r.camera.fx(), 1e-9);
    EXPECT_EQ(cam.imageSize(), cv::Size(640, 480));
    EXPECT_TRUE(cam.hasDistortion());
#endif
}

// ChArUco photos from the OpenCV tutorial; OpenCV's own result for the same
// photos is opencv_tutorial_camera_charuco.yml.
TEST(CalibrateReal, CharucoTutorialPhotosMatchOpenCV) {
    TE_REQUIRE_SHARED(dir, "calibration/charuco_5x7");
    TE_REQUIRE_SHARED(ref, "calibration/opencv_tutorial_camera_charuco.yml");
    ScratchDir out;
    te::CalibrationJob job;
    job.input.images = {dir.string()};
    job.output = out / "charuco.xml";
    job.calibrator.pattern.type = te::PatternType::Charuco;
    job.calibrator.pattern.size = {5, 7};
    job.calibrator.pattern.squareSize = 0.04;
    job.calibrator.pattern.markerSize = 0.02;
    job.calibrator.pattern.dictionary = "DICT_6X6_250";
    const te::CalibrationResult r = te::runCalibration(job);

    cv::FileStorage fr(ref.string(), cv::FileStorage::READ);
    cv::Mat Kref;
    fr["camera_matrix"] >> Kref;
    ASSERT_EQ(Kref.total(), 9u);
    const double fxRef = Kref.at<double>(0, 0), fyRef = Kref.at<double>(1, 1);
    std::cout << "OpenCV's result: fx " << fxRef << ", fy " << fyRef << "\n";
    std::cout << "charuco photos: rms " << r.rms << " px, fx " << r.camera.fx() << ", fy "
              << r.camera.fy() << ", cx " << r.camera.cx() << ", cy " << r.camera.cy() << ", k1 "
              << r.camera.distortion.at<double>(0, 0) << "\n";
    EXPECT_EQ(r.usedViews, 4);
    EXPECT_NEAR(r.camera.fx(), fxRef, 0.03 * fxRef);
    EXPECT_NEAR(r.camera.fy(), fyRef, 0.03 * fyRef);
    EXPECT_LE(r.rms, 0.4);

    cv::FileStorage fs(job.output.string(), cv::FileStorage::READ);
    ASSERT_TRUE(fs.isOpened());
    cv::Mat K;
    fs["camera_matrix"] >> K;
    EXPECT_NEAR(K.at<double>(1, 1), r.camera.fy(), 1e-9);
    EXPECT_EQ(static_cast<std::string>(fs["dictionary"]), "DICT_6X6_250");
    EXPECT_NEAR(static_cast<double>(fs["marker_size"]), 0.02, 1e-12);
#ifdef TE_HAVE_TRACKING
    EXPECT_NEAR(te::CameraModel::fromFile(job.output).intrinsics().fy(), r.camera.fy(), 1e-9);
#endif
}

TEST(CalibrateReal, BlurredViewIsRejectedWithItsEdgeWidth) {
    TE_REQUIRE_SHARED(dir, "calibration/chessboard_9x6");
    te::Calibrator cal{te::CalibratorOptions{}};
    for (const char* n : {"left01.jpg", "left02.jpg", "left03.jpg", "left04.jpg"})
        EXPECT_TRUE(cal.addView(cv::imread((dir / n).string()), n).used()) << n;
    cv::Mat blurred;
    cv::GaussianBlur(cv::imread((dir / "left12.jpg").string()), blurred, {0, 0}, 2.0);
    const te::ViewReport& v = cal.addView(blurred, "left12-blurred");
    EXPECT_EQ(v.status, te::ViewReport::Status::Blurred);
    EXPECT_GT(v.edgeWidth, 4.0);
    EXPECT_THAT(v.reason, HasSubstr("blurred: edge width"));
    EXPECT_THAT(v.reason, HasSubstr("> 4.00 px"));
    EXPECT_EQ(cal.acceptedViews(), 4);
    const te::CalibrationResult r = cal.calibrate();
    EXPECT_EQ(r.usedViews, 4);
    EXPECT_EQ(r.views.back().status, te::ViewReport::Status::Blurred);
}

// A known camera: the fit must find it.
TEST(CalibrateSynthetic, RecoversTheCameraThatRenderedTheViews) {
    te::Calibrator cal{[] {
        te::CalibratorOptions o;
        o.pattern.squareSize = kSquare;
        o.flags = cv::CALIB_FIX_K3;
        return o;
    }()};
    for (int i = 0; i < 8; ++i)
        EXPECT_TRUE(cal.addView(syntheticView(i), "view" + std::to_string(i)).used()) << i;
    const te::CalibrationResult r = cal.calibrate();
    std::cout << "synthetic: rms " << r.rms << " px, fx " << r.camera.fx() << ", fy "
              << r.camera.fy() << ", cx " << r.camera.cx() << ", cy " << r.camera.cy() << ", k1 "
              << r.camera.distortion.at<double>(0, 0) << "\n";
    // Bounds at 2-3x the measured error, so a real loss of accuracy fails.
    EXPECT_LT(r.rms, 0.1);                                        // measured 0.050 px
    EXPECT_NEAR(r.camera.fx(), 800.0, 0.8);                       // measured 800.32
    EXPECT_NEAR(r.camera.fy(), 800.0, 0.5);                       // measured 800.19
    EXPECT_NEAR(r.camera.cx(), 319.5, 1.0);                       // measured 319.12
    EXPECT_NEAR(r.camera.cy(), 239.5, 0.4);                       // measured 239.35
    EXPECT_NEAR(r.camera.distortion.at<double>(0, 0), 0.0, 6e-4); // measured -0.00022
    EXPECT_EQ(r.fits, 1);
}

// One view of a bent board (corners moved up to 1.5 px off any projection):
// its error stands out, it is dropped and the fit repeated without it.
TEST(CalibrateSynthetic, OutlierViewIsDroppedAndTheFitRepeated) {
    te::CalibratorOptions o;
    o.pattern.squareSize = kSquare;
    o.flags = cv::CALIB_FIX_K3;
    te::Calibrator cal(o);
    for (int i = 0; i < 7; ++i)
        cal.addView(syntheticView(i), "view" + std::to_string(i));
    cv::Mat bent = syntheticView(7), mapX(kImage, CV_32F), mapY(kImage, CV_32F);
    for (int y = 0; y < kImage.height; ++y)
        for (int x = 0; x < kImage.width; ++x) {
            mapX.at<float>(y, x) = static_cast<float>(x + 1.5 * std::sin(2 * CV_PI * y / 90.0));
            mapY.at<float>(y, x) = static_cast<float>(y + 1.5 * std::cos(2 * CV_PI * x / 110.0));
        }
    cv::remap(bent.clone(), bent, mapX, mapY, cv::INTER_LINEAR);
    ASSERT_TRUE(cal.addView(bent, "bent").used());
    te::LogCapture log;
    const te::CalibrationResult r = cal.calibrate();
    std::cout << "outlier: rms " << r.rms << " px, fx " << r.camera.fx() << ", fy " << r.camera.fy()
              << ", cx " << r.camera.cx() << ", cy " << r.camera.cy() << ", k1 "
              << r.camera.distortion.at<double>(0, 0) << "\n";
    EXPECT_EQ(r.fits, 2);
    EXPECT_EQ(r.usedViews, 7);
    const te::ViewReport& b = r.views.back();
    EXPECT_EQ(b.status, te::ViewReport::Status::Outlier);
    EXPECT_THAT(b.reason, HasSubstr("outlier: error"));
    EXPECT_THAT(b.reason, HasSubstr("x median"));
    EXPECT_GT(b.error, 0.5);
    EXPECT_LT(r.rms, 0.1);
    EXPECT_TRUE(log.contains("dropping bent"));
    EXPECT_NEAR(r.camera.fx(), 800.0, 1.0); // measured 800.42: as good as without the bent view
}

// Video input: frames sampled, repeated frames skipped as too similar.
TEST(CalibrateSynthetic, VideoFileWithRepeatedFrames) {
    ScratchDir out;
    const auto video = out / "board.avi";
    {
        cv::VideoWriter w(video.string(), cv::CAP_OPENCV_MJPEG,
                          cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, kImage, true);
        ASSERT_TRUE(w.isOpened());
        for (int i = 0; i < 6; ++i) {
            cv::Mat bgr;
            cv::cvtColor(syntheticView(i), bgr, cv::COLOR_GRAY2BGR);
            for (int k = 0; k < 3; ++k)
                w.write(bgr);
        }
    }
    te::CalibrationJob job;
    job.input.video = video.string();
    job.input.frameStep = 1;
    job.output = out / "camera.json";
    job.calibrator.pattern.squareSize = kSquare;
    job.calibrator.minMotion = -1; // auto: 2 % of the diagonal for video
    job.calibrator.flags = cv::CALIB_FIX_K3;
    const te::CalibrationResult r = te::runCalibration(job);
    std::cout << "video: rms " << r.rms << " px, fx " << r.camera.fx() << ", fy " << r.camera.fy()
              << ", cx " << r.camera.cx() << ", cy " << r.camera.cy() << ", k1 "
              << r.camera.distortion.at<double>(0, 0) << "\n";
    EXPECT_EQ(r.views.size(), 18u);
    EXPECT_EQ(r.usedViews, 6);
    int similar = 0;
    for (const auto& v : r.views)
        if (v.status == te::ViewReport::Status::TooSimilar) {
            ++similar;
            EXPECT_THAT(v.reason, HasSubstr("too similar to frame"));
        }
    EXPECT_EQ(similar, 12);
    EXPECT_NEAR(r.camera.fx(), 800.0, 0.8); // measured 800.31
    cv::FileStorage fs(job.output.string(), cv::FileStorage::READ);
    ASSERT_TRUE(fs.isOpened());
    EXPECT_EQ(static_cast<int>(fs["nr_of_frames"]), 6);
}

// The JSON report beside the camera file: every view with its status and
// reason, the fit's numbers as the result has them (docs/calibration.md).
TEST(CalibrateReport, JsonBesideTheCameraFileListsEveryView) {
    ScratchDir out;
    std::filesystem::create_directories(out / "shots");
    for (int i = 0; i < 5; ++i)
        cv::imwrite((out / "shots" / ("view" + std::to_string(i) + ".png")).string(),
                    syntheticView(i));
    cv::imwrite((out / "shots" / "view5-grey.png").string(),
                cv::Mat(kImage, CV_8UC1, cv::Scalar(128)));
    te::CalibrationJob job;
    job.input.images = {(out / "shots").string()};
    job.output = out / "cam.yml";
    job.calibrator.pattern.squareSize = kSquare;
    job.calibrator.flags = cv::CALIB_FIX_K3;
    const te::CalibrationResult r = te::runCalibration(job);
    EXPECT_EQ(te::reportPath(job), out / "cam.report.json");
    std::ifstream in(out / "cam.report.json");
    ASSERT_TRUE(in) << "no report";
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["version"], 1);
    EXPECT_EQ(j["cameraFile"], job.output.string());
    EXPECT_EQ(j["coverageImage"], (out / "cam.coverage.png").string());
    EXPECT_EQ(j["pattern"]["type"], "chessboard");
    EXPECT_EQ(j["pattern"]["size"], nlohmann::json({9, 6}));
    EXPECT_DOUBLE_EQ(j["pattern"]["squareSize"].get<double>(), kSquare);
    EXPECT_EQ(j["imageSize"], nlohmann::json({640, 480}));
    EXPECT_EQ(j["viewsOffered"], 6);
    EXPECT_EQ(j["viewsUsed"], 5);
    EXPECT_EQ(j["viewsRejected"], 1);
    EXPECT_EQ(j["rejectedBy"], nlohmann::json({{"pattern not found", 1}}));
    EXPECT_DOUBLE_EQ(j["rms"].get<double>(), r.rms);
    EXPECT_LT(j["rms"].get<double>(), 0.1);
    EXPECT_EQ(j["fits"], r.fits);
    EXPECT_EQ(j["flags"], cv::CALIB_FIX_K3);
    EXPECT_DOUBLE_EQ(j["intrinsics"]["fx"].get<double>(), r.camera.fx());
    EXPECT_DOUBLE_EQ(j["intrinsics"]["cy"].get<double>(), r.camera.cy());
    EXPECT_EQ(j["intrinsics"]["distortion"].size(), 5u);
    EXPECT_DOUBLE_EQ(j["coverage"]["fraction"].get<double>(), r.coverage.fraction());
    EXPECT_EQ(j["coverage"]["grid"], nlohmann::json({12, 9}));
    EXPECT_TRUE(j["coverage"]["advice"].is_string());
    const auto& views = j["views"];
    ASSERT_EQ(views.size(), 6u);
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_EQ(views[i]["name"], "view" + std::to_string(i) + ".png");
        EXPECT_TRUE(views[i]["used"].get<bool>());
        EXPECT_EQ(views[i]["status"], "accepted");
        EXPECT_EQ(views[i]["corners"], 54);
        EXPECT_DOUBLE_EQ(views[i]["error"].get<double>(), r.views[i].error);
        EXPECT_GT(views[i]["edgeWidth"].get<double>(), 0.0);
    }
    EXPECT_FALSE(views[5]["used"].get<bool>());
    EXPECT_EQ(views[5]["status"], "pattern not found");
    EXPECT_THAT(views[5]["reason"].get<std::string>(), HasSubstr("chessboard 9x6 not found"));
    EXPECT_TRUE(views[5]["error"].is_null());
    EXPECT_TRUE(views[5]["edgeWidth"].is_null());
    EXPECT_EQ(te::test::fileCount(out.path()), 9); // 6 shots, camera, coverage, report
}

TEST(CalibrateErrors, NoImagesFound) {
    ScratchDir out;
    std::filesystem::create_directories(out / "empty");
    te::CalibrationJob job;
    job.input.images = {(out / "empty").string()};
    job.output = out / "camera.yml";
    const std::string msg = errorOf([&] { te::runCalibration(job); });
    EXPECT_THAT(msg, HasSubstr("no images found in '" + (out / "empty").string() + "'"));
    EXPECT_THAT(msg, HasSubstr("quoted glob"));
    EXPECT_FALSE(std::filesystem::exists(job.output));
    EXPECT_THAT(errorOf([&] { te::listImages({(out / "missing.jpg").string()}); }),
                HasSubstr("missing.jpg': no such file or folder"));
    EXPECT_THAT(errorOf([&] { te::listImages({(out / "*.png").string()}); }),
                HasSubstr("no images found"));
}

TEST(CalibrateErrors, PatternNeverDetected) {
    ScratchDir out;
    std::filesystem::create_directories(out / "shots");
    cv::RNG rng(7);
    for (int i = 0; i < 3; ++i) {
        cv::Mat noise(480, 640, CV_8UC1);
        rng.fill(noise, cv::RNG::UNIFORM, 0, 255);
        cv::imwrite((out / "shots" / ("noise" + std::to_string(i) + ".png")).string(), noise);
    }
    te::CalibrationJob job;
    job.input.images = {(out / "shots").string()};
    job.output = out / "camera.yml";
    const std::string msg = errorOf([&] { te::runCalibration(job); });
    EXPECT_THAT(msg, HasSubstr("chessboard 9x6 inner corners, square 25.0 mm was not found in any "
                               "of the 3 views"));
    EXPECT_THAT(msg, HasSubstr("--size (inner corners"));
    EXPECT_THAT(msg, HasSubstr("noise0.png: chessboard 9x6 not found"));
    EXPECT_FALSE(std::filesystem::exists(job.output));
    EXPECT_FALSE(std::filesystem::exists(out / "camera.coverage.png"));
}

TEST(CalibrateErrors, WrongPatternSizeOnRealPhotos) {
    TE_REQUIRE_SHARED(dir, "calibration/chessboard_9x6");
    ScratchDir out;
    te::CalibrationJob job = chessboardJob(dir, out);
    job.calibrator.pattern.size = {10, 7}; // the squares, not the inner corners
    const std::string msg = errorOf([&] { te::runCalibration(job); });
    EXPECT_THAT(msg, HasSubstr("chessboard 10x7 inner corners"));
    EXPECT_THAT(msg, HasSubstr("was not found in any of the 6 views"));
    EXPECT_THAT(msg, HasSubstr("a board of 10x7 squares has 9x6"));
    EXPECT_EQ(te::test::fileCount(out.path()), 0);
}

TEST(CalibrateErrors, FewerViewsThanNeeded) {
    TE_REQUIRE_SHARED(dir, "calibration/chessboard_9x6");
    ScratchDir out;
    te::CalibrationJob job = chessboardJob(dir, out);
    job.input.images = {(dir / "left01.jpg").string(), (dir / "left02.jpg").string()};
    const std::string msg = errorOf([&] { te::runCalibration(job); });
    EXPECT_THAT(msg, HasSubstr("only 2 of 2 views can be used, but calibration needs at least 3 "
                               "(--min-views). Add views"));
    // With a rejected view the message says which and why.
    cv::imwrite((out / "grey.png").string(), cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)));
    job.input.images.push_back((out / "grey.png").string());
    EXPECT_THAT(errorOf([&] { te::runCalibration(job); }),
                HasSubstr("only 2 of 3 views can be used, but calibration needs at least 3 "
                          "(--min-views); rejected: 1 pattern not found (grey.png: chessboard 9x6 "
                          "not found)"));
    std::filesystem::remove(out / "grey.png");
    EXPECT_FALSE(std::filesystem::exists(job.output));
    EXPECT_FALSE(std::filesystem::exists(out / "camera.coverage.png"));
}

TEST(CalibrateErrors, BadOutputAndOptions) {
    ScratchDir out;
    te::CalibrationJob job;
    job.input.images = {"whatever.jpg"};
    job.output = out / "camera.txt";
    EXPECT_THAT(errorOf([&] { te::runCalibration(job); }),
                HasSubstr("end the camera file name in .yml, .yaml, .xml or .json"));
    job.output = out / "no" / "such" / "dir" / "camera.yml";
    EXPECT_THAT(errorOf([&] { te::runCalibration(job); }), HasSubstr("does not exist"));
    job.output = out / "camera.yml";
    job.input.images.clear();
    EXPECT_THAT(errorOf([&] { te::runCalibration(job); }), HasSubstr("no images found"));
    job.input.video = (out / "missing.mp4").string();
    EXPECT_THAT(errorOf([&] { te::runCalibration(job); }), HasSubstr("missing.mp4': no such file"));
    std::ofstream((out / "junk.mp4").string()) << "not a video";
    job.input.video = (out / "junk.mp4").string();
    EXPECT_THAT(errorOf([&] { te::runCalibration(job); }),
                HasSubstr("junk.mp4': cannot be opened (not a video format OpenCV can read)"));
    std::filesystem::remove(out / "junk.mp4");

    te::CalibratorOptions o;
    o.pattern.type = te::PatternType::Charuco;
    o.pattern.size = {5, 7};
    o.pattern.squareSize = 0.04;
    o.pattern.dictionary = "DICT_7X7_13";
    const std::string dict = errorOf([&] { te::Calibrator c(o); });
    EXPECT_THAT(dict, HasSubstr("unknown ArUco dictionary 'DICT_7X7_13'"));
    EXPECT_THAT(dict, HasSubstr("DICT_6X6_250"));
    o.pattern.dictionary = "DICT_6X6_250";
    o.pattern.markerSize = 0.05;
    EXPECT_THAT(errorOf([&] { te::Calibrator c(o); }), HasSubstr("smaller than the square side"));
    te::CalibratorOptions c2;
    c2.pattern.size = {2, 6};
    EXPECT_THAT(errorOf([&] { te::Calibrator c(c2); }), HasSubstr("at least 3x3"));
    EXPECT_EQ(te::test::fileCount(out.path()), 0);
}

TEST(CalibrateErrors, ViewsOfDifferentSizes) {
    te::CalibratorOptions o;
    o.pattern.squareSize = kSquare;
    te::Calibrator cal(o);
    cal.addView(syntheticView(0), "a.png");
    cv::Mat small;
    cv::resize(syntheticView(1), small, {320, 240});
    EXPECT_THAT(errorOf([&] { cal.addView(small, "b.png"); }),
                HasSubstr("'b.png' is 320x240 but 'a.png' was 640x480"));
}

TEST(ImageList, FoldersGlobsAndFilesInOrder) {
    TE_REQUIRE_SHARED(dir, "calibration/chessboard_9x6");
    const auto all = te::listImages({dir.string()});
    ASSERT_EQ(all.size(), 6u);
    EXPECT_EQ(all.front().filename(), "left01.jpg");
    EXPECT_EQ(all.back().filename(), "left12.jpg");
    const auto glob =
        te::listImages({(dir / "left0*.jpg").string(), (dir / "left12.jpg").string()});
    ASSERT_EQ(glob.size(), 6u);
    EXPECT_TRUE(std::is_sorted(glob.begin(), glob.end()));
}

TEST(Coverage, CentredCornersAskForTheEdges) {
    te::CoverageReport cov({640, 480}, {12, 9});
    std::vector<cv::Point2f> centre;
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 5; ++x)
            centre.emplace_back(250.f + 30 * x, 180.f + 30 * y);
    cov.addView(centre);
    EXPECT_EQ(cov.cellsHit(), 9); // x 250..370 and y 180..300 span 3x3 cells of 53.3 px
    EXPECT_NEAR(cov.fraction(), 9.0 / 108.0, 1e-12);
    const auto empty = cov.emptyRegions();
    EXPECT_THAT(empty,
                ::testing::UnorderedElementsAre("top-left", "top", "top-right", "left", "right",
                                                "bottom-left", "bottom", "bottom-right"));
    EXPECT_THAT(cov.advice(), HasSubstr("no corners in the top-left, top, top-right"));
    EXPECT_THAT(cov.advice(), HasSubstr("hold the board there next"));
    EXPECT_THAT(cov.summary(),
                HasSubstr("corners cover 8 % of the image (9 of 108 cells of a 12x9 grid)"));

    std::vector<cv::Point2f> everywhere;
    for (int y = 0; y < 9; ++y)
        for (int x = 0; x < 12; ++x)
            everywhere.emplace_back(26.f + 53.3f * x, 26.f + 53.3f * y);
    cov.addView(everywhere);
    EXPECT_DOUBLE_EQ(cov.fraction(), 1.0);
    EXPECT_TRUE(cov.emptyRegions().empty());
    EXPECT_THAT(cov.advice(), HasSubstr("corners reach every part of the image"));
    const cv::Mat pic = cov.render();
    EXPECT_EQ(pic.size(), cv::Size(640, 480));
    EXPECT_EQ(pic.type(), CV_8UC3);
}

TEST(Coverage, OneQuadrantMissing) {
    te::CoverageReport cov({300, 300}, {3, 3});
    cov.addView(
        {{50, 50}, {150, 50}, {250, 50}, {50, 150}, {150, 150}, {250, 150}, {50, 250}, {150, 250}});
    EXPECT_EQ(cov.emptyRegions(), std::vector<std::string>{"bottom-right"});
    EXPECT_EQ(cov.advice(), "no corners in the bottom-right \u2014 hold the board there next");
}
