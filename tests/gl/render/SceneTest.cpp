#include "GlTest.hpp"
#include "Golden.hpp"

#include <SharedData.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <thirdeye/render/Framebuffer.hpp>
#include <thirdeye/render/GlState.hpp>
#include <thirdeye/render/Mesh.hpp>
#include <thirdeye/render/Model.hpp>
#include <thirdeye/render/Shader.hpp>

using namespace te;

namespace {

class SceneTest : public test::GlTest {
protected:
    void SetUp() override {
        test::GlTest::SetUp();
        if (HasFatalFailure())
            return;
        m_lit = Shader::load("model.vert", "model.frag");
        m_fb = std::make_unique<Framebuffer>(FramebufferOptions{.size = {200, 150}});
    }

    // A camera 1 m in front of the origin looking at it, light from the upper left.
    void begin() {
        m_fb->bind();
        gl::clear({0.1f, 0.1f, 0.15f, 1});
        gl::setDepthTest(true);
        m_lit.use();
        m_lit.set("uProjection", glm::perspective(glm::radians(45.f), 200.f / 150.f, 0.1f, 10.f));
        m_lit.set("uView",
                  glm::lookAt(glm::vec3(0, -0.6f, 1.0f), glm::vec3(0), glm::vec3(0, 0, 1)));
        m_lit.set("uLightDirection", glm::normalize(glm::vec3(-0.5f, 0.7f, 0.5f)));
        m_lit.set("uLightColor", glm::vec3(0.9f));
        m_lit.set("uAmbient", glm::vec3(0.2f));
    }

    cv::Mat end() {
        gl::setDepthTest(false);
        cv::Mat out;
        m_fb->read(out);
        return out;
    }

    Shader m_lit;
    std::unique_ptr<Framebuffer> m_fb;
};

glm::mat4 at(float x, float y, float z, float s = 1.0f) {
    return glm::scale(glm::translate(glm::mat4(1), {x, y, z}), glm::vec3(s));
}

} // namespace

TEST_F(SceneTest, ProceduralShapesLitWithDepthTesting) {
    Model cube(ModelData::fromMesh(MeshData::cube(0.25f), {.diffuse = {0.9f, 0.2f, 0.2f, 1}}));
    Model sphere(ModelData::fromMesh(MeshData::sphere(0.15f), {.diffuse = {0.2f, 0.8f, 0.3f, 1}}));
    Model torus(
        ModelData::fromMesh(MeshData::torus(0.12f, 0.05f), {.diffuse = {0.3f, 0.4f, 0.9f, 1}}));
    Model floor(
        ModelData::fromMesh(MeshData::plane(1.2f, 0.8f), {.diffuse = {0.7f, 0.7f, 0.6f, 1}}));
    begin();
    m_lit.set("uView", glm::lookAt(glm::vec3(0, -0.9f, 0.8f), glm::vec3(0), glm::vec3(0, 0, 1)));
    m_lit.set("uModel", at(0, 0, 0));
    floor.draw(m_lit);
    m_lit.set("uModel", at(-0.35f, 0, 0.125f));
    cube.draw(m_lit);
    m_lit.set("uModel", at(0, 0.1f, 0.15f));
    sphere.draw(m_lit);
    m_lit.set("uModel", at(0.35f, 0, 0.05f));
    torus.draw(m_lit);
    EXPECT_TRUE(test::matchesGolden(end(), "shapes"));
}

TEST_F(SceneTest, NearObjectsHideFarOnes) {
    Model red(ModelData::fromMesh(MeshData::cube(0.2f), {.diffuse = {1, 0, 0, 1}}));
    Model blue(ModelData::fromMesh(MeshData::cube(0.4f), {.diffuse = {0, 0, 1, 1}}));
    begin();
    m_lit.set("uView", glm::lookAt(glm::vec3(0, 0, 1.5f), glm::vec3(0), glm::vec3(0, 1, 0)));
    m_lit.set("uModel", at(0, 0, 0.5f)); // near, drawn first
    red.draw(m_lit);
    m_lit.set("uModel", at(0, 0, 0)); // far and bigger, drawn later
    blue.draw(m_lit);
    const cv::Mat out = end();
    const cv::Vec3b centre = out.at<cv::Vec3b>(75, 100);
    EXPECT_GT(centre[2], 100); // red in the middle ...
    EXPECT_LT(centre[0], 30);
    const cv::Vec3b rim = out.at<cv::Vec3b>(75, 100 + 24);
    EXPECT_GT(rim[0], 100); // ... blue around it
}

TEST_F(SceneTest, InstancedDrawEqualsSeparateDraws) {
    Mesh cube(MeshData::cube(0.08f));
    std::vector<glm::mat4> grid;
    for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i)
            grid.push_back(
                glm::rotate(at(i * 0.2f, j * 0.2f, 0.04f), 0.4f * (i + 2 * j), glm::vec3(0, 0, 1)));
    begin();
    m_lit.set("uModel", glm::mat4(1));
    m_lit.set("uDiffuse", glm::vec4(0.9f, 0.7f, 0.2f, 1));
    m_lit.set("uSpecular", glm::vec3(0.3f));
    m_lit.set("uShininess", 32.0f);
    m_lit.set("uUseTexture", false);
    cube.drawInstanced(grid);
    EXPECT_EQ(cube.instanceCount(), 9u);
    const cv::Mat instanced = end();

    begin();
    m_lit.set("uDiffuse", glm::vec4(0.9f, 0.7f, 0.2f, 1));
    m_lit.set("uSpecular", glm::vec3(0.3f));
    m_lit.set("uShininess", 32.0f);
    m_lit.set("uUseTexture", false);
    for (const auto& m : grid) {
        m_lit.set("uModel", m);
        cube.draw();
    }
    const cv::Mat separate = end();
    const auto d = test::diffImages(instanced, separate);
    EXPECT_LT(d.mean, 0.05);
    EXPECT_LT(d.largeFraction, 0.001);
    EXPECT_TRUE(test::matchesGolden(instanced, "instanced"));
}

TEST_F(SceneTest, TheBunnyFromSharedData) {
    TE_REQUIRE_SHARED(path, "models/bunny.obj");
    const ModelData data = ModelData::load(path);
    Model bunny(data);
    const Bounds b = bunny.bounds();
    // Fit the bunny into 0.5 m, y up in the file -> z up here, on the floor.
    const float s = 0.5f / std::max({b.size().x, b.size().y, b.size().z});
    glm::mat4 fit = glm::rotate(glm::mat4(1), glm::radians(90.f), glm::vec3(1, 0, 0));
    fit = glm::scale(glm::mat4(1), glm::vec3(s)) * fit *
          glm::translate(glm::mat4(1), -glm::vec3(b.center().x, b.min.y, b.center().z));
    begin();
    m_lit.set("uModel", fit);
    bunny.draw(m_lit);
    EXPECT_TRUE(test::matchesGolden(end(), "bunny"));
}
