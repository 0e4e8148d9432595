// A small AR scene for the effects' GL tests: a 200x150 target, a camera
// looking down at the marker (world) origin, a background picture drawn by
// te::Background, and analytic ray casts that say where each pixel looks.
#pragma once

#include "GlTest.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <thirdeye/core/CameraModel.hpp>
#include <thirdeye/render/Background.hpp>
#include <thirdeye/render/Framebuffer.hpp>
#include <thirdeye/render/GlState.hpp>

namespace te::test {

struct Ray {
    glm::vec3 origin, direction; // world
};

class EffectsScene : public GlTest {
protected:
    static constexpr int kWidth = 200, kHeight = 150;

    void SetUp() override;

    /// A smooth, structured picture (no hard edges: resampling stays exact enough).
    static cv::Mat picture(cv::Size size);
    /// The camera: fx = fy = 170, centred, no distortion.
    static CameraIntrinsics intrinsics(cv::Size size = {kWidth, kHeight});
    /// Binds the target, clears, draws the background; leaves depth testing on.
    void beginFrame();
    cv::Mat endFrame();

    /// World ray through the centre of pixel (u, v) (OpenCV convention).
    Ray pixelRay(double u, double v) const;
    /// Where world point p lands (OpenCV pixel convention).
    cv::Point2d project(const glm::vec3& p) const;

    glm::mat4 m_projection{1.0f}, m_view{1.0f};
    glm::vec3 m_eye{0.0f};
    cv::Mat m_picture;
    std::unique_ptr<Background> m_background;
    std::unique_ptr<Framebuffer> m_target;
};

/// Entry distance of a ray into an axis-aligned box, if it hits it (t > eps).
std::optional<float> hitBox(const Ray& r, const glm::vec3& lo, const glm::vec3& hi);
/// Where a ray meets the plane z = h, if ahead.
std::optional<glm::vec3> hitPlane(const Ray& r, float h = 0.0f);
/// Pixels where `a` and `b` differ at all (CV_8U mask).
cv::Mat differs(const cv::Mat& a, const cv::Mat& b);

} // namespace te::test
