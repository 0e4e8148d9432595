// ScreenCopy: what the bound framebuffer shows so far (the camera image
// drawn by te::Background, whatever format and undistortion it took),
// copied into a texture that shaders can sample — what screen-space
// refraction looks through. One glBlitFramebuffer (it also resolves an MSAA
// target); about 0.2 ms at 1080p on llvmpipe. The bound framebuffer stays
// bound. Needs a current GL context for its whole life.
//
//   te::ScreenCopy copy;
//   background.draw(size);
//   copy.capture(size);               // copy.texture() now holds the image
#pragma once

#include <memory>
#include <opencv2/core/types.hpp>
#include <thirdeye/render/Framebuffer.hpp>

namespace te {

/// A copy of what has been drawn so far, for effects that look behind an object.
class ScreenCopy {
public:
    ScreenCopy();
    ~ScreenCopy();
    ScreenCopy(const ScreenCopy&) = delete;
    ScreenCopy& operator=(const ScreenCopy&) = delete;

    /// Copies the whole bound draw framebuffer, of `targetSize` pixels.
    void capture(cv::Size targetSize);
    /// RGBA8, the target's size, row 0 at the bottom (GL convention).
    const Texture& texture() const;
    /// The copy's size (0x0 before the first capture()).
    cv::Size size() const { return m_copy ? m_copy->size() : cv::Size(); }

private:
    std::unique_ptr<Framebuffer> m_copy;
};

} // namespace te
