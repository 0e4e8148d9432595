#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>
#include <thirdeye/effects/EnvironmentFaces.hpp>

using namespace te;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The cube map lookup of the OpenGL specification (§8.13): the face and
// texel a direction selects. Independent of texelDirection().
void lookup(const glm::vec3& r, int n, int& face, int& i, int& j) {
    const float ax = std::abs(r.x), ay = std::abs(r.y), az = std::abs(r.z);
    float sc, tc, ma;
    if (ax >= ay && ax >= az) {
        face = r.x > 0 ? 0 : 1, ma = ax, sc = r.x > 0 ? -r.z : r.z, tc = -r.y;
    } else if (ay >= az) {
        face = r.y > 0 ? 2 : 3, ma = ay, sc = r.x, tc = r.y > 0 ? r.z : -r.z;
    } else {
        face = r.z > 0 ? 4 : 5, ma = az, sc = r.z > 0 ? r.x : -r.x, tc = -r.y;
    }
    const float s = 0.5f * (sc / ma + 1.0f), t = 0.5f * (tc / ma + 1.0f);
    i = std::min(n - 1, static_cast<int>(s * n));
    j = std::min(n - 1, static_cast<int>(t * n));
}

cv::Matx33d camera(double f, cv::Size size) {
    return {f, 0, 0.5 * size.width - 0.5, 0, f, 0.5 * size.height - 0.5, 0, 0, 1};
}

} // namespace

TEST(EnvironmentFaces, TexelDirectionsFollowTheOpenGLCubeLayout) {
    const int n = 8;
    for (int f = 0; f < 6; ++f)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const glm::vec3 d = EnvironmentFaces::texelDirection(f, i, j, n);
                EXPECT_NEAR(glm::length(d), 1.0f, 1e-5f);
                int face, ii, jj;
                lookup(d, n, face, ii, jj);
                EXPECT_EQ(face, f);
                EXPECT_EQ(ii, i);
                EXPECT_EQ(jj, j);
            }
}

TEST(EnvironmentFaces, SolidAnglesCoverTheSphere) {
    const int n = 16;
    double sum = 0;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            sum += EnvironmentFaces::texelSolidAngle(i, j, n);
    EXPECT_NEAR(6 * sum, 4 * kPi, 1e-9);
    // Texels at a face's centre subtend more than those at its corner.
    EXPECT_GT(EnvironmentFaces::texelSolidAngle(n / 2, n / 2, n),
              EnvironmentFaces::texelSolidAngle(0, 0, n));
}

TEST(EnvironmentFaces, InsideTheFieldOfViewADirectionSamplesItsPinholePixel) {
    const cv::Size size(640, 480);
    const cv::Matx33d K(600, 0, 310, 0, 590, 250, 0, 0, 1);
    for (double u : {0.0, 17.0, 320.0, 601.5, 639.0})
        for (double v : {0.0, 100.0, 240.0, 479.0}) {
            // OpenCV ray through (u, v), expressed in the OpenGL camera frame.
            const double x = (u - K(0, 2)) / K(0, 0), y = (v - K(1, 2)) / K(1, 1);
            const glm::vec3 gl(static_cast<float>(x), static_cast<float>(-y), -1.0f);
            const cv::Point2d p = EnvironmentFaces::imagePoint(gl * 3.0f, K, size);
            EXPECT_NEAR(p.x, u, 1e-3) << u << "," << v;
            EXPECT_NEAR(p.y, v, 1e-3) << u << "," << v;
        }
}

TEST(EnvironmentFaces, BehindTheCameraTheImageIsMirroredContinuously) {
    const cv::Size size(640, 480);
    const cv::Matx33d K = camera(500, size);
    // Straight behind the camera: the image centre.
    const cv::Point2d back = EnvironmentFaces::imagePoint({0, 0, 1}, K, size);
    EXPECT_NEAR(back.x, K(0, 2), 1e-6);
    EXPECT_NEAR(back.y, K(1, 2), 1e-6);
    // Sweeping from ahead to behind along the right: u rises to the border,
    // then falls back; no jump anywhere.
    double previous = K(0, 2), peak = 0;
    bool falling = false;
    for (int k = 0; k <= 360; ++k) {
        const double a = kPi * k / 360.0; // 0 ahead .. pi behind
        const glm::vec3 d(static_cast<float>(std::sin(a)), 0.0f, static_cast<float>(-std::cos(a)));
        const double u = EnvironmentFaces::imagePoint(d, K, size).x;
        EXPECT_LT(std::abs(u - previous), 8.0) << k;
        EXPECT_GE(u, 0.0);
        EXPECT_LE(u, 639.0);
        if (u < previous - 1e-9)
            falling = true;
        if (falling) {
            EXPECT_LE(u, previous + 1e-9) << k;
        }
        peak = std::max(peak, u);
        previous = u;
    }
    EXPECT_NEAR(peak, 639.0, 0.6);
    EXPECT_NEAR(previous, K(0, 2), 1e-6);
}

TEST(EnvironmentFaces, FacesShowTheImageOnTheirSide) {
    // Left half red, right half blue (BGR), a camera of 90 degrees.
    const cv::Size size(128, 96);
    cv::Mat image(size, CV_8UC3, cv::Scalar(255, 0, 0));
    image.colRange(0, 64).setTo(cv::Scalar(0, 0, 255));
    EnvironmentFaces env;
    env.configure(camera(64, size), size, 32);
    env.build(image);
    ASSERT_EQ(env.face(0).size(), cv::Size(32, 32));
    const cv::Scalar right = cv::mean(env.face(0)); // +X: right of the camera
    const cv::Scalar left = cv::mean(env.face(1));  // -X
    EXPECT_GT(right[0], 200);
    EXPECT_LT(right[2], 50);
    EXPECT_GT(left[2], 200);
    EXPECT_LT(left[0], 50);
    // The face ahead (-Z) holds both halves; in OpenGL's layout its column
    // 0 is the camera's right (the cube is seen from inside).
    const cv::Mat ahead = env.face(5);
    EXPECT_GT(ahead.at<cv::Vec3b>(16, 4)[0], 200);
    EXPECT_GT(ahead.at<cv::Vec3b>(16, 27)[2], 200);
}

TEST(EnvironmentFaces, LargeImagesAreReducedBeforeSampling) {
    // A fine checkerboard must average to grey, not alias into stripes.
    const cv::Size size(1920, 1080);
    cv::Mat image(size, CV_8UC1);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x)
            image.at<std::uint8_t>(y, x) = ((x / 2 + y / 2) % 2) ? 255 : 0;
    EnvironmentFaces env;
    env.configure(camera(1600, size), size, 32);
    env.build(image);
    double lo = 255, hi = 0;
    cv::minMaxLoc(env.face(5), &lo, &hi);
    EXPECT_GT(lo, 90);
    EXPECT_LT(hi, 165);
}
