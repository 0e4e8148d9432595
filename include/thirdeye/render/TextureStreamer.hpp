// TextureStreamer: per-frame texture uploads through pixel buffer objects
// (PBOs), the streaming path for camera frames.
//
// Each upload copies the image into the next buffer of a small ring
// (orphaned, mapped write-only) and lets the driver copy from the buffer into
// the texture, so the CPU does not wait for the GPU to finish with the
// previous frame's data. Whether this beats a plain glTexSubImage2D depends on
// the driver: bench/render measures both (`thirdeye-bench-render`).
//
//   te::TextureStreamer streamer;
//   streamer.upload(texture, frame.pixels);   // instead of texture.upload(...)
#pragma once

#include <cstddef>
#include <thirdeye/render/Texture.hpp>
#include <vector>

namespace te {

/// Texture uploads through a ring of pixel buffer objects, so the copy
/// overlaps the GPU's work (see the top of this file).
class TextureStreamer {
public:
    /// Uses `bufferCount` pixel buffers in turn (created on the first upload).
    explicit TextureStreamer(int bufferCount = 2);
    ~TextureStreamer();
    ///@{
    /// Takes over `other`'s buffers (`other` is left empty).
    TextureStreamer(TextureStreamer&& other) noexcept;
    TextureStreamer& operator=(TextureStreamer&& other) noexcept;
    ///@}
    TextureStreamer(const TextureStreamer&) = delete;
    TextureStreamer& operator=(const TextureStreamer&) = delete;

    /// Uploads `image` (the texture's size and channel count) into `texture`.
    void upload(Texture& texture, const cv::Mat& image);

private:
    void reset();
    std::vector<unsigned> m_buffers;
    std::vector<std::size_t> m_sizes;
    std::size_t m_next = 0;
};

} // namespace te
