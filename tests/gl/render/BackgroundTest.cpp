#include "GlTest.hpp"
#include "Golden.hpp"

#include <gmock/gmock.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/render/Background.hpp>
#include <thirdeye/render/Framebuffer.hpp>

using namespace te;
using ::testing::HasSubstr;

namespace {

class BackgroundTest : public test::GlTest {};

// A picture with structure in every channel and an asymmetric layout, so a
// flip, a channel swap or an offset all show.
cv::Mat testPattern(cv::Size size) {
    cv::Mat img(size, CV_8UC3);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x)
            img.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(x * 255 / size.width),
                                                static_cast<uchar>(y * 255 / size.height),
                                                static_cast<uchar>(((x / 16 + y / 16) % 2) * 200));
    cv::rectangle(img, {8, 8, size.width / 4, size.height / 5}, {0, 0, 255}, cv::FILLED);
    cv::circle(img, {size.width * 3 / 4, size.height * 2 / 3}, size.height / 6, {255, 255, 255}, 3);
    cv::putText(img, "TE", {size.width / 3, size.height / 2}, cv::FONT_HERSHEY_SIMPLEX, 1.0,
                {20, 220, 20}, 2);
    return img;
}

cv::Mat render(Background& bg, cv::Size target, int samples = 0) {
    Framebuffer fb({.size = target, .samples = samples});
    fb.bind();
    gl::clear({0, 0, 0, 1});
    bg.draw(target, samples);
    cv::Mat out;
    fb.read(out);
    return out;
}

// OpenCV frames in the Frame layouts (see input/Frame.hpp).
cv::Mat toYuv(const cv::Mat& bgr, PixelFormat f) {
    cv::Mat out;
    switch (f) {
    case PixelFormat::I420:
        cv::cvtColor(bgr, out, cv::COLOR_BGR2YUV_I420);
        break;
    case PixelFormat::NV12:
    case PixelFormat::NV21: {
        cv::Mat i420;
        cv::cvtColor(bgr, i420, cv::COLOR_BGR2YUV_I420);
        const int w = bgr.cols, h = bgr.rows;
        out.create(h * 3 / 2, w, CV_8UC1);
        i420.rowRange(0, h).copyTo(out.rowRange(0, h));
        const uchar* u = i420.ptr(h);
        const uchar* v = u + (w / 2) * (h / 2);
        uchar* uv = out.ptr(h);
        for (int i = 0; i < (w / 2) * (h / 2); ++i) {
            uv[2 * i] = f == PixelFormat::NV12 ? u[i] : v[i];
            uv[2 * i + 1] = f == PixelFormat::NV12 ? v[i] : u[i];
        }
        break;
    }
    case PixelFormat::YUYV: {
        cv::Mat yuv;
        cv::cvtColor(bgr, yuv, cv::COLOR_BGR2YUV);
        out.create(bgr.size(), CV_8UC2);
        for (int y = 0; y < bgr.rows; ++y)
            for (int x = 0; x < bgr.cols; x += 2) {
                const auto a = yuv.at<cv::Vec3b>(y, x), b = yuv.at<cv::Vec3b>(y, x + 1);
                out.at<cv::Vec2b>(y, x) = {a[0], static_cast<uchar>((a[1] + b[1]) / 2)};
                out.at<cv::Vec2b>(y, x + 1) = {b[0], static_cast<uchar>((a[2] + b[2]) / 2)};
            }
        break;
    }
    default:
        out = bgr;
    }
    return out;
}

int cvCode(PixelFormat f) {
    switch (f) {
    case PixelFormat::NV12:
        return cv::COLOR_YUV2BGR_NV12;
    case PixelFormat::NV21:
        return cv::COLOR_YUV2BGR_NV21;
    case PixelFormat::I420:
        return cv::COLOR_YUV2BGR_I420;
    default:
        return cv::COLOR_YUV2BGR_YUYV;
    }
}

} // namespace

TEST(BackgroundFit, RectanglesKeepTheAspect) {
    EXPECT_EQ(Background::fitRect({640, 480}, {640, 480}, FitMode::Fit),
              (Viewport{0, 0, 640, 480}));
    EXPECT_EQ(Background::fitRect({640, 480}, {1280, 480}, FitMode::Fit),
              (Viewport{320, 0, 640, 480}));
    EXPECT_EQ(Background::fitRect({640, 480}, {1280, 480}, FitMode::Crop),
              (Viewport{0, -240, 1280, 960}));
    EXPECT_EQ(Background::fitRect({640, 480}, {1280, 480}, FitMode::Stretch),
              (Viewport{0, 0, 1280, 480}));
    EXPECT_EQ(fitModeFromString("CROP"), FitMode::Crop);
    EXPECT_THROW(fitModeFromString("zoom"), Error);
}

TEST_F(BackgroundTest, EveryPathReproducesABgrFrameExactlyAtOneToOne) {
    const cv::Mat img = testPattern({160, 120});
    for (auto path : {BackgroundPath::Blit, BackgroundPath::Shader})
        for (bool linear : {false, true}) {
            Background bg({.path = path, .linear = linear});
            bg.upload(img, PixelFormat::BGR);
            const cv::Mat out = render(bg, img.size());
            EXPECT_EQ(bg.lastPath(), path);
            EXPECT_EQ(cv::norm(out, img, cv::NORM_INF), 0)
                << toString(path) << (linear ? " linear" : " nearest");
        }
}

TEST_F(BackgroundTest, PackedFormatsAgreeWithTheBgrFrame) {
    const cv::Mat img = testPattern({96, 64});
    cv::Mat rgb, bgra, rgba, gray;
    cv::cvtColor(img, rgb, cv::COLOR_BGR2RGB);
    cv::cvtColor(img, bgra, cv::COLOR_BGR2BGRA);
    cv::cvtColor(img, rgba, cv::COLOR_BGR2RGBA);
    cv::cvtColor(img, gray, cv::COLOR_BGR2GRAY);
    cv::Mat gray3;
    cv::cvtColor(gray, gray3, cv::COLOR_GRAY2BGR);
    for (auto path : {BackgroundPath::Blit, BackgroundPath::Shader}) {
        Background bg({.path = path});
        for (auto [m, f, want] : {std::tuple{rgb, PixelFormat::RGB, img},
                                  {bgra, PixelFormat::BGRA, img},
                                  {rgba, PixelFormat::RGBA, img},
                                  {gray, PixelFormat::GRAY, gray3}}) {
            bg.upload(m, f);
            EXPECT_EQ(cv::norm(render(bg, img.size()), want, cv::NORM_INF), 0)
                << toString(path) << " " << static_cast<int>(f);
        }
    }
}

TEST_F(BackgroundTest, YuvFramesAreConvertedInTheShaderLikeOpenCvDoes) {
    const cv::Mat img = testPattern({128, 96});
    for (auto f : {PixelFormat::NV21, PixelFormat::NV12, PixelFormat::I420, PixelFormat::YUYV}) {
        const cv::Mat yuv = toYuv(img, f);
        cv::Mat reference;
        cv::cvtColor(yuv, reference, cvCode(f));
        Background bg({.linear = false});
        bg.upload(yuv, f);
        const cv::Mat out = render(bg, img.size());
        EXPECT_EQ(bg.lastPath(), BackgroundPath::Shader);
        // Rounding differs by at most a step or two between GPU and CPU.
        EXPECT_LE(cv::norm(out, reference, cv::NORM_INF), 3) << static_cast<int>(f);
    }
}

TEST_F(BackgroundTest, BlitRefusesYuvWithAClearMessage) {
    Background bg({.path = BackgroundPath::Blit});
    const cv::Mat nv21 = toYuv(testPattern({64, 48}), PixelFormat::NV21);
    try {
        bg.upload(nv21, PixelFormat::NV21);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_THAT(e.what(), HasSubstr("render.background.path = blit cannot show nv21"));
    }
    try {
        bg.upload(cv::Mat(10, 10, CV_8UC3), PixelFormat::NV21);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_THAT(e.what(), HasSubstr("nv21 frame must be CV_8UC1"));
    }
}

TEST_F(BackgroundTest, FitAndCropMatchTheGoldenImages) {
    const cv::Mat img = testPattern({160, 120});
    Background bg;
    bg.upload(img, PixelFormat::BGR);
    // 160x120 into 240x100: fit leaves bars left and right, crop cuts top and bottom.
    EXPECT_TRUE(test::matchesGolden(render(bg, {240, 100}), "background_fit"));
    bg.setFit(FitMode::Crop);
    EXPECT_TRUE(test::matchesGolden(render(bg, {240, 100}), "background_crop"));
}

TEST_F(BackgroundTest, MultisampledTargetsFallBackToTheShaderAndAgree) {
    const cv::Mat img = testPattern({96, 64});
    Background bg;
    bg.upload(img, PixelFormat::BGR);
    const cv::Mat msaa = render(bg, img.size(), 4);
    EXPECT_EQ(bg.lastPath(), BackgroundPath::Shader);
    EXPECT_EQ(cv::norm(msaa, img, cv::NORM_INF), 0);
}

TEST_F(BackgroundTest, UndistortionMatchesOpenCvRemap) {
    const cv::Size size(160, 120);
    const cv::Mat img = testPattern(size);
    const cv::Matx33d K(150, 0, 80, 0, 150, 60, 0, 0, 1);
    const cv::Mat dist = (cv::Mat_<double>(1, 5) << -0.3, 0.1, 0, 0, 0);
    cv::Mat mx, my;
    cv::initUndistortRectifyMap(K, dist, cv::noArray(), K, size, CV_32FC1, mx, my);
    cv::Mat reference;
    cv::remap(img, reference, mx, my, cv::INTER_NEAREST, cv::BORDER_CONSTANT);

    Background bg({.linear = false});
    bg.setUndistortion(mx, my);
    bg.upload(img, PixelFormat::BGR);
    const cv::Mat out = render(bg, size);
    EXPECT_EQ(bg.lastPath(), BackgroundPath::Shader);
    // Nearest sampling may round a map value that sits on a pixel boundary
    // differently: allow a few such pixels.
    const auto d = test::diffImages(out, reference, 40);
    EXPECT_LT(d.largeFraction, 0.01);
    EXPECT_LT(d.mean, 2.0);
}
