#include "Gl.hpp"

#include <cassert>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/render/Framebuffer.hpp>
#include <utility>

namespace te {

namespace {

GLenum depthInternal(TextureFormat f) {
    switch (f) {
    case TextureFormat::Depth16:
        return GL_DEPTH_COMPONENT16;
    case TextureFormat::Depth32F:
        return GL_DEPTH_COMPONENT32F;
    default:
        return GL_DEPTH_COMPONENT24;
    }
}

GLenum colorInternal(TextureFormat f) {
    switch (f) {
    case TextureFormat::R8:
        return GL_R8;
    case TextureFormat::RG8:
        return GL_RG8;
    case TextureFormat::RGB8:
        return GL_RGB8;
    case TextureFormat::RGBA16F:
        return GL_RGBA16F;
    case TextureFormat::RGBA32F:
        return GL_RGBA32F;
    default:
        return GL_RGBA8;
    }
}

const char* statusName(GLenum s) {
    switch (s) {
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT:
        return "incomplete attachment";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT:
        return "missing attachment";
    case GL_FRAMEBUFFER_UNSUPPORTED:
        return "unsupported format combination";
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE:
        return "incomplete multisample";
    default:
        return "incomplete";
    }
}

} // namespace

Framebuffer::Framebuffer(const FramebufferOptions& options) : m_options(options) {
    if (options.size.width <= 0 || options.size.height <= 0)
        throw Error("framebuffer: size " + std::to_string(options.size.width) + "x" +
                    std::to_string(options.size.height) + " is empty");
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    if (options.size.width > maxSize || options.size.height > maxSize)
        throw Error("framebuffer: size " + std::to_string(options.size.width) + "x" +
                    std::to_string(options.size.height) + " exceeds this GPU's limit of " +
                    std::to_string(maxSize));
    create();
}

void Framebuffer::create() {
    const cv::Size sz = m_options.size;
    const int samples = m_options.samples;
    glGenFramebuffers(1, &m_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
    if (m_options.color) {
        if (samples > 0) {
            glGenRenderbuffers(1, &m_colorRb);
            glBindRenderbuffer(GL_RENDERBUFFER, m_colorRb);
            glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples,
                                             colorInternal(*m_options.color), sz.width, sz.height);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                      m_colorRb);
        } else {
            m_color = Texture(sz, *m_options.color, m_options.textureOptions);
            glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
            glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                                   m_color.id(), 0);
        }
    } else {
        const GLenum none = GL_NONE;
        glDrawBuffers(1, &none);
        glReadBuffer(GL_NONE);
    }
    if (m_options.depth == DepthAttachment::Renderbuffer ||
        (m_options.depth == DepthAttachment::Texture && samples > 0)) {
        glGenRenderbuffers(1, &m_depthRb);
        glBindRenderbuffer(GL_RENDERBUFFER, m_depthRb);
        if (samples > 0)
            glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples,
                                             depthInternal(m_options.depthFormat), sz.width,
                                             sz.height);
        else
            glRenderbufferStorage(GL_RENDERBUFFER, depthInternal(m_options.depthFormat), sz.width,
                                  sz.height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_depthRb);
    } else if (m_options.depth == DepthAttachment::Texture) {
        m_depth = Texture(sz, m_options.depthFormat, m_options.textureOptions);
        glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, m_depth.id(), 0);
    }
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        reset();
        throw Error(std::string("framebuffer: ") + statusName(status) + " (" +
                    std::to_string(sz.width) + "x" + std::to_string(sz.height) +
                    (samples ? ", " + std::to_string(samples) + " samples" : std::string()) + ")");
    }
    if (samples > 0) {
        FramebufferOptions single = m_options;
        single.samples = 0;
        m_resolved = std::make_unique<Framebuffer>(single);
    }
}

Framebuffer::~Framebuffer() {
    reset();
}

void Framebuffer::reset() {
    if (m_fbo)
        glDeleteFramebuffers(1, &m_fbo);
    if (m_colorRb)
        glDeleteRenderbuffers(1, &m_colorRb);
    if (m_depthRb)
        glDeleteRenderbuffers(1, &m_depthRb);
    m_fbo = m_colorRb = m_depthRb = 0;
    m_color = Texture();
    m_depth = Texture();
    m_resolved.reset();
}

Framebuffer::Framebuffer(Framebuffer&& o) noexcept
    : m_options(o.m_options), m_fbo(std::exchange(o.m_fbo, 0u)),
      m_colorRb(std::exchange(o.m_colorRb, 0u)), m_depthRb(std::exchange(o.m_depthRb, 0u)),
      m_color(std::move(o.m_color)), m_depth(std::move(o.m_depth)),
      m_resolved(std::move(o.m_resolved)), m_readBuffer(std::move(o.m_readBuffer)) {}

Framebuffer& Framebuffer::operator=(Framebuffer&& o) noexcept {
    if (this != &o) {
        reset();
        m_options = o.m_options;
        m_fbo = std::exchange(o.m_fbo, 0u);
        m_colorRb = std::exchange(o.m_colorRb, 0u);
        m_depthRb = std::exchange(o.m_depthRb, 0u);
        m_color = std::move(o.m_color);
        m_depth = std::move(o.m_depth);
        m_resolved = std::move(o.m_resolved);
        m_readBuffer = std::move(o.m_readBuffer);
    }
    return *this;
}

void Framebuffer::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
    glViewport(0, 0, m_options.size.width, m_options.size.height);
}

void Framebuffer::bindDefault() {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

const Texture& Framebuffer::colorTexture() const {
    assert(m_options.color);
    return m_resolved ? m_resolved->colorTexture() : m_color;
}

const Texture& Framebuffer::depthTexture() const {
    assert(m_options.depth == DepthAttachment::Texture);
    return m_resolved ? m_resolved->depthTexture() : m_depth;
}

void Framebuffer::resolve() const {
    if (!m_resolved)
        return;
    const cv::Size s = m_options.size;
    GLbitfield mask = 0;
    if (m_options.color)
        mask |= GL_COLOR_BUFFER_BIT;
    if (m_options.depth == DepthAttachment::Texture)
        mask |= GL_DEPTH_BUFFER_BIT;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m_resolved->m_fbo);
    glBlitFramebuffer(0, 0, s.width, s.height, 0, 0, s.width, s.height, mask, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
}

void Framebuffer::read(cv::Mat& out, int channels) const {
    assert(m_options.color && (channels == 3 || channels == 4));
    if (m_resolved) {
        resolve();
        m_resolved->read(out, channels);
        glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
        return;
    }
    const cv::Size s = m_options.size;
    m_readBuffer.create(s, CV_8UC4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_fbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    // RGBA + UNSIGNED_BYTE is the one read format every GL and GLES accepts.
    glReadPixels(0, 0, s.width, s.height, GL_RGBA, GL_UNSIGNED_BYTE, m_readBuffer.data);
    glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
    // GL rows run bottom-up; flip while converting to OpenCV's channel order.
    cv::flip(m_readBuffer, m_readBuffer, 0);
    cv::cvtColor(m_readBuffer, out, channels == 3 ? cv::COLOR_RGBA2BGR : cv::COLOR_RGBA2BGRA);
}

void Framebuffer::readDefault(cv::Mat& out, cv::Size size) {
    cv::Mat rgba(size, CV_8UC4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glReadPixels(0, 0, size.width, size.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data);
    cv::flip(rgba, rgba, 0);
    cv::cvtColor(rgba, out, cv::COLOR_RGBA2BGR);
}

void Framebuffer::readDepth(cv::Mat& out) const {
    assert(m_options.depth != DepthAttachment::None);
    if (m_resolved) {
        resolve();
        m_resolved->readDepth(out);
        return;
    }
    const cv::Size s = m_options.size;
    out.create(s, CV_32F);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_fbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    // Depth read-back is desktop GL (ES 3.0 lacks it); tests use it on the desktop.
    glReadPixels(0, 0, s.width, s.height, GL_DEPTH_COMPONENT, GL_FLOAT, out.data);
    glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
    cv::flip(out, out, 0);
}

void Framebuffer::blitTo(const Framebuffer* target, const Viewport& src, const Viewport& dst,
                         bool linear) const {
    if (m_resolved && target != m_resolved.get()) {
        resolve();
        m_resolved->blitTo(target, src, dst, linear);
        return;
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target ? target->m_fbo : 0);
    glBlitFramebuffer(src.x, src.y, src.x + src.width, src.y + src.height, dst.x, dst.y,
                      dst.x + dst.width, dst.y + dst.height, GL_COLOR_BUFFER_BIT,
                      linear ? GL_LINEAR : GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, target ? target->m_fbo : 0);
}

} // namespace te
