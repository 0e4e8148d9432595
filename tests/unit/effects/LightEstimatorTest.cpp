#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <thirdeye/effects/LightEstimator.hpp>
#include <thirdeye/input/PixelConversion.hpp>
#include <thirdeye/input/SyntheticScene.hpp>

using namespace te;

namespace {

Frame bgrFrame(const cv::Mat& bgr, double time = 0) {
    Frame f;
    f.pixels = bgr;
    f.format = PixelFormat::BGR;
    f.size = bgr.size();
    f.mediaTime = time;
    return f;
}

Frame converted(const Frame& bgr, PixelFormat to) {
    Frame out;
    convertFrame(bgr, to, out);
    out.mediaTime = bgr.mediaTime;
    return out;
}

LightEstimationOptions noSmoothing() {
    LightEstimationOptions o;
    o.smoothing = 0;
    return o;
}

// A textured frame (so YUV chroma subsampling has something to do).
cv::Mat texture(cv::Size size, double gain) {
    cv::Mat m(size, CV_8UC3);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x)
            m.at<cv::Vec3b>(y, x) =
                cv::Vec3b(cv::saturate_cast<uchar>(gain * (60 + (x * 7) % 90)),
                          cv::saturate_cast<uchar>(gain * (90 + (y * 5) % 80)),
                          cv::saturate_cast<uchar>(gain * (120 + (x + y) % 70)));
    return m;
}

} // namespace

TEST(LightEstimator, MeanLumaOfAUniformFrame) {
    LightEstimator est(noSmoothing());
    const auto& e = est.update(bgrFrame(cv::Mat(60, 80, CV_8UC3, cv::Scalar(128, 128, 128))));
    EXPECT_TRUE(e.valid);
    EXPECT_NEAR(e.frameLuma, 128.0f / 255.0f, 1e-4f);
    EXPECT_NEAR(e.intensity, e.frameLuma, 1e-6f);
    // BT.601 weights: pure green is brighter than pure blue.
    const float green =
        est.update(bgrFrame(cv::Mat(60, 80, CV_8UC3, cv::Scalar(0, 255, 0)), 1)).frameLuma;
    const float blue =
        est.update(bgrFrame(cv::Mat(60, 80, CV_8UC3, cv::Scalar(255, 0, 0)), 2)).frameLuma;
    EXPECT_NEAR(green, 0.587f, 1e-3f);
    EXPECT_NEAR(blue, 0.114f, 1e-3f);
}

TEST(LightEstimator, YuvFramesAreReadFromTheirYPlaneAndAgreeWithBgr) {
    const Frame bgr = bgrFrame(texture({160, 120}, 1.0));
    LightEstimator ref(noSmoothing());
    const LightEstimate r = ref.update(bgr);
    for (PixelFormat f : {PixelFormat::NV21, PixelFormat::NV12, PixelFormat::I420,
                          PixelFormat::YUYV, PixelFormat::RGBA, PixelFormat::GRAY}) {
        LightEstimator est(noSmoothing());
        const LightEstimate e = est.update(converted(bgr, f));
        EXPECT_NEAR(e.frameLuma, r.frameLuma, 0.01f) << toString(f);
        if (f != PixelFormat::GRAY) {
            EXPECT_NEAR(e.meanColor.r, r.meanColor.r, 0.02f) << toString(f);
            EXPECT_NEAR(e.meanColor.b, r.meanColor.b, 0.02f) << toString(f);
        }
    }
    // The Y plane alone decides the luma of a YUV frame: change chroma only.
    Frame nv21 = converted(bgr, PixelFormat::NV21);
    LightEstimator a(noSmoothing()), b(noSmoothing());
    const float before = a.update(nv21).frameLuma;
    nv21.pixels.rowRange(120, 180).setTo(200);
    EXPECT_FLOAT_EQ(b.update(nv21).frameLuma, before);
}

TEST(LightEstimator, ADarkerFrameGivesALowerEstimateMonotonically) {
    LightEstimationOptions o = noSmoothing();
    o.minScale = 0;
    o.maxScale = 10;
    LightEstimator est(o);
    float previousIntensity = -1, previousScale = -1, previousLight = -1;
    for (double gain = 0.1; gain <= 1.6; gain += 0.1) {
        const LightEstimate e = est.update(bgrFrame(texture({96, 72}, gain), gain));
        EXPECT_GT(e.intensity, previousIntensity) << gain;
        EXPECT_GT(e.scale, previousScale) << gain;
        const LightUniforms u = lightUniforms(o, e);
        const float light = u.ambient.g + u.lightColor.g;
        EXPECT_GT(light, previousLight) << gain;
        previousIntensity = e.intensity, previousScale = e.scale, previousLight = light;
    }
    // The configured clamp holds.
    LightEstimationOptions c = noSmoothing();
    c.minScale = 0.5f;
    c.maxScale = 1.2f;
    LightEstimator clamped(c);
    EXPECT_FLOAT_EQ(clamped.update(bgrFrame(texture({96, 72}, 0.05))).scale, 0.5f);
    EXPECT_FLOAT_EQ(clamped.update(bgrFrame(texture({96, 72}, 3.0), 1)).scale, 1.2f);
}

TEST(LightEstimator, SmoothingFollowsItsTimeConstant) {
    LightEstimationOptions o;
    o.smoothing = 0.5f;
    o.stride = 1;
    LightEstimator est(o);
    const cv::Mat dark(40, 40, CV_8UC3, cv::Scalar(51, 51, 51));      // luma 0.2
    const cv::Mat bright(40, 40, CV_8UC3, cv::Scalar(204, 204, 204)); // luma 0.8
    est.update(bgrFrame(dark, 0.0));
    EXPECT_NEAR(est.estimate().intensity, 0.2f, 1e-4f); // the first frame is taken as is
    // 30 fps for one time constant: 1 - 1/e of the step.
    for (int i = 1; i <= 15; ++i)
        est.update(bgrFrame(bright, i / 30.0));
    EXPECT_NEAR(est.estimate().intensity, 0.2f + 0.6f * (1 - std::exp(-1.0f)), 0.005f);
    EXPECT_NEAR(est.estimate().frameLuma, 0.8f, 1e-4f);
    // Time going back (a seek) restarts from the frame.
    est.update(bgrFrame(dark, 0.1));
    EXPECT_NEAR(est.estimate().intensity, 0.2f, 1e-4f);
}

TEST(LightEstimator, ColourTemperatureAndWhiteBalance) {
    EXPECT_NEAR(colorTemperature({1, 1, 1}), 6504, 100);
    EXPECT_LT(colorTemperature({1.0f, 0.75f, 0.5f}), 4000); // warm, tungsten-like
    EXPECT_GT(colorTemperature({0.7f, 0.8f, 1.0f}), 8000);  // cool, shade-like
    LightEstimator est(noSmoothing());
    const auto& warm = est.update(bgrFrame(cv::Mat(30, 40, CV_8UC3, cv::Scalar(110, 170, 230))));
    EXPECT_LT(warm.colorTemperature, 4500);
    EXPECT_GT(warm.illuminant.r, warm.illuminant.b);
    const LightUniforms u = lightUniforms(noSmoothing(), warm);
    EXPECT_GT(u.lightColor.r, u.lightColor.b);
    LightEstimationOptions off = noSmoothing();
    off.whiteBalance = false;
    const LightUniforms n = lightUniforms(off, warm);
    EXPECT_FLOAT_EQ(n.lightColor.r, n.lightColor.b);
}

TEST(LightEstimator, DisabledEstimationLeavesTheBaseLight) {
    LightEstimationOptions o;
    o.enabled = false;
    LightEstimator est(o);
    const LightUniforms u = lightUniforms(o, est.update(bgrFrame(texture({64, 48}, 0.2))));
    EXPECT_EQ(u.ambient, glm::vec3(o.ambient));
    EXPECT_EQ(u.lightColor, glm::vec3(o.diffuse));
    EXPECT_FALSE(u.useSh);
}

// Frames of an environment with one bright lobe towards `l` (OpenGL camera
// frame), as a 90 degree camera sees it.
cv::Mat lobeFrame(const glm::vec3& l, cv::Size size) {
    cv::Mat m(size, CV_8UC3);
    const double f = 0.5 * size.width;
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
            const glm::vec3 d = glm::normalize(
                glm::vec3(static_cast<float>((x - 0.5 * size.width + 0.5) / f),
                          static_cast<float>(-(y - 0.5 * size.height + 0.5) / f), -1.0f));
            const float v = 40.0f + 200.0f * std::pow(std::max(0.0f, glm::dot(d, l)), 8.0f);
            m.at<cv::Vec3b>(y, x) = cv::Vec3b::all(cv::saturate_cast<uchar>(v));
        }
    return m;
}

TEST(LightEstimator, ALightMovedLeftMovesTheEstimatedDirectionLeft) {
    const cv::Size size(160, 120);
    LightEstimator est(noSmoothing());
    est.setCamera({80, 0, 79.5, 0, 80, 59.5, 0, 0, 1}, size);
    float previous = 2;
    // From 40 degrees right to 40 degrees left of the view axis.
    for (int deg = 40; deg >= -40; deg -= 10) {
        const float a = glm::radians(static_cast<float>(deg));
        const glm::vec3 l(std::sin(a), 0.2f, -std::cos(a));
        const LightEstimate e =
            est.update(bgrFrame(lobeFrame(glm::normalize(l), size), deg + 100.0));
        EXPECT_LT(e.direction.x, previous) << deg;
        if (deg >= 20) {
            EXPECT_GT(e.direction.x, 0.2f) << deg;
        }
        if (deg <= -20) {
            EXPECT_LT(e.direction.x, -0.2f) << deg;
        }
        EXPECT_GT(e.direction.y, 0.0f) << deg; // the lobe is a little above the axis
        previous = e.direction.x;
    }
}

TEST(LightEstimator, SyntheticSceneLitFromTheLeftOrRight) {
    // The synthetic table with its lighting gradient turned from the right
    // (0 deg, brighter to the right) through below to the left (180 deg).
    SyntheticOptions so;
    so.size = {192, 108};
    so.trajectory.mode = SyntheticTrajectory::Mode::Static;
    so.degrade.noise = 0;
    so.degrade.gradient = 0.6;
    so.supersample = 1;
    float previous = 2;
    for (int angle = 0; angle <= 180; angle += 45) {
        so.degrade.gradientAngle = angle;
        SyntheticScene scene(so);
        Frame f;
        scene.render(0, f);
        LightEstimator est(noSmoothing());
        est.setCamera(f.truth->camera.K, f.truth->camera.imageSize);
        const LightEstimate e = est.update(f);
        EXPECT_LT(e.direction.x, previous) << angle;
        previous = e.direction.x;
        if (angle == 0) {
            EXPECT_GT(e.direction.x, 0.3f);
        }
        if (angle == 180) {
            EXPECT_LT(e.direction.x, -0.3f);
        }
    }
}

TEST(LightEstimator, ShAmbientIsBrighterOnTheLitSide) {
    LightEstimator est(noSmoothing());
    const cv::Size size(160, 120);
    est.setCamera({80, 0, 79.5, 0, 80, 59.5, 0, 0, 1}, size);
    const LightEstimate e = est.update(bgrFrame(lobeFrame({-0.6f, 0.0f, -0.8f}, size)));
    const LightUniforms u = lightUniforms(noSmoothing(), e);
    ASSERT_TRUE(u.useSh);
    auto shade = [&](const glm::vec3& n) {
        const auto b = shBasis(n);
        glm::vec3 s(0);
        for (std::size_t k = 0; k < 9; ++k)
            s += u.sh.c[k] * b[k];
        return s.g;
    };
    EXPECT_GT(shade({-1, 0, 0}), shade({1, 0, 0}));
    // Normalised: about 1 on average over directions.
    float mean = 0;
    for (int f = 0; f < 6; ++f)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i)
                mean += shade(EnvironmentFaces::texelDirection(f, i, j, 4)) / 96.0f;
    EXPECT_NEAR(mean, 1.0f, 0.1f);
}

TEST(LightEstimator, UpdateReusesItsBuffers) {
    LightEstimator est(noSmoothing());
    const Frame a = bgrFrame(texture({320, 240}, 1.0), 0);
    est.update(a);
    const void* thumb = est.thumbnail().data;
    const void* face = est.environment().face(0).data;
    for (int i = 1; i < 5; ++i)
        est.update(bgrFrame(texture({320, 240}, 0.5 + 0.1 * i), i));
    EXPECT_EQ(est.thumbnail().data, thumb);
    EXPECT_EQ(est.environment().face(0).data, face);
}

TEST(LightEstimator, TheShadowLightFollowsTheEstimatedAzimuth) {
    // A camera looking along world +y, tilted down: world -> OpenGL camera.
    const glm::mat4 view = glm::lookAt(glm::vec3(0, -0.4f, 0.3f), glm::vec3(0), glm::vec3(0, 0, 1));
    LightEstimate e;
    e.valid = true;
    e.directionality = 0.3f;
    e.direction = glm::normalize(glm::vec3(-1.0f, 0.1f, 0.2f)); // to the camera's left
    const glm::vec3 configured = glm::normalize(glm::vec3(0.3f, -0.4f, 1.0f));
    const glm::vec3 d = followEstimatedLight(configured, e, view);
    EXPECT_NEAR(glm::length(d), 1.0f, 1e-5f);
    EXPECT_NEAR(d.z, configured.z, 1e-5f); // elevation kept
    EXPECT_LT(d.x, -0.3f);                 // the camera's left is world -x here
    // Too uniform an estimate, or none: the configured light.
    e.directionality = 0.0f;
    EXPECT_EQ(followEstimatedLight(configured, e, view), configured);
    EXPECT_EQ(followEstimatedLight(configured, LightEstimate{}, view), configured);
}
