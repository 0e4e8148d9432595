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

namespace {

// A full-target quad (MeshData::plane(2, 2) spans clip space) and its
// texture coordinate.
constexpr const char* kQuadVert = R"(
layout(location = 0) in vec3 aPosition;
out vec2 vUv;
void main() {
    vUv = aPosition.xy * 0.5 + 0.5;
    gl_Position = vec4(aPosition.xy, 0.0, 1.0);
}
)";

} // namespace

TEST_F(FramebufferTest, EachCubeFaceReadsBackWhatWasUploadedToIt) {
    Texture cube = Texture::cube(16, TextureFormat::RGBA8);
    ASSERT_TRUE(cube.isCube());
    cube.setSwizzle(Swizzle::SwapRB); // BGRA faces, as OpenCV makes them
    std::vector<cv::Vec4b> colours;
    for (int f = 0; f < 6; ++f) {
        colours.emplace_back(static_cast<uchar>(10 + 40 * f), static_cast<uchar>(200 - 30 * f),
                             static_cast<uchar>(f % 2 ? 250 : 5), 255);
        cube.upload(cv::Mat(16, 16, CV_8UC4, cv::Scalar(colours.back())), static_cast<CubeFace>(f));
    }
    Shader s = Shader::fromSource("cube-read", kQuadVert, R"(
uniform samplerCube uCube;
uniform vec3 uDirection;
in vec2 vUv;
out vec4 fragColor;
void main() { fragColor = texture(uCube, uDirection); }
)");
    // The centre direction of each face, in CubeFace order (+x, -x, +y, -y, +z, -z).
    const glm::vec3 directions[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                     {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    Framebuffer fb({.size = {4, 4}});
    Mesh quad(MeshData::plane(2, 2));
    for (int f = 0; f < 6; ++f) {
        fb.bind();
        gl::clear({0, 0, 0, 0});
        s.use();
        cube.bind(0);
        s.set("uCube", 0);
        s.set("uDirection", directions[f]);
        quad.draw();
        cv::Mat out;
        fb.read(out, 4);
        EXPECT_EQ(out.at<cv::Vec4b>(2, 2), colours[static_cast<std::size_t>(f)]) << "face " << f;
    }
    EXPECT_NO_THROW(gl::checkError("cube map read-back"));
}

TEST_F(FramebufferTest, AFloatTargetKeepsValuesBeyondZeroToOne) {
    // Render 2.5, -1.0 and 0.1 into an RGBA16F target, then map them into
    // 0..1 when sampling it into an 8-bit target: an 8-bit store would have
    // clamped them to 1 and 0 first.
    Framebuffer hdr({.size = {8, 8}, .color = TextureFormat::RGBA16F});
    ASSERT_EQ(hdr.colorTexture().format(), TextureFormat::RGBA16F);
    Mesh quad(MeshData::plane(2, 2));
    Shader write = Shader::fromSource("float-write", kQuadVert, R"(
in vec2 vUv;
out vec4 fragColor;
void main() { fragColor = vec4(2.5, -1.0, 0.1, 1.0); }
)");
    hdr.bind();
    gl::clear({0, 0, 0, 0});
    write.use();
    quad.draw();

    Shader map = Shader::fromSource("float-map", kQuadVert, R"(
uniform sampler2D uHdr;
in vec2 vUv;
out vec4 fragColor;
void main() { fragColor = vec4(texture(uHdr, vUv).rgb * 0.25 + 0.25, 1.0); }
)");
    Framebuffer ldr({.size = {8, 8}});
    ldr.bind();
    gl::clear({0, 0, 0, 0});
    map.use();
    hdr.colorTexture().bind(0);
    map.set("uHdr", 0);
    quad.draw();
    cv::Mat out;
    ldr.read(out);
    // r: 2.5 * 0.25 + 0.25 = 0.875, g: -1 -> 0, b: 0.1 -> 0.275 (BGR order).
    const cv::Vec3b px = out.at<cv::Vec3b>(4, 4);
    EXPECT_NEAR(px[2], 0.875 * 255, 1.5);
    EXPECT_NEAR(px[1], 0.0, 1.5);
    EXPECT_NEAR(px[0], 0.275 * 255, 1.5);
    EXPECT_NO_THROW(gl::checkError("float target read-back"));
}

TEST_F(FramebufferTest, AnEmptySizeIsAnError) {
    try {
        Framebuffer fb({.size = {0, 10}});
        FAIL();
    } catch (const Error& e) {
        EXPECT_THAT(e.what(), ::testing::HasSubstr("framebuffer: size 0x10 is empty"));
    }
}
