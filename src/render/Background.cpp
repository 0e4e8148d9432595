#include "Gl.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Stats.hpp>
#include <thirdeye/render/Background.hpp>
#include <utility>

namespace te {

namespace {

// The image size of a Frame-layout Mat in `format`, or throws.
cv::Size imageSizeOf(const cv::Mat& m, PixelFormat f) {
    auto bad = [&](const char* want) {
        return Error(std::string("background: a ") + toString(f) + " frame must be " + want +
                     ", got " + cv::typeToString(m.type()) + " " + std::to_string(m.cols) + "x" +
                     std::to_string(m.rows));
    };
    switch (f) {
    case PixelFormat::BGR:
    case PixelFormat::RGB:
        if (m.type() != CV_8UC3)
            throw bad("CV_8UC3");
        return m.size();
    case PixelFormat::BGRA:
    case PixelFormat::RGBA:
        if (m.type() != CV_8UC4)
            throw bad("CV_8UC4");
        return m.size();
    case PixelFormat::GRAY:
        if (m.type() != CV_8UC1)
            throw bad("CV_8UC1");
        return m.size();
    case PixelFormat::YUYV:
        if (m.type() != CV_8UC2 || m.cols % 2)
            throw bad("CV_8UC2 of even width");
        return m.size();
    case PixelFormat::NV21:
    case PixelFormat::NV12:
    case PixelFormat::I420:
        if (m.type() != CV_8UC1 || m.rows % 3 || m.cols % 2 || (m.rows / 3) % 2)
            throw bad("CV_8UC1 of width x height*3/2 (even width and height)");
        if (f == PixelFormat::I420 && !m.isContinuous())
            throw bad("a continuous Mat");
        return imageSizeOfStorage(f, m.size());
    }
    return m.size();
}

} // namespace

Background::Background(const BackgroundOptions& options) : m_options(options) {
    glGenVertexArrays(1, &m_vao);
    glGenFramebuffers(1, &m_readFbo);
}

Background::~Background() {
    if (m_vao)
        glDeleteVertexArrays(1, &m_vao);
    if (m_readFbo)
        glDeleteFramebuffers(1, &m_readFbo);
}

Viewport Background::fitRect(cv::Size image, cv::Size target, FitMode mode) {
    if (image.area() == 0 || target.area() == 0 || mode == FitMode::Stretch)
        return {0, 0, target.width, target.height};
    const double sx = static_cast<double>(target.width) / image.width;
    const double sy = static_cast<double>(target.height) / image.height;
    const double s = mode == FitMode::Fit ? std::min(sx, sy) : std::max(sx, sy);
    const int w = static_cast<int>(std::lround(image.width * s));
    const int h = static_cast<int>(std::lround(image.height * s));
    // Integer offsets keep a 1:1 image on whole pixels.
    return {(target.width - w) / 2, (target.height - h) / 2, w, h};
}

Viewport Background::imageViewport(cv::Size targetSize) const {
    return fitRect(m_size, targetSize, m_options.fit);
}

void Background::setUndistortion(const cv::Mat& map1, const cv::Mat& map2) {
    if (map1.empty()) {
        m_map = Texture();
        return;
    }
    cv::Mat xy;
    if (map1.type() == CV_32FC2 && map2.empty()) {
        xy = map1;
    } else if (map1.type() == CV_32FC1 && map2.type() == CV_32FC1 && map1.size() == map2.size()) {
        cv::merge(std::vector<cv::Mat>{map1, map2}, xy);
    } else {
        throw Error("background: undistortion maps must be CV_32FC1 x and y maps of one size, or "
                    "one CV_32FC2 map (cv::initUndistortRectifyMap with CV_32FC1 / CV_32FC2)");
    }
    m_map = Texture(xy.size(), TextureFormat::RG32F, {.filter = TextureFilter::Nearest});
    m_map.upload(xy);
}

void Background::uploadTexture(int slot, const cv::Mat& plane, TextureFormat format,
                               Swizzle swizzle) {
    Texture& t = m_planes[slot];
    if (t.empty() || t.size() != plane.size() || t.format() != format) {
        t = Texture(plane.size(), format,
                    {.filter = m_options.linear ? TextureFilter::Linear : TextureFilter::Nearest});
    }
    t.setSwizzle(swizzle);
    if (m_options.streaming)
        m_streamers[slot].upload(t, plane);
    else
        t.upload(plane);
}

void Background::upload(const cv::Mat& pixels, PixelFormat format) {
    if (pixels.empty())
        throw Error("background: the frame is empty");
    const cv::Size size = imageSizeOf(pixels, format);
    if (!m_map.empty() && m_map.size() != size)
        throw Error("background: the undistortion map is " + std::to_string(m_map.size().width) +
                    "x" + std::to_string(m_map.size().height) + " but the frame is " +
                    std::to_string(size.width) + "x" + std::to_string(size.height));
    m_size = size;
    m_format = format;
    m_pixels = pixels;
    m_timing = {};
    m_external = 0;

    BackgroundPath path = m_options.path;
    if (path == BackgroundPath::Auto)
        path = (isYuv(format) || undistorting()) ? BackgroundPath::Shader : BackgroundPath::Blit;
    if (path == BackgroundPath::Blit && isYuv(format))
        throw Error(std::string("render.background.path = blit cannot show ") + toString(format) +
                    " frames: YUV is converted to RGB in the shader; use auto or shader");
    if (path == BackgroundPath::Blit && undistorting())
        throw Error("render.background.path = blit cannot undistort; use auto or shader");

    m_blitReady = m_shaderReady = false;
    if (path == BackgroundPath::Blit) {
        const double t0 = nowSeconds();
        // RGBA because 3-channel textures are 4-channel inside most drivers,
        // which then expand every pixel on upload; flipped because a blit
        // that flips rows is no longer a plain copy.
        // (m_rgba never aliases the caller's pixels: it is written next frame.)
        switch (format) {
        case PixelFormat::BGR:
            cv::cvtColor(pixels, m_rgba, cv::COLOR_BGR2RGBA);
            break;
        case PixelFormat::RGB:
            cv::cvtColor(pixels, m_rgba, cv::COLOR_RGB2RGBA);
            break;
        case PixelFormat::BGRA:
            cv::cvtColor(pixels, m_rgba, cv::COLOR_BGRA2RGBA);
            break;
        case PixelFormat::GRAY:
            cv::cvtColor(pixels, m_rgba, cv::COLOR_GRAY2RGBA);
            break;
        default:
            break;
        }
        cv::flip(format == PixelFormat::RGBA ? pixels : m_rgba, m_rgbaFlipped, 0);
        const double t1 = nowSeconds();
        if (m_blitTexture.empty() || m_blitTexture.size() != size)
            m_blitTexture = Texture(
                size, TextureFormat::RGBA8,
                {.filter = m_options.linear ? TextureFilter::Linear : TextureFilter::Nearest});
        if (m_options.streaming)
            m_streamers[0].upload(m_blitTexture, m_rgbaFlipped);
        else
            m_blitTexture.upload(m_rgbaFlipped);
        m_timing = {(t1 - t0) * 1e3, (nowSeconds() - t1) * 1e3};
        m_blitReady = true;
        return;
    }

    const double t0 = nowSeconds();
    double conversion = 0;
    const int w = size.width, h = size.height;
    switch (format) {
    case PixelFormat::BGR:
    case PixelFormat::RGB: {
        // See above: expand to 4 channels with SIMD on the CPU rather than
        // in the driver's upload.
        cv::cvtColor(pixels, m_rgba, cv::COLOR_BGR2BGRA);
        conversion = (nowSeconds() - t0) * 1e3;
        uploadTexture(0, m_rgba, TextureFormat::RGBA8,
                      format == PixelFormat::BGR ? Swizzle::SwapRB : Swizzle::Identity);
        break;
    }
    case PixelFormat::BGRA:
    case PixelFormat::RGBA:
        uploadTexture(0, pixels, TextureFormat::RGBA8,
                      format == PixelFormat::BGRA ? Swizzle::SwapRB : Swizzle::Identity);
        break;
    case PixelFormat::GRAY:
#if defined(__EMSCRIPTEN__) // no Gray swizzle in WebGL2
        cv::cvtColor(pixels, m_rgba, cv::COLOR_GRAY2RGBA);
        conversion = (nowSeconds() - t0) * 1e3;
        uploadTexture(0, m_rgba, TextureFormat::RGBA8, Swizzle::Identity);
#else
        uploadTexture(0, pixels, TextureFormat::R8, Swizzle::Gray);
#endif
        break;
    case PixelFormat::NV12:
    case PixelFormat::NV21: {
        const cv::Mat y = pixels.rowRange(0, h);
        const cv::Mat uv(h / 2, w / 2, CV_8UC2, const_cast<uchar*>(pixels.ptr(h)), pixels.step[0]);
        uploadTexture(0, y, TextureFormat::R8, Swizzle::Identity);
#if defined(__EMSCRIPTEN__)
        // No swizzle in WebGL2: NV21's VU pairs are swapped to UV on the CPU.
        if (format == PixelFormat::NV21) {
            cv::Mat vu(uv.size(), CV_8UC2);
            const int fromTo[] = {0, 1, 1, 0};
            cv::mixChannels(&uv, 1, &vu, 1, fromTo, 2);
            uploadTexture(1, vu, TextureFormat::RG8, Swizzle::Identity);
        } else {
            uploadTexture(1, uv, TextureFormat::RG8, Swizzle::Identity);
        }
#else
        // NV21 stores V before U: the swizzle makes .r read U for both.
        uploadTexture(1, uv, TextureFormat::RG8, Swizzle::Identity);
        if (format == PixelFormat::NV21) {
            Texture& t = m_planes[1];
            t.bind(0);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_R, GL_GREEN);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_G, GL_RED);
        }
#endif
        break;
    }
    case PixelFormat::I420: {
        auto* base = const_cast<uchar*>(pixels.data);
        const std::size_t ySize = static_cast<std::size_t>(w) * h;
        const cv::Mat y(h, w, CV_8UC1, base);
        const cv::Mat u(h / 2, w / 2, CV_8UC1, base + ySize);
        const cv::Mat v(h / 2, w / 2, CV_8UC1, base + ySize + ySize / 4);
        uploadTexture(0, y, TextureFormat::R8, Swizzle::Identity);
        uploadTexture(1, u, TextureFormat::R8, Swizzle::Identity);
        uploadTexture(2, v, TextureFormat::R8, Swizzle::Identity);
        break;
    }
    case PixelFormat::YUYV: {
        const cv::Mat packed(h, w / 2, CV_8UC4, const_cast<uchar*>(pixels.data), pixels.step[0]);
        uploadTexture(0, packed, TextureFormat::RGBA8, Swizzle::Identity);
        break;
    }
    }
    m_timing = {conversion, (nowSeconds() - t0) * 1e3 - conversion};
    m_shaderReady = true;
}

void Background::showTexture(unsigned texture, cv::Size size) {
    m_size = size;
    m_format = PixelFormat::RGBA;
    m_pixels = cv::Mat();
    m_timing = {};
    m_external = texture;
    m_blitReady = true; // the blit path's layout; the shader path reads it flipped
    m_shaderReady = false;
}

bool Background::canBlit(int targetSamples) const {
    if (m_external && (undistorting() || m_options.path == BackgroundPath::Shader))
        return false; // upload() makes this choice for uploaded frames
    return m_blitReady && targetSamples == 0;
}

Shader& Background::program() {
    std::string key;
    std::vector<std::string> defines;
    if (m_blitReady) {
        defines.push_back("FORMAT_RGBA");
    } else {
        switch (m_format) {
        case PixelFormat::NV12:
        case PixelFormat::NV21:
            defines.push_back("FORMAT_NV12");
            break;
        case PixelFormat::I420:
            defines.push_back("FORMAT_I420");
            break;
        case PixelFormat::YUYV:
            defines.push_back("FORMAT_YUYV");
            break;
        default:
            defines.push_back("FORMAT_RGBA");
            break;
        }
    }
    if (m_options.linear)
        defines.push_back("LINEAR");
    if (undistorting())
        defines.push_back("UNDISTORT");
    for (const auto& d : defines)
        key += d + " ";
    auto it = m_programs.find(key);
    if (it == m_programs.end()) {
        ShaderLoadOptions o = m_options.shaders;
        o.defines.insert(o.defines.end(), defines.begin(), defines.end());
        it = m_programs.emplace(key, Shader::load("fullscreen.vert", "background.frag", o)).first;
    }
    return it->second;
}

void Background::reloadShaders() {
    for (auto& [key, s] : m_programs)
        s.reloadIfChanged();
}

void Background::drawShader(const Viewport& rect) {
    Shader& s = program();
    s.use();
    s.set("uRect", glm::vec4(rect.x, rect.y, rect.width, rect.height));
    s.set("uImageSize", glm::vec2(m_size.width, m_size.height));
    s.set("uFlipRows", m_blitReady);
    s.set("uPlane0", 0);
    s.set("uPlane1", 1);
    s.set("uPlane2", 2);
    s.set("uMap", 3);
    if (m_external) {
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, m_external);
    } else if (m_blitReady) {
        m_blitTexture.bind(0);
    } else {
        for (int i = 0; i < 3; ++i)
            if (!m_planes[i].empty())
                m_planes[i].bind(i);
    }
    if (!m_map.empty())
        m_map.bind(3);
    const GLboolean depth = glIsEnabled(GL_DEPTH_TEST);
    const GLboolean blend = glIsEnabled(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glBindVertexArray(m_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    if (depth)
        glEnable(GL_DEPTH_TEST);
    if (blend)
        glEnable(GL_BLEND);
    glActiveTexture(GL_TEXTURE0);
}

void Background::draw(cv::Size targetSize, int targetSamples) {
    if (empty())
        return;
    const Viewport rect = imageViewport(targetSize);
    if (canBlit(targetSamples)) {
        GLint drawFbo = 0;
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFbo);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, m_readFbo);
        glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                               m_external ? m_external : m_blitTexture.id(), 0);
        // The buffer's rows are already bottom-up, so a 1:1 blit is a copy.
        const bool scaled = rect.width != m_size.width || rect.height != m_size.height;
        glBlitFramebuffer(0, 0, m_size.width, m_size.height, rect.x, rect.y, rect.x + rect.width,
                          rect.y + rect.height, GL_COLOR_BUFFER_BIT,
                          scaled && m_options.linear ? GL_LINEAR : GL_NEAREST);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(drawFbo));
        m_lastPath = BackgroundPath::Blit;
    } else {
        glViewport(rect.x, rect.y, rect.width, rect.height);
        drawShader(rect);
        m_lastPath = BackgroundPath::Shader;
    }
    glViewport(rect.x, rect.y, rect.width, rect.height);
}

} // namespace te
