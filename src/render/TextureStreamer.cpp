#include "Gl.hpp"

#include <cassert>
#include <cstring>
#include <thirdeye/render/TextureStreamer.hpp>
#include <utility>

namespace te {

TextureStreamer::TextureStreamer(int bufferCount) {
    assert(bufferCount >= 1);
    m_buffers.resize(static_cast<std::size_t>(bufferCount));
    m_sizes.assign(m_buffers.size(), 0);
    glGenBuffers(bufferCount, m_buffers.data());
}

TextureStreamer::~TextureStreamer() {
    reset();
}

void TextureStreamer::reset() {
    if (!m_buffers.empty())
        glDeleteBuffers(static_cast<GLsizei>(m_buffers.size()), m_buffers.data());
    m_buffers.clear();
    m_sizes.clear();
}

TextureStreamer::TextureStreamer(TextureStreamer&& o) noexcept
    : m_buffers(std::move(o.m_buffers)), m_sizes(std::move(o.m_sizes)), m_next(o.m_next) {
    o.m_buffers.clear();
}

TextureStreamer& TextureStreamer::operator=(TextureStreamer&& o) noexcept {
    if (this != &o) {
        reset();
        m_buffers = std::move(o.m_buffers);
        m_sizes = std::move(o.m_sizes);
        m_next = o.m_next;
        o.m_buffers.clear();
    }
    return *this;
}

void TextureStreamer::upload(Texture& texture, const cv::Mat& image) {
    assert(image.size() == texture.size());
#if defined(__EMSCRIPTEN__)
    // WebGL has no mapped buffers (emscripten emulates them with a copy) and
    // uploads asynchronously anyway: the plain path is the fast one.
    texture.upload(image);
    return;
#endif
    const std::size_t rowBytes = static_cast<std::size_t>(image.cols) * image.elemSize();
    const std::size_t bytes = rowBytes * static_cast<std::size_t>(image.rows);
    const GLuint buffer = m_buffers[m_next];
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffer);
    // Orphaning (new storage each time) lets the driver keep the old store
    // alive for a pending transfer instead of stalling.
    glBufferData(GL_PIXEL_UNPACK_BUFFER, static_cast<GLsizeiptr>(bytes), nullptr, GL_STREAM_DRAW);
    m_sizes[m_next] = bytes;
    void* dst = glMapBufferRange(GL_PIXEL_UNPACK_BUFFER, 0, static_cast<GLsizeiptr>(bytes),
                                 GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT);
    if (dst) {
        if (image.isContinuous()) {
            std::memcpy(dst, image.data, bytes);
        } else {
            auto* d = static_cast<unsigned char*>(dst);
            for (int y = 0; y < image.rows; ++y)
                std::memcpy(d + rowBytes * y, image.ptr(y), rowBytes);
        }
        glUnmapBuffer(GL_PIXEL_UNPACK_BUFFER);
        texture.uploadFromBoundBuffer(0, image.cols, image.channels(), image.depth());
    }
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    if (!dst)
        texture.upload(image); // mapping failed (out of memory): plain path
    m_next = (m_next + 1) % m_buffers.size();
}

} // namespace te
