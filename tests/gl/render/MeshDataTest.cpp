#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/render/MeshData.hpp>

using namespace te;

namespace {

// Sum over triangles of the signed volume of (origin, a, b, c): positive when
// every triangle winds counter-clockwise seen from outside a closed mesh.
double signedVolume(const MeshData& m) {
    double v = 0;
    for (std::size_t i = 0; i < m.indices.size(); i += 3) {
        const glm::vec3 a = m.positions[m.indices[i]], b = m.positions[m.indices[i + 1]],
                        c = m.positions[m.indices[i + 2]];
        v += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    return v;
}

void expectWellFormed(const MeshData& m) {
    ASSERT_EQ(m.normals.size(), m.positions.size());
    ASSERT_EQ(m.indices.size() % 3, 0u);
    for (auto i : m.indices)
        ASSERT_LT(i, m.positions.size());
    for (const auto& n : m.normals)
        EXPECT_NEAR(glm::length(n), 1.0f, 1e-4f);
}

} // namespace

TEST(MeshData, ProceduralShapesAreClosedOutwardFacingAndSized) {
    const MeshData cube = MeshData::cube(2.0f);
    expectWellFormed(cube);
    EXPECT_EQ(cube.triangleCount(), 12u);
    EXPECT_NEAR(signedVolume(cube), 8.0, 1e-4);
    EXPECT_EQ(cube.bounds().size(), glm::vec3(2.0f));

    const MeshData sphere = MeshData::sphere(1.0f, 64, 32);
    expectWellFormed(sphere);
    EXPECT_NEAR(signedVolume(sphere), 4.0 / 3.0 * 3.14159265, 0.05);

    const MeshData torus = MeshData::torus(1.0f, 0.25f, 64, 32);
    expectWellFormed(torus);
    // 2 pi^2 R r^2
    EXPECT_NEAR(signedVolume(torus), 2 * 3.14159265 * 3.14159265 * 1.0 * 0.0625, 0.01);
    EXPECT_NEAR(torus.bounds().size().z, 0.5f, 1e-5f);

    const MeshData plane = MeshData::plane(2.0f, 1.0f, 4);
    expectWellFormed(plane);
    EXPECT_EQ(plane.triangleCount(), 32u);
    EXPECT_EQ(plane.normals[0], glm::vec3(0, 0, 1));
    EXPECT_EQ(plane.bounds().size(), glm::vec3(2.0f, 1.0f, 0.0f));
    EXPECT_THROW(MeshData::shape("teapot"), Error);
}

TEST(MeshData, ComputedNormalsMatchTheAnalyticOnes) {
    MeshData sphere = MeshData::sphere(1.0f, 48, 24);
    const auto analytic = sphere.normals;
    sphere.computeNormals();
    // Interior vertices only: the seam and the poles are split vertices.
    double worst = 1.0;
    for (std::size_t i = 0; i < analytic.size(); ++i) {
        const auto& p = sphere.positions[i];
        if (std::abs(p.z) > 0.95f || std::abs(p.y) < 1e-6f)
            continue;
        worst = std::min(worst, static_cast<double>(glm::dot(analytic[i], sphere.normals[i])));
    }
    EXPECT_GT(worst, 0.995);
}

TEST(MeshData, TransformMovesPositionsAndKeepsNormalsUnit) {
    MeshData cube = MeshData::cube(1.0f);
    cube.transform(glm::scale(glm::translate(glm::mat4(1), {0, 0, 1}), {2, 1, 1}));
    EXPECT_NEAR(cube.bounds().center().z, 1.0f, 1e-6f);
    EXPECT_NEAR(cube.bounds().size().x, 2.0f, 1e-6f);
    for (const auto& n : cube.normals)
        EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
    // A mirror keeps the mesh outward facing.
    cube.transform(glm::scale(glm::mat4(1), {-1, 1, 1}));
    EXPECT_GT(signedVolume(cube), 0);
}
