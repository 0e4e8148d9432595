#include "TrackingTestUtil.hpp"

#include <SharedData.hpp>
#include <filesystem>
#include <fstream>
#include <glm/glm.hpp>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <thirdeye/core/CameraModel.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>

namespace te {
namespace {

using ::testing::HasSubstr;

std::filesystem::path writeTemp(const std::string& name, const std::string& text) {
    const auto dir = std::filesystem::temp_directory_path() / "te_tracking_tests";
    std::filesystem::create_directories(dir);
    const auto p = dir / name;
    std::ofstream(p) << text;
    return p;
}

std::string errorOf(const std::function<void()>& fn) {
    try {
        fn();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

// Pixel of an OpenGL camera point through projection P on a w x h viewport,
// in OpenCV's convention (pixel centres at integers, y down).
cv::Point2d glPixel(const glm::mat4& P, const glm::vec4& p, cv::Size size) {
    const glm::vec4 c = P * p;
    const double x = c.x / c.w, y = c.y / c.w;
    return {(x + 1) * 0.5 * size.width - 0.5, (1 - y) * 0.5 * size.height - 0.5};
}

TEST(CameraModelTest, LoadsTheTutorialCalibrationWithoutSize) {
    TE_REQUIRE_SHARED(path, "calibration/opencv_tutorial_camera.yml");
    const CameraModel cam = CameraModel::fromFile(path);
    EXPECT_NEAR(cam.intrinsics().fx(), 628.158, 1e-3);
    EXPECT_NEAR(cam.intrinsics().cy(), 260.908, 1e-3);
    EXPECT_TRUE(cam.hasDistortion());
    EXPECT_EQ(cam.intrinsics().distortion.total(), 5u);
    EXPECT_TRUE(cam.imageSize().empty()); // the file has no image_width/height
    LogCapture log;
    const CameraModel s = cam.scaledTo({640, 480});
    EXPECT_TRUE(log.contains("has no image_width/image_height", LogLevel::Warning));
    EXPECT_TRUE(log.contains("640x480"));
    EXPECT_EQ(s.imageSize(), cv::Size(640, 480));
    EXPECT_DOUBLE_EQ(s.intrinsics().fx(), cam.intrinsics().fx());
}

TEST(CameraModelTest, LoadsTheCharucoCalibrationAndScalesAboutPixelEdges) {
    TE_REQUIRE_SHARED(path, "calibration/opencv_tutorial_camera_charuco.yml");
    const CameraModel cam = CameraModel::fromFile(path);
    EXPECT_EQ(cam.imageSize(), cv::Size(640, 480));
    EXPECT_NEAR(cam.intrinsics().fx(), 452.51, 0.01);
    const CameraModel same = cam.scaledTo({640, 480});
    EXPECT_EQ(same.intrinsics().K, cam.intrinsics().K);
    const CameraModel s = cam.scaledTo({1280, 960});
    EXPECT_NEAR(s.intrinsics().fx(), 2 * cam.intrinsics().fx(), 1e-9);
    EXPECT_NEAR(s.intrinsics().fy(), 2 * cam.intrinsics().fy(), 1e-9);
    EXPECT_NEAR(s.intrinsics().cx(), (cam.intrinsics().cx() + 0.5) * 2 - 0.5, 1e-9);
    EXPECT_NEAR(s.intrinsics().cy(), (cam.intrinsics().cy() + 0.5) * 2 - 0.5, 1e-9);
    // The same ray lands on the same relative image position.
    const cv::Point3d p(0.1, -0.05, 1.0);
    const cv::Point2d a = cam.project(p), b = s.project(p);
    EXPECT_NEAR((b.x + 0.5) / 2 - 0.5, a.x, 1e-6);
    EXPECT_NEAR((b.y + 0.5) / 2 - 0.5, a.y, 1e-6);
}

TEST(CameraModelTest, WarnsWhenTheAspectRatioChanges) {
    TE_REQUIRE_SHARED(path, "calibration/opencv_tutorial_camera_charuco.yml");
    LogCapture log;
    CameraModel::fromFile(path).scaledTo({1280, 720});
    EXPECT_TRUE(log.contains("another aspect ratio", LogLevel::Warning));
}

TEST(CameraModelTest, AcceptsKAndDNodesInXml) {
    const auto p = writeTemp("kd.xml", R"(<?xml version="1.0"?>
<opencv_storage>
<K type_id="opencv-matrix"><rows>3</rows><cols>3</cols><dt>d</dt>
  <data>500. 0. 319.5 0. 510. 239.5 0. 0. 1.</data></K>
<D type_id="opencv-matrix"><rows>1</rows><cols>4</cols><dt>d</dt><data>0.1 0.01 0. 0.</data></D>
<image_width>640</image_width><image_height>480</image_height>
</opencv_storage>
)");
    const CameraModel cam = CameraModel::fromFile(p);
    EXPECT_DOUBLE_EQ(cam.intrinsics().fy(), 510.0);
    EXPECT_EQ(cam.intrinsics().distortion.total(), 4u);
    EXPECT_EQ(cam.imageSize(), cv::Size(640, 480));
}

TEST(CameraModelTest, MissingFileNamesKeyAndFile) {
    const std::string e = errorOf([] { CameraModel::fromFile("/nonexistent/cam.yml"); });
    EXPECT_THAT(e, HasSubstr("tracker.calibrationfile"));
    EXPECT_THAT(e, HasSubstr("/nonexistent/cam.yml"));
    EXPECT_THAT(e, HasSubstr("no such file"));
}

TEST(CameraModelTest, MissingCameraMatrixNamesTheNode) {
    const auto p = writeTemp("nok.yml", "%YAML:1.0\nimage_width: 640\nimage_height: 480\n");
    const std::string e = errorOf([&] { CameraModel::fromFile(p); });
    EXPECT_THAT(e, HasSubstr(p.string()));
    EXPECT_THAT(e, HasSubstr("missing node 'camera_matrix'"));
}

TEST(CameraModelTest, MalformedFileIsAnError) {
    const auto p = writeTemp("bad.yml", "%YAML:1.0\ncamera_matrix: [1, 2\n  : : :\n");
    const std::string e = errorOf([&] { CameraModel::fromFile(p); });
    EXPECT_THAT(e, HasSubstr(p.string()));
    EXPECT_THAT(e, HasSubstr("tracker.calibrationfile"));
}

TEST(CameraModelTest, WrongMatrixShapeIsAnError) {
    const auto p = writeTemp("shape.yml", R"(%YAML:1.0
camera_matrix: !!opencv-matrix
   rows: 2
   cols: 2
   dt: d
   data: [ 1., 0., 0., 1. ]
)");
    EXPECT_THAT(errorOf([&] { CameraModel::fromFile(p); }), HasSubstr("must be a 3x3 matrix"));
    const auto q = writeTemp("dist.yml", R"(%YAML:1.0
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 500., 0., 320., 0., 500., 240., 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 3
   dt: d
   data: [ 0.1, 0.2, 0.3 ]
)");
    EXPECT_THAT(errorOf([&] { CameraModel::fromFile(q); }),
                HasSubstr("node 'distortion_coefficients' has 3 values"));
}

TEST(CameraModelTest, GenericModelFromFieldOfView) {
    const CameraModel cam = CameraModel::fromFieldOfView(90, {800, 600});
    EXPECT_TRUE(cam.isGeneric());
    EXPECT_NEAR(cam.intrinsics().fx(), 400, 1e-9);
    EXPECT_NEAR(cam.intrinsics().cx(), 399.5, 1e-9);
    const CameraModel s = cam.scaledTo({1600, 900});
    EXPECT_NEAR(s.intrinsics().fx(), 800, 1e-9); // keeps the horizontal field of view
    EXPECT_NEAR(s.intrinsics().cy(), 449.5, 1e-9);
    EXPECT_THAT(errorOf([] {
                    CameraModel::fromFieldOfView(0, {640, 480});
                }),
                HasSubstr("field of view"));
}

TEST(CameraModelTest, ProjectionMatrixMatchesThePinhole) {
    CameraIntrinsics in;
    in.K = cv::Matx33d(700, 0, 330.25, 0, 690, 250.75, 0, 0, 1);
    in.imageSize = {640, 480};
    const CameraModel cam(in);
    const glm::mat4 P = cam.projectionMatrix(0.01, 100);
    for (const cv::Point3d p :
         {cv::Point3d(0, 0, 1), cv::Point3d(0.2, -0.1, 0.8), cv::Point3d(-0.3, 0.25, 2.5)}) {
        const cv::Point2d cv = cam.project(p);
        // OpenGL camera: (x, -y, -z).
        const cv::Point2d gl = glPixel(P, glm::vec4(p.x, -p.y, -p.z, 1), in.imageSize);
        EXPECT_NEAR(gl.x, cv.x, 1e-3);
        EXPECT_NEAR(gl.y, cv.y, 1e-3);
    }
    // Depth: near and far map to -1 and 1.
    const glm::vec4 n = P * glm::vec4(0, 0, -0.01, 1), f = P * glm::vec4(0, 0, -100, 1);
    EXPECT_NEAR(n.z / n.w, -1, 1e-4);
    EXPECT_NEAR(f.z / f.w, 1, 1e-4);
    EXPECT_THAT(errorOf([&] { cam.projectionMatrix(1, 0.5); }), HasSubstr("near < far"));
}

TEST(CameraModelTest, UndistortionMapAgreesWithUndistortPoints) {
    TE_REQUIRE_SHARED(path, "calibration/opencv_tutorial_camera_charuco.yml");
    const CameraModel cam = CameraModel::fromFile(path);
    cv::Mat m1, m2;
    cam.undistortMaps(m1, m2, CV_32FC1);
    ASSERT_EQ(m1.size(), cv::Size(640, 480));
    // The map sends an undistorted pixel to where it is in the distorted
    // frame; undistortPoints goes the other way.
    const cv::Point2f distorted = cam.project({0.3, 0.2, 1.0});
    std::vector<cv::Point2f> u;
    cam.undistortPoints({distorted}, u);
    const int x = cvRound(u[0].x), y = cvRound(u[0].y);
    ASSERT_TRUE(x >= 0 && y >= 0 && x < 640 && y < 480);
    const cv::Point2f back(m1.at<float>(y, x), m2.at<float>(y, x));
    EXPECT_LT(cv::norm(back - distorted), 1.5f); // within the rounding to a pixel
}

} // namespace
} // namespace te
