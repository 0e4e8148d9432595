#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>
#include <thirdeye/effects/EnvironmentFaces.hpp>
#include <thirdeye/effects/SphericalHarmonics.hpp>

using namespace te;

namespace {

constexpr float kPi = 3.14159265f;

// Six float faces of radiance f(direction) (grey).
template <class F>
std::array<cv::Mat, 6> facesOf(int n, F f) {
    std::array<cv::Mat, 6> faces;
    for (int face = 0; face < 6; ++face) {
        faces[static_cast<std::size_t>(face)].create(n, n, CV_32FC3);
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const float v = f(EnvironmentFaces::texelDirection(face, i, j, n));
                faces[static_cast<std::size_t>(face)].at<cv::Vec3f>(j, i) = cv::Vec3f(v, v, v);
            }
    }
    return faces;
}

} // namespace

TEST(SphericalHarmonics, AUniformEnvironmentHasOnlyTheConstantTerm) {
    const Sh9 sh = projectCube(facesOf(16, [](const glm::vec3&) { return 0.5f; }));
    EXPECT_NEAR(sh.c[0].r, 0.5f * 0.282095f * 4 * kPi, 1e-3f);
    for (std::size_t k = 1; k < 9; ++k)
        EXPECT_NEAR(sh.c[k].g, 0.0f, 1e-4f) << k;
    // A diffuse surface under uniform radiance L receives pi L from any side.
    for (const glm::vec3 n : {glm::vec3(0, 0, 1), glm::vec3(1, 0, 0), glm::vec3(0, -1, 0)})
        EXPECT_NEAR(irradiance(sh, n).b, kPi * 0.5f, 2e-3f);
    EXPECT_NEAR(directionality(sh), 0.0f, 1e-3f);
}

TEST(SphericalHarmonics, ReconstructsALowOrderFunction) {
    // 1 + x + z^2 lies in the span of bands 0..2.
    const Sh9 sh = projectCube(facesOf(24, [](const glm::vec3& d) { return 1 + d.x + d.z * d.z; }));
    for (const glm::vec3 d : {glm::vec3(1, 0, 0), glm::vec3(0, 0, -1),
                              glm::normalize(glm::vec3(1, 1, 1)), glm::vec3(0, 1, 0)})
        EXPECT_NEAR(evaluate(sh, d).r, 1 + d.x + d.z * d.z, 2e-3f);
}

TEST(SphericalHarmonics, DominantDirectionPointsAtTheLight) {
    for (const glm::vec3 l : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, -1),
                              glm::normalize(glm::vec3(-1, 0.5f, 0.3f))}) {
        const Sh9 sh = projectCube(facesOf(16, [&](const glm::vec3& d) {
            return 0.1f + 5.0f * std::pow(std::max(0.0f, glm::dot(d, l)), 32.0f);
        }));
        const glm::vec3 e = dominantDirection(sh);
        EXPECT_GT(glm::dot(e, l), 0.999f);
        EXPECT_GT(directionality(sh), 0.3f);
        // Lit from l: a surface facing it receives more than one facing away.
        EXPECT_GT(irradiance(sh, l).r, 2 * irradiance(sh, -l).r);
    }
}
