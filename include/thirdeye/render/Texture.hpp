// Texture: a GL texture (2D or cube map) owning its GL name; move-only.
//
// Created empty with a size and format (render targets, shadow maps, cube
// maps) or from a cv::Mat (images, camera frames). OpenCV's channel order is
// BGR: 3- and 4-channel Mats are uploaded byte for byte and the texture's
// swizzle puts red back in .r, so no pixel is converted on the CPU; a
// 1-channel 8-bit image reads as grey (r = g = b). Swizzles apply to
// sampling only, not to framebuffer blits. WebGL2 has no texture swizzle:
// there SwapRB reorders the bytes on upload and fromMat() stores a grey
// image as RGB, so shaders read the same values on both.
//
// 3-channel data goes into a 3-channel (RGB8) texture: uploading it into a
// 4-channel texture makes the driver expand every pixel (≈ 2 ms at 1080p on
// llvmpipe, see bench/render).
//
//   te::Texture tex = te::Texture::fromMat(cv::imread("a.png"));
//   tex.bind(0);                      // sampler unit 0
//   tex.upload(nextFrame);            // same size and type: no reallocation
#pragma once

#include <array>
#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <thirdeye/core/EnumNames.hpp>

namespace te {

enum class TextureFormat {
    R8,
    RG8,
    RGB8,
    RGBA8,
    R16F,
    RG16F,
    RGBA16F,
    R32F,
    RG32F,
    RGBA32F,
    Depth16,
    Depth24,
    Depth32F,
};
template <>
struct EnumNames<TextureFormat> {
    static constexpr const char* kind = "texture format";
    static constexpr EnumName<TextureFormat> table[] = {{TextureFormat::R8, "R8"},
                                                        {TextureFormat::RG8, "RG8"},
                                                        {TextureFormat::RGB8, "RGB8"},
                                                        {TextureFormat::RGBA8, "RGBA8"},
                                                        {TextureFormat::R16F, "R16F"},
                                                        {TextureFormat::RG16F, "RG16F"},
                                                        {TextureFormat::RGBA16F, "RGBA16F"},
                                                        {TextureFormat::R32F, "R32F"},
                                                        {TextureFormat::RG32F, "RG32F"},
                                                        {TextureFormat::RGBA32F, "RGBA32F"},
                                                        {TextureFormat::Depth16, "Depth16"},
                                                        {TextureFormat::Depth24, "Depth24"},
                                                        {TextureFormat::Depth32F, "Depth32F"}};
};
bool isDepthFormat(TextureFormat format);
/// The format a Mat of `matType` (CV_8UC1..4, CV_32FC1/2/4) uploads into; throws te::Error
/// otherwise.
TextureFormat textureFormatFor(int matType);

enum class TextureFilter { Nearest, Linear, LinearMipmap };
enum class TextureWrap { ClampToEdge, Repeat, MirroredRepeat };
/// How a texture's channels are read by shaders.
enum class Swizzle {
    Identity, // r g b a as stored
    SwapRB,   // stored BGR(A): .r reads the third byte
    Gray,     // one channel: r = g = b = stored r, a = 1
};

struct TextureOptions {
    TextureFilter filter = TextureFilter::Linear;
    TextureWrap wrap = TextureWrap::ClampToEdge;
    /// For fromMat: true when 3/4-channel Mats are BGR(A) (OpenCV's order).
    bool bgr = true;
    /// Depth textures: compare mode for sampler2DShadow (hardware PCF).
    bool depthCompare = false;
};

enum class CubeFace { PositiveX, NegativeX, PositiveY, NegativeY, PositiveZ, NegativeZ };

class Texture {
public:
    Texture() = default;
    /// An uninitialised 2D texture.
    Texture(cv::Size size, TextureFormat format, const TextureOptions& options = {});
    /// An uninitialised cube map with square faces of `faceSize`.
    static Texture cube(int faceSize, TextureFormat format, const TextureOptions& options = {});
    /// A 2D texture holding `image` (8-bit 1–4 channels or float 1, 2, 4 channels).
    static Texture fromMat(const cv::Mat& image, const TextureOptions& options = {});
    /// Reads an image file with OpenCV; throws te::Error naming the path.
    static Texture fromFile(const std::filesystem::path& file, const TextureOptions& options = {});

    ~Texture();
    Texture(Texture&& other) noexcept;
    Texture& operator=(Texture&& other) noexcept;
    Texture(const Texture&) = delete;
    Texture& operator=(const Texture&) = delete;

    /// Replaces the whole image; `image` must have the texture's size and a
    /// matching channel count (asserted). Non-continuous Mats (ROIs) are fine.
    void upload(const cv::Mat& image);
    /// Same for one face of a cube map.
    void upload(const cv::Mat& image, CubeFace face);
    /// Uploads from the bound GL_PIXEL_UNPACK_BUFFER at `offset` with rows of
    /// `rowPixels` pixels (the streaming path; see TextureStreamer).
    void uploadFromBoundBuffer(std::size_t offset, int rowPixels, int channels, int depth);

    void bind(int unit) const;
    void setFilter(TextureFilter filter);
    void setWrap(TextureWrap wrap);
    void setSwizzle(Swizzle swizzle);
    void generateMipmaps();

    unsigned id() const { return m_id; }
    cv::Size size() const { return m_size; }
    TextureFormat format() const { return m_format; }
    bool isCube() const { return m_cube; }
    bool empty() const { return m_id == 0; }

private:
    void create(bool cube, const TextureOptions& options);
    void reset();

    unsigned m_id = 0;
    cv::Size m_size;
    TextureFormat m_format = TextureFormat::RGBA8;
    bool m_cube = false;
    Swizzle m_swizzle = Swizzle::Identity; // emulated on upload where GL lacks swizzles
};

} // namespace te
