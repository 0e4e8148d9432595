// The scalar reference conversion: every output pixel computed on its own from
// the samples the format defines for it. Slow and obviously right; the fast
// and parallel paths are tested to match it byte for byte.
#include "ColorMath.hpp"
#include "Encode.hpp"
#include "Planes.hpp"

#include <thirdeye/core/Error.hpp>
#include <thirdeye/input/PixelConversion.hpp>

namespace te {
namespace {

struct Yuv {
    int y, u, v;
};

Yuv yuvAt(const Frame& f, int x, int y) {
    if (f.format == PixelFormat::YUYV) {
        const std::uint8_t* p = f.pixels.ptr<std::uint8_t>(y) + 4 * (x / 2);
        return {p[(x % 2) * 2], p[1], p[3]};
    }
    const detail::YuvPlanes p = detail::planes420(f);
    const std::size_t c = (y / 2) * p.cStride + (x / 2) * p.cStep;
    return {p.y[y * p.yStride + x], p.u[c], p.v[c]};
}

color::Rgb rgbAt(const Frame& f, int x, int y) {
    if (isYuv(f.format)) {
        const Yuv s = yuvAt(f, x, y);
        return color::yuvToRgb(s.y, s.u, s.v);
    }
    const detail::PackedLayout l = detail::packedLayout(f.format);
    const std::uint8_t* p = f.pixels.ptr<std::uint8_t>(y) + x * l.channels;
    return {p[l.r], p[l.g], p[l.b]};
}

std::uint8_t grayAt(const Frame& f, int x, int y) {
    if (isYuv(f.format))
        return static_cast<std::uint8_t>(yuvAt(f, x, y).y);
    if (f.format == PixelFormat::GRAY)
        return f.pixels.ptr<std::uint8_t>(y)[x];
    const color::Rgb c = rgbAt(f, x, y);
    return color::rgbToGray(c.r, c.g, c.b);
}

std::uint8_t alphaAt(const Frame& f, int x, int y) {
    const detail::PackedLayout l = detail::packedLayout(f.format);
    if (isYuv(f.format) || l.a < 0)
        return 255;
    return f.pixels.ptr<std::uint8_t>(y)[x * l.channels + l.a];
}

} // namespace

void convertFrameReference(const Frame& src, PixelFormat to, Frame& dst) {
    checkFrame(src);
    if (&src == &dst || (dst.pixels.data && dst.pixels.data == src.pixels.data)) {
        Frame tmp;
        convertFrameReference(src, to, tmp);
        dst = std::move(tmp);
        return;
    }
    cv::Mat pixels = std::move(dst.pixels);
    dst = src;
    dst.pixels = std::move(pixels);
    dst.format = to;
    dst.pixels.create(storageSize(to, src.size), storageType(to));
    const int w = src.size.width, h = src.size.height;

    if (to == src.format) { // same format: a copy, for every path
        src.pixels.copyTo(dst.pixels);
        return;
    }
    if (isYuv(to)) {
        detail::encodeYuv([&](int x, int y) { return rgbAt(src, x, y); }, dst);
        return;
    }
    const detail::PackedLayout l = detail::packedLayout(to);
    for (int y = 0; y < h; ++y) {
        std::uint8_t* out = dst.pixels.ptr<std::uint8_t>(y);
        for (int x = 0; x < w; ++x) {
            if (to == PixelFormat::GRAY) {
                out[x] = grayAt(src, x, y);
                continue;
            }
            const color::Rgb c = rgbAt(src, x, y);
            std::uint8_t* p = out + x * l.channels;
            p[l.r] = c.r;
            p[l.g] = c.g;
            p[l.b] = c.b;
            if (l.a >= 0)
                p[l.a] = alphaAt(src, x, y);
        }
    }
}

void checkFrame(const Frame& f) {
    const std::string name = f.origin.empty() ? std::string("frame") : "'" + f.origin + "'";
    if (f.pixels.empty() || f.size.width <= 0 || f.size.height <= 0)
        throw Error(name + " is empty (" + std::to_string(f.size.width) + "x" +
                    std::to_string(f.size.height) + " pixels)");
    const cv::Size expected = storageSize(f.format, f.size);
    if (f.pixels.size() != expected || f.pixels.type() != storageType(f.format))
        throw Error(name + ": pixel storage " + std::to_string(f.pixels.cols) + "x" +
                    std::to_string(f.pixels.rows) + " type " + std::to_string(f.pixels.type()) +
                    " does not match a " + toString(f.format) + " image of " +
                    std::to_string(f.size.width) + "x" + std::to_string(f.size.height));
    if (f.format == PixelFormat::I420 && !f.pixels.isContinuous())
        throw Error(name + ": an i420 frame must be stored in one continuous buffer");
}

Frame makeFrame(PixelFormat format, cv::Size size) {
    Frame f;
    f.format = format;
    f.size = size;
    f.pixels.create(storageSize(format, size), storageType(format));
    return f;
}

} // namespace te
