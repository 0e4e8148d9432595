// Framebuffer: an off-screen render target (colour texture and/or depth),
// optionally multisampled, with read-back into a cv::Mat. Move-only.
//
// Headless rendering, file output and tests draw into one of these; a window
// gets the result by blitTo(nullptr, ...). Depth can be a renderbuffer (just
// for depth testing) or a texture that shaders sample later (shadow maps).
// A colour-less framebuffer with a depth texture is a shadow pass target.
//
// Read-back returns images in OpenCV's orientation (row 0 at the top) and
// channel order (BGR/BGRA).
//
//   te::Framebuffer fb({.size = {1280, 720}});
//   fb.bind();                       // also sets the viewport to the whole target
//   ...draw...
//   cv::Mat bgr; fb.read(bgr);       // CV_8UC3, top row first
#pragma once

#include <memory>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <thirdeye/render/GlState.hpp>
#include <thirdeye/render/Texture.hpp>

namespace te {

/// A framebuffer's depth: none, a renderbuffer, or a texture to sample (shadow maps).
enum class DepthAttachment { None, Renderbuffer, Texture };

/// What a Framebuffer is made of.
struct FramebufferOptions {
    cv::Size size{1280, 720}; ///< pixels
    /// Colour attachment format; nullopt for a depth-only target.
    std::optional<TextureFormat> color = TextureFormat::RGBA8;
    DepthAttachment depth = DepthAttachment::Renderbuffer; ///< see DepthAttachment
    TextureFormat depthFormat = TextureFormat::Depth24;    ///< Depth24 or Depth32F
    /// MSAA samples (0 = none). A multisampled target keeps renderbuffers and
    /// resolves into textures when read, blitted or sampled (resolve()).
    int samples = 0;
    /// Options of the colour / depth textures (filtering, depth compare).
    TextureOptions textureOptions{};
};

/// An off-screen render target, RAII (see the top of this file).
class Framebuffer {
public:
    /// Creates it; throws te::Error when GL reports it incomplete.
    explicit Framebuffer(const FramebufferOptions& options);
    ~Framebuffer();
    ///@{
    /// Takes over `other`'s GL objects (`other` is left empty).
    Framebuffer(Framebuffer&& other) noexcept;
    Framebuffer& operator=(Framebuffer&& other) noexcept;
    ///@}
    Framebuffer(const Framebuffer&) = delete;
    Framebuffer& operator=(const Framebuffer&) = delete;

    /// Makes this the draw and read target and sets the viewport to all of it.
    void bind() const;
    /// Binds the window's framebuffer (or nothing, headless).
    static void bindDefault();

    cv::Size size() const { return m_options.size; }  ///< pixels
    int samples() const { return m_options.samples; } ///< MSAA samples, 0: none
    /// The colour texture (resolved first for MSAA targets: call resolve()).
    const Texture& colorTexture() const;
    /// The depth texture (DepthAttachment::Texture only).
    const Texture& depthTexture() const;

    /// MSAA only: copies the samples into the single-sample textures.
    void resolve() const;

    /// Reads the colour attachment into `out`: CV_8UC3 BGR (channels = 3) or
    /// CV_8UC4 BGRA (channels = 4), top row first. Reuses `out`'s buffer.
    void read(cv::Mat& out, int channels = 3) const;
    /// Reads the window's back buffer (the default framebuffer, `size`
    /// pixels) the same way: a screenshot of what the next swap shows.
    static void readDefault(cv::Mat& out, cv::Size size);
    /// Reads the depth attachment as CV_32F in [0, 1], top row first.
    void readDepth(cv::Mat& out) const;

    /// Copies `src` of this target to `dst` of `target` (nullptr: the
    /// default framebuffer). Scaling uses linear filtering when `linear`.
    void blitTo(const Framebuffer* target, const Viewport& src, const Viewport& dst,
                bool linear = true) const;

    unsigned id() const { return m_fbo; } ///< the GL framebuffer name

private:
    void create();
    void reset();

    FramebufferOptions m_options;
    unsigned m_fbo = 0;
    unsigned m_colorRb = 0, m_depthRb = 0; ///< renderbuffers (MSAA colour, depth)
    Texture m_color, m_depth;
    std::unique_ptr<Framebuffer> m_resolved; ///< MSAA: single-sample copy
    mutable cv::Mat m_readBuffer;            ///< RGBA rows as GL returns them
};

} // namespace te
