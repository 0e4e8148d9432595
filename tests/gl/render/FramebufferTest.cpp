#include "GlTest.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gmock/gmock.h>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/render/Framebuffer.hpp>
#include <thirdeye/render/GlState.hpp>
#include <thirdeye/render/Mesh.hpp>
#include <thirdeye/render/Shader.hpp>

using namespace te;

namespace {
class FramebufferTest : public test::GlTest {};
} // namespace

TEST_F(FramebufferTest, ClearAndReadBackInOpenCvChannelOrder) {
    Framebuffer fb({.size = {64, 32}});
    fb.bind();
    gl::clear({1.0f, 0.5f, 0.0f, 1.0f}); // orange: r = 255, g = 128, b = 0
    cv::Mat bgr, bgra;
    fb.read(bgr);
    fb.read(bgra, 4);
    ASSERT_EQ(bgr.type(), CV_8UC3);
    ASSERT_EQ(bgr.size(), cv::Size(64, 32));
    EXPECT_EQ(bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 128, 255));
    EXPECT_EQ(bgra.at<cv::Vec4b>(31, 63), cv::Vec4b(0, 128, 255, 255));
}

TEST_F(FramebufferTest, DepthOnlyTargetWithADepthTextureForShadowPasses) {
    // What a shadow pass needs: no colour, depth in a sampleable texture.
    Framebuffer shadow({.size = {128, 128},
                        .color = std::nullopt,
                        .depth = DepthAttachment::Texture,
                        .depthFormat = TextureFormat::Depth24,
                        .textureOptions = {.depthCompare = true}});
    shadow.bind();
    gl::setDepthTest(true);
    gl::clearDepth();
    Shader s = Shader::load("model.vert", "model.frag");
    s.use();
    // A plane facing the camera at z = -2 under an orthographic projection
    // from near 1 to far 3: its depth is exactly 0.5.
    s.set("uProjection", glm::ortho(-1.f, 1.f, -1.f, 1.f, 1.f, 3.f));
    s.set("uView", glm::mat4(1));
    s.set("uModel", glm::translate(glm::mat4(1), {0, 0, -2}));
    Mesh(MeshData::plane(4, 4)).draw();
    cv::Mat depth;
    shadow.readDepth(depth);
    EXPECT_NEAR(depth.at<float>(64, 64), 0.5f, 1e-3);
    EXPECT_FALSE(shadow.depthTexture().empty());
    EXPECT_TRUE(isDepthFormat(shadow.depthTexture().format()));
    gl::setDepthTest(false);
}

TEST_F(FramebufferTest, CubeMapsAndFloatTexturesCanBeCreated) {
    Texture cube = Texture::cube(64, TextureFormat::RGBA8);
    EXPECT_TRUE(cube.isCube());
    cv::Mat face(64, 64, CV_8UC4, cv::Scalar(1, 2, 3, 4));
    for (int f = 0; f < 6; ++f)
        cube.upload(face, static_cast<CubeFace>(f));
    Texture hdr({32, 32}, TextureFormat::RGBA16F);
    Framebuffer fb({.size = {32, 32}, .color = TextureFormat::RGBA16F});
    EXPECT_NO_THROW(gl::checkError("cube and float textures"));
}

TEST_F(FramebufferTest, AnEmptySizeIsAnError) {
    try {
        Framebuffer fb({.size = {0, 10}});
        FAIL();
    } catch (const Error& e) {
        EXPECT_THAT(e.what(), ::testing::HasSubstr("framebuffer: size 0x10 is empty"));
    }
}
