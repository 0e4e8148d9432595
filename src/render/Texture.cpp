#include "Gl.hpp"

#include <cassert>
#include <opencv2/imgcodecs.hpp>
#if defined(__EMSCRIPTEN__)
#include <opencv2/imgproc.hpp>
#endif
#include <thirdeye/core/Error.hpp>
#include <thirdeye/render/Texture.hpp>
#include <utility>

namespace te {

namespace {

struct FormatInfo {
    GLenum internal, format, type;
    int channels;
};

FormatInfo info(TextureFormat f) {
    switch (f) {
    case TextureFormat::R8:
        return {GL_R8, GL_RED, GL_UNSIGNED_BYTE, 1};
    case TextureFormat::RG8:
        return {GL_RG8, GL_RG, GL_UNSIGNED_BYTE, 2};
    case TextureFormat::RGB8:
        return {GL_RGB8, GL_RGB, GL_UNSIGNED_BYTE, 3};
    case TextureFormat::RGBA8:
        return {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, 4};
    case TextureFormat::R16F:
        return {GL_R16F, GL_RED, GL_FLOAT, 1};
    case TextureFormat::RG16F:
        return {GL_RG16F, GL_RG, GL_FLOAT, 2};
    case TextureFormat::RGBA16F:
        return {GL_RGBA16F, GL_RGBA, GL_FLOAT, 4};
    case TextureFormat::R32F:
        return {GL_R32F, GL_RED, GL_FLOAT, 1};
    case TextureFormat::RG32F:
        return {GL_RG32F, GL_RG, GL_FLOAT, 2};
    case TextureFormat::RGBA32F:
        return {GL_RGBA32F, GL_RGBA, GL_FLOAT, 4};
    case TextureFormat::Depth16:
        return {GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, 1};
    case TextureFormat::Depth24:
        return {GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, 1};
    case TextureFormat::Depth32F:
        return {GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT, 1};
    }
    return {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, 4};
}

GLenum pixelFormat(int channels) {
    switch (channels) {
    case 1:
        return GL_RED;
    case 2:
        return GL_RG;
    case 3:
        return GL_RGB;
    default:
        return GL_RGBA;
    }
}

GLenum faceTarget(CubeFace f) {
    return GL_TEXTURE_CUBE_MAP_POSITIVE_X + static_cast<GLenum>(f);
}

// Sets unpack state for `image` and returns the pointer to its first byte.
const void* prepareUnpack(const cv::Mat& image) {
    const std::size_t elem = image.elemSize();
    assert(image.step[0] % elem == 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, static_cast<GLint>(image.step[0] / elem));
    return image.data;
}

#if defined(__EMSCRIPTEN__)
// WebGL2 has no GL_TEXTURE_SWIZZLE_*: a BGR(A) image is reordered on the CPU
// instead (into `scratch`), so the texture holds RGB(A).
const cv::Mat& emulateSwizzle(const cv::Mat& image, Swizzle swizzle, cv::Mat& scratch) {
    if (swizzle != Swizzle::SwapRB || image.depth() != CV_8U || image.channels() < 3)
        return image;
    cv::cvtColor(image, scratch, image.channels() == 3 ? cv::COLOR_BGR2RGB : cv::COLOR_BGRA2RGBA);
    return scratch;
}
#endif

void applyFilter(GLenum target, TextureFilter filter) {
    const GLint mag = filter == TextureFilter::Nearest ? GL_NEAREST : GL_LINEAR;
    const GLint min = filter == TextureFilter::Nearest  ? GL_NEAREST
                      : filter == TextureFilter::Linear ? GL_LINEAR
                                                        : GL_LINEAR_MIPMAP_LINEAR;
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, min);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, mag);
}

void applyWrap(GLenum target, TextureWrap wrap) {
    const GLint w = wrap == TextureWrap::Repeat           ? GL_REPEAT
                    : wrap == TextureWrap::MirroredRepeat ? GL_MIRRORED_REPEAT
                                                          : GL_CLAMP_TO_EDGE;
    glTexParameteri(target, GL_TEXTURE_WRAP_S, w);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, w);
    if (target == GL_TEXTURE_CUBE_MAP)
        glTexParameteri(target, GL_TEXTURE_WRAP_R, w);
}

} // namespace

bool isDepthFormat(TextureFormat f) {
    return f == TextureFormat::Depth16 || f == TextureFormat::Depth24 ||
           f == TextureFormat::Depth32F;
}

TextureFormat textureFormatFor(int matType) {
    switch (matType) {
    case CV_8UC1:
        return TextureFormat::R8;
    case CV_8UC2:
        return TextureFormat::RG8;
    case CV_8UC3:
        return TextureFormat::RGB8;
    case CV_8UC4:
        return TextureFormat::RGBA8;
    case CV_32FC1:
        return TextureFormat::R32F;
    case CV_32FC2:
        return TextureFormat::RG32F;
    case CV_32FC4:
        return TextureFormat::RGBA32F;
    default:
        throw Error("texture: unsupported image type " + cv::typeToString(matType) +
                    "; use 8-bit 1-4 channels or 32-bit float 1, 2 or 4 channels");
    }
}

Texture::Texture(cv::Size size, TextureFormat format, const TextureOptions& options)
    : m_size(size), m_format(format) {
    create(false, options);
}

Texture Texture::cube(int faceSize, TextureFormat format, const TextureOptions& options) {
    Texture t;
    t.m_size = {faceSize, faceSize};
    t.m_format = format;
    t.create(true, options);
    return t;
}

void Texture::create(bool cube, const TextureOptions& options) {
    m_cube = cube;
    const GLenum target = cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D;
    const FormatInfo fi = info(m_format);
    glGenTextures(1, &m_id);
    glBindTexture(target, m_id);
    // Immutable storage (glTexStorage2D) is in GL 4.2 / ES 3.0 only, so
    // allocate each level with glTexImage2D and a null pointer.
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    if (cube) {
        for (int f = 0; f < 6; ++f)
            glTexImage2D(faceTarget(static_cast<CubeFace>(f)), 0, static_cast<GLint>(fi.internal),
                         m_size.width, m_size.height, 0, fi.format, fi.type, nullptr);
    } else {
        glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(fi.internal), m_size.width, m_size.height,
                     0, fi.format, fi.type, nullptr);
    }
    // Float and depth textures are not filterable everywhere (ES 3.0: 32F).
    const bool nearestOnly = m_format == TextureFormat::R32F || m_format == TextureFormat::RG32F ||
                             m_format == TextureFormat::RGBA32F ||
                             (isDepthFormat(m_format) && !options.depthCompare);
    applyFilter(target, nearestOnly ? TextureFilter::Nearest : options.filter);
    applyWrap(target, options.wrap);
    if (isDepthFormat(m_format) && options.depthCompare) {
        glTexParameteri(target, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
        glTexParameteri(target, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    }
    if (options.filter != TextureFilter::LinearMipmap) {
        glTexParameteri(target, GL_TEXTURE_BASE_LEVEL, 0);
        glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, 0);
    }
}

Texture Texture::fromMat(const cv::Mat& image, const TextureOptions& options) {
    if (image.empty())
        throw Error("texture: the image is empty");
#if defined(__EMSCRIPTEN__)
    if (image.type() == CV_8UC1) { // no Gray swizzle in WebGL2: store it as RGB
        cv::Mat rgb;
        cv::cvtColor(image, rgb, cv::COLOR_GRAY2RGB);
        TextureOptions o = options;
        o.bgr = false;
        return fromMat(rgb, o);
    }
#endif
    Texture t(image.size(), textureFormatFor(image.type()), options);
    if (image.depth() == CV_8U) {
        if (image.channels() == 1)
            t.setSwizzle(Swizzle::Gray);
        else if (image.channels() >= 3 && options.bgr)
            t.setSwizzle(Swizzle::SwapRB);
    }
    t.upload(image);
    if (options.filter == TextureFilter::LinearMipmap)
        t.generateMipmaps();
    return t;
}

Texture Texture::fromFile(const std::filesystem::path& file, const TextureOptions& options) {
    cv::Mat image = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
    if (image.empty())
        throw Error("texture: cannot read image '" + file.string() +
                    "' (missing, or not a format OpenCV reads)");
    if (image.depth() == CV_16U)
        image.convertTo(image, CV_8U, 1.0 / 257.0);
    return fromMat(image, options);
}

Texture::~Texture() {
    reset();
}

void Texture::reset() {
    if (m_id)
        glDeleteTextures(1, &m_id);
    m_id = 0;
}

Texture::Texture(Texture&& o) noexcept
    : m_id(std::exchange(o.m_id, 0u)), m_size(o.m_size), m_format(o.m_format), m_cube(o.m_cube),
      m_swizzle(o.m_swizzle) {}

Texture& Texture::operator=(Texture&& o) noexcept {
    if (this != &o) {
        reset();
        m_id = std::exchange(o.m_id, 0u);
        m_size = o.m_size;
        m_format = o.m_format;
        m_cube = o.m_cube;
        m_swizzle = o.m_swizzle;
    }
    return *this;
}

void Texture::upload(const cv::Mat& image) {
    assert(!m_cube && m_id);
    assert(image.size() == m_size);
    assert(image.channels() == info(m_format).channels);
#if defined(__EMSCRIPTEN__)
    cv::Mat scratch;
    const cv::Mat& pixels = emulateSwizzle(image, m_swizzle, scratch);
    const void* data = prepareUnpack(pixels);
#else
    const void* data = prepareUnpack(image);
#endif
    glBindTexture(GL_TEXTURE_2D, m_id);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, m_size.width, m_size.height,
                    pixelFormat(image.channels()),
                    image.depth() == CV_32F ? GL_FLOAT : GL_UNSIGNED_BYTE, data);
}

void Texture::upload(const cv::Mat& image, CubeFace face) {
    assert(m_cube && m_id);
    assert(image.size() == m_size);
#if defined(__EMSCRIPTEN__)
    cv::Mat scratch;
    const cv::Mat& pixels = emulateSwizzle(image, m_swizzle, scratch);
    const void* data = prepareUnpack(pixels);
#else
    const void* data = prepareUnpack(image);
#endif
    glBindTexture(GL_TEXTURE_CUBE_MAP, m_id);
    glTexSubImage2D(faceTarget(face), 0, 0, 0, m_size.width, m_size.height,
                    pixelFormat(image.channels()),
                    image.depth() == CV_32F ? GL_FLOAT : GL_UNSIGNED_BYTE, data);
}

void Texture::uploadFromBoundBuffer(std::size_t offset, int rowPixels, int channels, int depth) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, rowPixels);
    glBindTexture(GL_TEXTURE_2D, m_id);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, m_size.width, m_size.height, pixelFormat(channels),
                    depth == CV_32F ? GL_FLOAT : GL_UNSIGNED_BYTE,
                    reinterpret_cast<const void*>(offset));
}

void Texture::bind(int unit) const {
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
    glBindTexture(m_cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D, m_id);
}

void Texture::setFilter(TextureFilter filter) {
    const GLenum target = m_cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D;
    glBindTexture(target, m_id);
    applyFilter(target, filter);
}

void Texture::setWrap(TextureWrap wrap) {
    const GLenum target = m_cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D;
    glBindTexture(target, m_id);
    applyWrap(target, wrap);
}

void Texture::setSwizzle(Swizzle s) {
    m_swizzle = s;
#if !defined(__EMSCRIPTEN__) // WebGL2: emulated in upload() and fromMat()
    const GLenum target = m_cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D;
    glBindTexture(target, m_id);
    GLint rgba[4] = {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA};
    if (s == Swizzle::SwapRB)
        std::swap(rgba[0], rgba[2]);
    if (s == Swizzle::Gray) {
        rgba[1] = rgba[2] = GL_RED;
        rgba[3] = GL_ONE;
    }
    // GL_TEXTURE_SWIZZLE_RGBA (one call) is desktop-only; ES 3.0 has the four.
    glTexParameteri(target, GL_TEXTURE_SWIZZLE_R, rgba[0]);
    glTexParameteri(target, GL_TEXTURE_SWIZZLE_G, rgba[1]);
    glTexParameteri(target, GL_TEXTURE_SWIZZLE_B, rgba[2]);
    glTexParameteri(target, GL_TEXTURE_SWIZZLE_A, rgba[3]);
#endif
}

void Texture::generateMipmaps() {
    const GLenum target = m_cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D;
    glBindTexture(target, m_id);
    glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, 1000);
    glGenerateMipmap(target);
}

} // namespace te
