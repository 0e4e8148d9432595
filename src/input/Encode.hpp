// RGB -> YUV encoding (private): the one implementation every path uses.
// `rgb(x, y)` returns the colour of image pixel (x, y); chroma is computed
// from the rounded mean colour of each 2x2 (4:2:0) or 2x1 (4:2:2) block.
#pragma once

#include "ColorMath.hpp"
#include "Planes.hpp"

namespace te::detail {

template <class RgbAt>
void encodeYuv(RgbAt&& rgb, Frame& dst) {
    const int w = dst.size.width, h = dst.size.height;
    if (dst.format == PixelFormat::YUYV) {
        for (int y = 0; y < h; ++y) {
            std::uint8_t* row = dst.pixels.ptr<std::uint8_t>(y);
            for (int x = 0; x < w; x += 2) {
                const color::Rgb a = rgb(x, y), b = rgb(x + 1, y);
                const int r = (a.r + b.r + 1) >> 1, g = (a.g + b.g + 1) >> 1,
                          bl = (a.b + b.b + 1) >> 1;
                std::uint8_t* p = row + 2 * x;
                p[0] = color::rgbToY(a.r, a.g, a.b);
                p[1] = color::rgbToU(r, g, bl);
                p[2] = color::rgbToY(b.r, b.g, b.b);
                p[3] = color::rgbToV(r, g, bl);
            }
        }
        return;
    }
    const MutableYuvPlanes p = mutablePlanes420(dst);
    for (int y = 0; y < h; y += 2) {
        for (int x = 0; x < w; x += 2) {
            const color::Rgb c[4] = {rgb(x, y), rgb(x + 1, y), rgb(x, y + 1), rgb(x + 1, y + 1)};
            int r = 0, g = 0, b = 0;
            for (int i = 0; i < 4; ++i) {
                const int yy = y + i / 2, xx = x + i % 2;
                p.y[yy * p.yStride + xx] = color::rgbToY(c[i].r, c[i].g, c[i].b);
                r += c[i].r;
                g += c[i].g;
                b += c[i].b;
            }
            r = (r + 2) >> 2;
            g = (g + 2) >> 2;
            b = (b + 2) >> 2;
            const std::size_t o = (y / 2) * p.cStride + (x / 2) * p.cStep;
            p.u[o] = color::rgbToU(r, g, b);
            p.v[o] = color::rgbToV(r, g, b);
        }
    }
}

} // namespace te::detail
