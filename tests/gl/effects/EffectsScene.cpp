#include "EffectsScene.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <limits>

namespace te::test {

void EffectsScene::SetUp() {
    GlTest::SetUp();
    if (HasFatalFailure())
        return;
    const cv::Size size(kWidth, kHeight);
    CameraModel cam(intrinsics(size));
    m_projection = cam.projectionMatrix(0.01, 10.0);
    m_eye = glm::vec3(0.02f, -0.17f, 0.14f);
    m_view = glm::lookAt(m_eye, glm::vec3(0.0f, 0.0f, 0.015f), glm::vec3(0, 0, 1));
    m_picture = picture(size);
    m_background = std::make_unique<Background>();
    m_background->upload(m_picture, PixelFormat::BGR);
    m_target = std::make_unique<Framebuffer>(FramebufferOptions{.size = size});
}

cv::Mat EffectsScene::picture(cv::Size size) {
    cv::Mat img(size, CV_8UC3);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
            const double a = std::sin(x / 9.0 + 0.4 * std::sin(y / 17.0));
            const double b = std::sin(y / 11.0 - x / 31.0);
            img.at<cv::Vec3b>(y, x) =
                cv::Vec3b(cv::saturate_cast<uchar>(70 + 30 * a + 0.2 * x),
                          cv::saturate_cast<uchar>(120 + 35 * b + 0.3 * y),
                          cv::saturate_cast<uchar>(170 + 40 * a * b - 0.2 * y));
        }
    return img;
}

CameraIntrinsics EffectsScene::intrinsics(cv::Size size) {
    CameraIntrinsics k;
    k.K = cv::Matx33d(170, 0, 0.5 * size.width - 0.5, 0, 170, 0.5 * size.height - 0.5, 0, 0, 1);
    k.imageSize = size;
    return k;
}

void EffectsScene::beginFrame() {
    m_target->bind();
    gl::clear({0, 0, 0, 1});
    m_background->draw(m_target->size());
    gl::setDepthTest(true);
    gl::setDepthWrite(true);
    gl::setBlend(gl::Blend::None);
}

cv::Mat EffectsScene::endFrame() {
    gl::setDepthTest(false);
    cv::Mat out;
    m_target->read(out);
    return out;
}

Ray EffectsScene::pixelRay(double u, double v) const {
    const auto K = intrinsics().K;
    const double x = (u - K(0, 2)) / K(0, 0), y = (v - K(1, 2)) / K(1, 1);
    const glm::vec3 dirCamera(static_cast<float>(x), static_cast<float>(-y), -1.0f);
    const glm::mat3 toWorld = glm::transpose(glm::mat3(m_view));
    return {m_eye, glm::normalize(toWorld * dirCamera)};
}

cv::Point2d EffectsScene::project(const glm::vec3& p) const {
    const glm::vec4 c = m_view * glm::vec4(p, 1.0f);
    const auto K = intrinsics().K;
    return {K(0, 0) * c.x / -c.z + K(0, 2), K(1, 1) * -c.y / -c.z + K(1, 2)};
}

std::optional<float> hitBox(const Ray& r, const glm::vec3& lo, const glm::vec3& hi) {
    float t0 = 1e-6f, t1 = std::numeric_limits<float>::max();
    for (int a = 0; a < 3; ++a) {
        const float d = r.direction[a], o = r.origin[a];
        if (std::abs(d) < 1e-12f) {
            if (o < lo[a] || o > hi[a])
                return std::nullopt;
            continue;
        }
        float ta = (lo[a] - o) / d, tb = (hi[a] - o) / d;
        if (ta > tb)
            std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1)
            return std::nullopt;
    }
    return t0;
}

std::optional<glm::vec3> hitPlane(const Ray& r, float h) {
    if (std::abs(r.direction.z) < 1e-9f)
        return std::nullopt;
    const float t = (h - r.origin.z) / r.direction.z;
    if (t <= 0)
        return std::nullopt;
    return r.origin + t * r.direction;
}

cv::Mat differs(const cv::Mat& a, const cv::Mat& b) {
    cv::Mat d;
    cv::absdiff(a, b, d);
    cv::Mat g;
    cv::transform(d, g, cv::Matx13f(1, 1, 1));
    return g > 0;
}

} // namespace te::test
