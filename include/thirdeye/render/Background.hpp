// Background: the camera frame drawn behind the virtual scene (the thesis's
// TextureScreen), with the image's aspect kept — fit (letterbox), crop
// (fill) or stretch — and optionally undistorted with the camera model.
//
// Two ways to draw, chosen per frame by BackgroundOptions::path:
//  - blit: the frame, converted to RGBA and flipped on the CPU (≈ 0.4 ms at
//    1080p, SIMD), is copied into the target with glBlitFramebuffer; at 1:1
//    scale this is a memory copy on llvmpipe (≈ 0.2 ms), where any
//    full-screen fragment shader costs 5–15 ms.
//  - shader: a full-screen triangle samples the frame in a fragment shader —
//    needed for YUV frames (NV21/NV12/I420/YUYV are uploaded as their planes,
//    Y + interleaved UV for NV21/NV12, and converted to RGB in the shader,
//    never on the CPU), for undistortion and for multisampled targets.
//  `auto` takes blit when it can, shader otherwise.
//
// Orientation: image row 0 is the top of the picture; the GL target's y axis
// points up. imageViewport() tells where the image lands, so 3D content drawn
// with the camera's projection in that viewport lines up with the picture.
//
// Ownership: holds its textures and programs; needs a current GL context for
// its whole life.
//
//   te::Background bg({.fit = te::FitMode::Fit});
//   bg.upload(frame.pixels, frame.format);
//   bg.draw(targetSize);                          // into the bound framebuffer
//   te::gl::setViewport(bg.imageViewport(targetSize));   // then draw 3D content
#pragma once

#include <map>
#include <opencv2/core/mat.hpp>
#include <string>
#include <thirdeye/input/Frame.hpp>
#include <thirdeye/render/GlState.hpp>
#include <thirdeye/render/Shader.hpp>
#include <thirdeye/render/Texture.hpp>
#include <thirdeye/render/TextureStreamer.hpp>

namespace te {

enum class FitMode { Fit, Crop, Stretch };
template <>
struct EnumNames<FitMode> {
    static constexpr const char* kind = "fit mode";
    static constexpr EnumName<FitMode> table[] = {
        {FitMode::Fit, "fit"}, {FitMode::Crop, "crop"}, {FitMode::Stretch, "stretch"}};
};
/// "fit", "crop", "stretch" (any case); throws te::Error listing them.
inline FitMode fitModeFromString(const std::string& name) {
    return fromString<FitMode>(name);
}

enum class BackgroundPath { Auto, Blit, Shader };
template <>
struct EnumNames<BackgroundPath> {
    static constexpr const char* kind = "background path";
    static constexpr EnumName<BackgroundPath> table[] = {{BackgroundPath::Auto, "auto"},
                                                         {BackgroundPath::Blit, "blit"},
                                                         {BackgroundPath::Shader, "shader"}};
};
/// "auto", "blit", "shader" (any case); throws te::Error listing them.
inline BackgroundPath backgroundPathFromString(const std::string& name) {
    return fromString<BackgroundPath>(name);
}

/// How the camera image is drawn behind the scene (render.*).
struct BackgroundOptions {
    FitMode fit = FitMode::Fit;                 ///< how the image fills the target
    BackgroundPath path = BackgroundPath::Auto; ///< glBlitFramebuffer, a shader, or chosen
    /// Shader path: bilinear sampling (true) or nearest texel (texelFetch,
    /// cheaper on software renderers, exact at 1:1 scale).
    bool linear = true;
    /// Upload through pixel buffer objects (TextureStreamer) instead of plain
    /// glTexSubImage2D.
    bool streaming = false;
    /// Where the shader path's programs come from (render.shaderdir).
    ShaderLoadOptions shaders{};
};

/// Draws the camera frame behind the virtual content (see the top of this file).
class Background {
public:
    /// Creates the GL objects (needs a current context).
    explicit Background(const BackgroundOptions& options = {});
    ~Background();
    // Not movable: hold it in a std::unique_ptr or std::optional.
    Background(const Background&) = delete;
    Background& operator=(const Background&) = delete;

    /// Takes the next frame: `pixels` in `format` with the Frame storage
    /// layout (YUV: one CV_8UC1 Mat of width x height*3/2; YUYV: CV_8UC2).
    /// Throws te::Error for a Mat that does not fit the format.
    void upload(const cv::Mat& pixels, PixelFormat format);
    void upload(const Frame& frame) {
        upload(frame.pixels, frame.format);
    } ///< upload(pixels, format)
    /// Shows a frame that is already an RGBA texture (GL name `texture`,
    /// `size`, rows bottom-up as the blit path keeps them), with no upload:
    /// the browser camera's picture. The texture must outlive the draw().
    void showTexture(unsigned texture, cv::Size size);

    /// Undistorts while drawing with maps from cv::initUndistortRectifyMap
    /// (CV_32FC1 x and y maps, or one CV_32FC2 map and an empty second),
    /// of the image size. Empty maps switch undistortion off.
    void setUndistortion(const cv::Mat& map1, const cv::Mat& map2 = cv::Mat());
    bool undistorting() const { return !m_map.empty(); } ///< maps are set

    /// Draws the last uploaded frame into the bound framebuffer of
    /// `targetSize` (`targetSamples` > 0 for an MSAA target). Leaves the
    /// viewport at imageViewport(targetSize).
    void draw(cv::Size targetSize, int targetSamples = 0);

    /// Where the image lands in a target of `targetSize` (GL convention).
    Viewport imageViewport(cv::Size targetSize) const;
    /// Where an image of `image` lands in `target` with `mode` (GL convention).
    static Viewport fitRect(cv::Size image, cv::Size target, FitMode mode);

    cv::Size imageSize() const { return m_size; }     ///< of the last upload
    PixelFormat format() const { return m_format; }   ///< of the last upload
    bool empty() const { return m_size.area() == 0; } ///< nothing uploaded yet
    /// The path the last draw took (Blit or Shader).
    BackgroundPath lastPath() const { return m_lastPath; }
    const BackgroundOptions& options() const { return m_options; } ///< as in use
    void setFit(FitMode fit) { m_options.fit = fit; }              ///< from the next draw
    /// Rebuilds shader-path programs whose files changed (render.shaderdir).
    void reloadShaders();

    /// Milliseconds the last upload() spent converting on the CPU and
    /// handing pixels to GL (submission time; use gl::finish() for GPU time).
    struct Timing {
        ///@{
        /// ms converting, ms handing pixels to GL.
        double conversion = 0, upload = 0;
        ///@}
    };
    const Timing& lastTiming() const { return m_timing; } ///< of the last upload()

private:
    bool canBlit(int targetSamples) const;
    void prepareBlit();
    void drawShader(const Viewport& rect);
    Shader& program();
    void uploadTexture(int slot, const cv::Mat& plane, TextureFormat format, Swizzle swizzle);

    BackgroundOptions m_options;
    cv::Size m_size;
    PixelFormat m_format = PixelFormat::BGR;
    cv::Mat m_pixels; ///< the last frame (shared, not copied)
    cv::Mat m_rgba;   ///< CPU conversion buffer
    cv::Mat m_rgbaFlipped;
    Texture m_planes[3]; ///< RGBA or Y, UV (or U), V
    TextureStreamer m_streamers[3]{TextureStreamer(2), TextureStreamer(2), TextureStreamer(2)};
    Texture m_blitTexture;   ///< RGBA, flipped rows
    unsigned m_external = 0; ///< showTexture()'s texture, drawn instead of m_blitTexture
    bool m_blitReady = false;
    bool m_shaderReady = false;
    Texture m_map; ///< RG32F undistortion map
    std::map<std::string, Shader> m_programs;
    unsigned m_vao = 0, m_readFbo = 0;
    BackgroundPath m_lastPath = BackgroundPath::Auto;
    Timing m_timing;
};

} // namespace te
