// Where the Y, U and V samples of a YUV Frame live (private).
#pragma once

#include <cstddef>
#include <cstdint>
#include <thirdeye/input/Frame.hpp>

namespace te::detail {

template <class Byte>
struct YuvPlanesT {
    Byte* y = nullptr;
    std::size_t yStride = 0;
    Byte* u = nullptr;       // first U sample
    Byte* v = nullptr;       // first V sample
    std::size_t cStride = 0; // bytes between chroma rows
    int cStep = 1;           // bytes between chroma samples in a row (2: interleaved)
};
using YuvPlanes = YuvPlanesT<const std::uint8_t>;
using MutableYuvPlanes = YuvPlanesT<std::uint8_t>;

/// Planes of a 4:2:0 frame (NV21, NV12, I420). I420 needs a continuous Mat.
template <class Byte, class MatRef>
YuvPlanesT<Byte> planes420(MatRef& m, PixelFormat format, cv::Size size) {
    YuvPlanesT<Byte> p;
    const std::size_t s = m.step[0];
    p.y = m.data;
    p.yStride = s;
    Byte* chroma = m.data + s * static_cast<std::size_t>(size.height);
    if (format == PixelFormat::I420) {
        p.cStride = s / 2;
        p.cStep = 1;
        p.u = chroma;
        p.v = chroma + p.cStride * static_cast<std::size_t>(size.height / 2);
    } else {
        p.cStride = s;
        p.cStep = 2;
        p.v = format == PixelFormat::NV21 ? chroma : chroma + 1;
        p.u = format == PixelFormat::NV21 ? chroma + 1 : chroma;
    }
    return p;
}

inline YuvPlanes planes420(const Frame& f) {
    return planes420<const std::uint8_t>(f.pixels, f.format, f.size);
}
inline MutableYuvPlanes mutablePlanes420(Frame& f) {
    return planes420<std::uint8_t>(f.pixels, f.format, f.size);
}

/// Byte offsets of R, G, B (and alpha, -1 if none) within a packed pixel, and
/// its size; for GRAY all three are 0 and the size is 1.
struct PackedLayout {
    int r, g, b, a, channels;
};
inline PackedLayout packedLayout(PixelFormat f) {
    switch (f) {
    case PixelFormat::BGR:
        return {2, 1, 0, -1, 3};
    case PixelFormat::RGB:
        return {0, 1, 2, -1, 3};
    case PixelFormat::BGRA:
        return {2, 1, 0, 3, 4};
    case PixelFormat::RGBA:
        return {0, 1, 2, 3, 4};
    default:
        return {0, 0, 0, -1, 1};
    }
}

} // namespace te::detail
