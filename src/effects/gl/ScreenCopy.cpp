#include <cassert>
#include <render/Gl.hpp>
#include <thirdeye/effects/gl/ScreenCopy.hpp>

namespace te {

ScreenCopy::ScreenCopy() = default;
ScreenCopy::~ScreenCopy() = default;

void ScreenCopy::capture(cv::Size size) {
    GLint drawFbo = 0, readFbo = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFbo);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFbo);
    if (!m_copy || m_copy->size() != size) {
        FramebufferOptions fo;
        fo.size = size;
        fo.color = TextureFormat::RGBA8;
        fo.depth = DepthAttachment::None;
        fo.textureOptions.filter = TextureFilter::Linear;
        fo.textureOptions.bgr = false;
        m_copy = std::make_unique<Framebuffer>(fo);
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(drawFbo));
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m_copy->id());
    glBlitFramebuffer(0, 0, size.width, size.height, 0, 0, size.width, size.height,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(drawFbo));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(readFbo));
}

const Texture& ScreenCopy::texture() const {
    assert(m_copy);
    return m_copy->colorTexture();
}

} // namespace te
