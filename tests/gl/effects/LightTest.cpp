#include "EffectsScene.hpp"
#include "Golden.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <opencv2/imgproc.hpp>
#include <thirdeye/effects/LightEstimator.hpp>
#include <thirdeye/effects/gl/LitPass.hpp>
#include <thirdeye/render/Model.hpp>

using namespace te;
using namespace te::test;

namespace {

class LightTest : public EffectsScene {
protected:
    void SetUp() override {
        EffectsScene::SetUp();
        if (HasFatalFailure())
            return;
        m_lit = std::make_unique<LitPass>();
        m_ball = Model(ModelData::fromMesh(MeshData::sphere(0.03f, 48, 24),
                                           {.diffuse = {0.8f, 0.8f, 0.8f, 1}}));
    }

    cv::Mat renderBall(const LightUniforms& light) {
        beginFrame();
        m_lit->begin(m_projection, m_view, glm::normalize(glm::vec3(-0.5f, -0.3f, 1.0f)), light,
                     nullptr);
        m_lit->draw(m_ball, glm::translate(glm::mat4(1.0f), {0, 0, 0.03f}));
        return endFrame();
    }

    static Frame frameOf(const cv::Mat& bgr, double t) {
        Frame f;
        f.pixels = bgr;
        f.size = bgr.size();
        f.mediaTime = t;
        return f;
    }

    std::unique_ptr<LitPass> m_lit;
    Model m_ball;
};

} // namespace

TEST_F(LightTest, ADarkerInputFrameGivesADarkerModel) {
    LightEstimationOptions o;
    o.smoothing = 0;
    LightEstimator est(o);
    est.setCamera(intrinsics().K, {kWidth, kHeight});
    const cv::Mat empty = renderBall(LightUniforms{});
    beginFrame();
    const cv::Mat mask = differs(empty, endFrame()); // where the ball is
    ASSERT_GT(cv::countNonZero(mask), 1000);
    double previous = -1;
    int step = 0;
    for (double gain = 0.15; gain <= 1.5; gain += 0.15, ++step) {
        cv::Mat frame;
        m_picture.convertTo(frame, CV_8UC3, gain);
        const LightEstimate& e = est.update(frameOf(frame, step));
        const cv::Mat out = renderBall(lightUniforms(o, e));
        cv::Mat grey;
        cv::cvtColor(out, grey, cv::COLOR_BGR2GRAY);
        const double brightness = cv::mean(grey, mask)[0];
        EXPECT_GT(brightness, previous + 0.5) << "gain " << gain;
        previous = brightness;
    }
}

TEST_F(LightTest, GoldenBallLitByTheEstimate) {
    // A frame brighter on its left and warm: the ball's ambient follows it
    // (SH), its light takes on the colour (white balance).
    cv::Mat frame(kHeight, kWidth, CV_8UC3);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const double k = 1.0 - static_cast<double>(x) / kWidth;
            frame.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<uchar>(40 + 90 * k),
                                                  cv::saturate_cast<uchar>(50 + 140 * k),
                                                  cv::saturate_cast<uchar>(60 + 190 * k));
        }
    LightEstimationOptions o;
    o.smoothing = 0;
    LightEstimator est(o);
    est.setCamera(intrinsics().K, {kWidth, kHeight});
    const LightEstimate& e = est.update(frameOf(frame, 0));
    EXPECT_LT(e.direction.x, -0.3f);
    EXPECT_LT(e.colorTemperature, 5000);
    const cv::Mat out = renderBall(lightUniforms(o, e));
    // The ball's left (towards the bright side) is brighter than its right.
    const cv::Point2d c = project({0, 0, 0.03f});
    const int r = static_cast<int>(0.6 * 170 * 0.03 / glm::length(m_eye - glm::vec3(0, 0, 0.03f)));
    auto lum = [&](int dx) {
        const cv::Vec3b p = out.at<cv::Vec3b>(static_cast<int>(c.y), static_cast<int>(c.x) + dx);
        return p[0] + p[1] + p[2];
    };
    EXPECT_GT(lum(-r), lum(r));
    EXPECT_TRUE(matchesGolden(out, "effects/light"));
}
