#include "EffectsScene.hpp"
#include "Golden.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <iostream>
#include <opencv2/imgproc.hpp>
#include <thirdeye/effects/gl/RefractionRenderer.hpp>
#include <thirdeye/render/Model.hpp>

using namespace te;
using namespace te::test;

namespace {

const glm::vec3 kCentre(0.0f, 0.0f, 0.03f);
constexpr float kRadius = 0.03f;

class RefractionTest : public EffectsScene {
protected:
    void SetUp() override {
        EffectsScene::SetUp();
        if (HasFatalFailure())
            return;
        m_sphere = Mesh(MeshData::sphere(kRadius, 96, 48));
    }

    cv::Mat render(RefractionRenderer& glass, bool object = true) {
        beginFrame();
        glass.prepare(m_picture, intrinsics().K, m_target->size(),
                      m_background->imageViewport(m_target->size()));
        if (object)
            glass.draw(m_sphere, m_projection, m_view, glm::translate(glm::mat4(1.0f), kCentre));
        return endFrame();
    }

    // Pixels whose centre sees the sphere, at least `margin` px inside its outline.
    cv::Mat sphereMask(int margin = 1) const {
        cv::Mat m(kHeight, kWidth, CV_8U, cv::Scalar(0));
        for (int v = 0; v < kHeight; ++v)
            for (int u = 0; u < kWidth; ++u) {
                const Ray r = pixelRay(u, v);
                const glm::vec3 oc = r.origin - kCentre;
                const float b = glm::dot(oc, r.direction);
                if (b * b - (glm::dot(oc, oc) - kRadius * kRadius) > 0)
                    m.at<uchar>(v, u) = 255;
            }
        cv::erode(m, m, cv::Mat(), {-1, -1}, margin);
        return m;
    }

    Mesh m_sphere;
};

struct Diff {
    double mean = 0, max = 0, over12 = 0;
};

Diff diffIn(const cv::Mat& a, const cv::Mat& b, const cv::Mat& mask) {
    cv::Mat d;
    cv::absdiff(a, b, d);
    std::vector<cv::Mat> ch;
    cv::split(d, ch);
    const cv::Mat m = cv::max(ch[0], cv::max(ch[1], ch[2]));
    Diff r;
    r.mean = cv::mean(m, mask)[0];
    cv::minMaxLoc(m, nullptr, &r.max, nullptr, nullptr, mask);
    r.over12 = static_cast<double>(cv::countNonZero((m > 12) & mask)) / cv::countNonZero(mask);
    return r;
}

} // namespace

TEST_F(RefractionTest, AtIndexOneTheObjectIsInvisible) {
    const cv::Mat mask = sphereMask();
    ASSERT_GT(cv::countNonZero(mask), 1000);
    for (RefractionMode mode : {RefractionMode::Screen, RefractionMode::Cubemap}) {
        SCOPED_TRACE(toString(mode));
        RefractionOptions o;
        o.mode = mode;
        o.index = 1.0f;
        o.reflection = true; // the Fresnel reflectance vanishes at index 1
        o.cubeSize = 512;    // finer than the image: the cube adds little blur
        RefractionRenderer glass(o);
        const cv::Mat background = render(glass, false);
        const Diff same = diffIn(render(glass), background, mask);
        std::cout << "[ info ] index 1.0, " << toString(mode) << ": mean diff " << same.mean
                  << ", max " << same.max << ", > 12: " << same.over12 * 100 << " %\n";
        if (mode == RefractionMode::Screen) {
            // The view ray itself: the very pixel behind the fragment.
            EXPECT_LE(same.max, 2) << "mean " << same.mean;
        } else {
            // Through the environment cube: resampled twice, so not bit-exact.
            EXPECT_LE(same.mean, 1.0) << "max " << same.max;
            EXPECT_LE(same.max, 8) << "mean " << same.mean;
        }
        // The same object with glass's index is plainly visible: the test can fail.
        o.index = 0.67f;
        glass.setOptions(o);
        const Diff glassy = diffIn(render(glass), background, mask);
        EXPECT_GT(glassy.mean, 8.0);
    }
}

TEST_F(RefractionTest, ScreenLookupsStayInsideTheImage) {
    // A wider target: the image is letterboxed between magenta bars, and a
    // strongly refracting ball sits at the image's left edge. What it shows
    // must come from the image, never from the bars (thesis Figure 36).
    const cv::Size wide(260, kHeight);
    Framebuffer target({.size = wide});
    RefractionOptions o;
    o.index = 0.5f;
    o.depth = 0.3f;
    o.reflection = false;
    RefractionRenderer glass(o);
    const Viewport image = m_background->imageViewport(wide);
    ASSERT_EQ(image.x, 30);
    // The ball's centre lands on image column 8.
    const Ray r = pixelRay(8, 75);
    const glm::vec3 centre = r.origin + 0.3f * r.direction;
    target.bind();
    gl::clear({1, 0, 1, 1});
    m_background->draw(wide);
    gl::setDepthTest(true);
    glass.prepare(m_picture, intrinsics().K, wide, image);
    glass.draw(m_sphere, m_projection, m_view, glm::translate(glm::mat4(1.0f), centre));
    gl::setDepthTest(false);
    cv::Mat out;
    target.read(out);
    const cv::Point2d c = project(centre);
    const int ballPx = static_cast<int>(170 * kRadius / 0.3f);
    int inside = 0, magenta = 0;
    for (int v = 0; v < kHeight; ++v)
        for (int u = 0; u < kWidth; ++u) {
            if (std::hypot(u - c.x, v - c.y) > ballPx - 2)
                continue;
            ++inside;
            const cv::Vec3b p = out.at<cv::Vec3b>(v, u + image.x);
            magenta += (p[0] > 200 && p[2] > 200 && p[1] < 60) ? 1 : 0;
        }
    EXPECT_GT(inside, 50);
    EXPECT_EQ(magenta, 0);
    // The bars stay magenta where nothing is drawn.
    EXPECT_EQ(out.at<cv::Vec3b>(5, 3), cv::Vec3b(255, 0, 255));
}

TEST_F(RefractionTest, GoldenGlassTorus) {
    const Model torus(ModelData::fromMesh(MeshData::torus(0.035f, 0.014f, 64, 32)));
    const glm::mat4 place = glm::rotate(glm::translate(glm::mat4(1.0f), {0, 0, 0.035f}),
                                        glm::radians(70.0f), glm::vec3(1, 0, 0));
    cv::Mat frames[2];
    for (int m = 0; m < 2; ++m) {
        RefractionOptions o; // the defaults: screen, index 0.67, reflection
        o.mode = m ? RefractionMode::Cubemap : RefractionMode::Screen;
        o.tint = {0.92f, 0.97f, 1.0f};
        RefractionRenderer glass(o);
        beginFrame();
        glass.prepare(m_picture, intrinsics().K, m_target->size(),
                      m_background->imageViewport(m_target->size()));
        glass.draw(torus, m_projection, m_view, place);
        frames[m] = endFrame();
    }
    EXPECT_TRUE(matchesGolden(frames[0], "effects/refraction_screen"));
    EXPECT_TRUE(matchesGolden(frames[1], "effects/refraction_cubemap"));
}
