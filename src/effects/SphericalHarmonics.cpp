#include <algorithm>
#include <cassert>
#include <cmath>
#include <thirdeye/effects/EnvironmentFaces.hpp>
#include <thirdeye/effects/SphericalHarmonics.hpp>

namespace te {

namespace {

constexpr float kPi = 3.14159265358979f;

float luminance(const glm::vec3& rgb) {
    return 0.2126f * rgb.r + 0.7152f * rgb.g + 0.0722f * rgb.b;
}

// One texel's value as RGB 0..1 from a BGR(A) or grey face.
glm::vec3 texel(const cv::Mat& m, int row, int col) {
    const int ch = m.channels();
    const bool u8 = m.depth() == CV_8U;
    const float scale = u8 ? 1.0f / 255.0f : 1.0f;
    auto at = [&](int c) -> float {
        if (u8)
            return m.ptr<std::uint8_t>(row)[col * ch + c];
        return m.ptr<float>(row)[col * ch + c];
    };
    if (ch == 1) {
        const float g = at(0) * scale;
        return {g, g, g};
    }
    return {at(2) * scale, at(1) * scale, at(0) * scale};
}

} // namespace

std::array<float, 9> shBasis(const glm::vec3& d) {
    const float x = d.x, y = d.y, z = d.z;
    return {0.282095f,
            0.488603f * y,
            0.488603f * z,
            0.488603f * x,
            1.092548f * x * y,
            1.092548f * y * z,
            0.315392f * (3.0f * z * z - 1.0f),
            1.092548f * x * z,
            0.546274f * (x * x - y * y)};
}

Sh9 projectCube(const std::array<cv::Mat, 6>& faces) {
    Sh9 sh;
    const int n = faces[0].rows;
    for (int f = 0; f < 6; ++f) {
        const cv::Mat& m = faces[static_cast<std::size_t>(f)];
        assert(m.rows == n && m.cols == n && (m.depth() == CV_8U || m.depth() == CV_32F));
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const glm::vec3 d = EnvironmentFaces::texelDirection(f, i, j, n);
                const float w = static_cast<float>(EnvironmentFaces::texelSolidAngle(i, j, n));
                const glm::vec3 L = texel(m, j, i) * w;
                const auto b = shBasis(d);
                for (std::size_t k = 0; k < 9; ++k)
                    sh.c[k] += L * b[k];
            }
    }
    return sh;
}

glm::vec3 evaluate(const Sh9& sh, const glm::vec3& d) {
    const auto b = shBasis(d);
    glm::vec3 r(0.0f);
    for (std::size_t k = 0; k < 9; ++k)
        r += sh.c[k] * b[k];
    return r;
}

glm::vec3 irradiance(const Sh9& sh, const glm::vec3& n) {
    // The clamped cosine's SH coefficients per band: pi, 2 pi / 3, pi / 4.
    constexpr float a0 = kPi, a1 = 2.0f * kPi / 3.0f, a2 = kPi / 4.0f;
    const auto b = shBasis(n);
    glm::vec3 e = sh.c[0] * (a0 * b[0]);
    for (std::size_t k = 1; k < 4; ++k)
        e += sh.c[k] * (a1 * b[k]);
    for (std::size_t k = 4; k < 9; ++k)
        e += sh.c[k] * (a2 * b[k]);
    return e;
}

glm::vec3 dominantDirection(const Sh9& sh) {
    const glm::vec3 d(luminance(sh.c[3]), luminance(sh.c[1]), luminance(sh.c[2]));
    const float len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    if (len < 1e-12f)
        return glm::vec3(0.0f);
    return d / len;
}

float directionality(const Sh9& sh) {
    const float l0 = luminance(sh.c[0]);
    if (l0 <= 1e-12f)
        return 0.0f;
    const glm::vec3 d(luminance(sh.c[3]), luminance(sh.c[1]), luminance(sh.c[2]));
    const float len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    // A point light of intensity I: l0 = 0.282095 I, |l1| = 0.488603 I.
    return std::min(1.0f, len / (l0 * (0.488603f / 0.282095f)));
}

} // namespace te
