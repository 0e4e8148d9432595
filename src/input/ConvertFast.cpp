// The fast conversion path: row kernels specialised per format pair, AVX2
// for 4:2:0 when the CPU has it. Every kernel uses ColorMath.hpp's integer
// maths, so it equals the reference exactly.
#include "ColorMath.hpp"
#include "ConvertKernels.hpp"
#include "ConvertWasm.hpp"
#include "Encode.hpp"
#include "Planes.hpp"

#include <atomic>
#include <cstring>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/input/PixelConversion.hpp>

namespace te {
namespace detail {
namespace {

std::atomic<ConversionKernel> g_kernel{ConversionKernel::Auto};

ConversionKernel effectiveKernel() {
    const ConversionKernel k = g_kernel.load(std::memory_order_relaxed);
    if ((k == ConversionKernel::Auto || k == ConversionKernel::Avx512) && avx512Available())
        return ConversionKernel::Avx512;
    if ((k == ConversionKernel::Auto || k == ConversionKernel::Avx2) && avx2Available())
        return ConversionKernel::Avx2;
    return ConversionKernel::Portable;
}

/// Portable 4:2:0 kernels, written for the auto-vectoriser: the chroma
/// terms of a chunk of pixels first (one per pixel), then plain per-pixel
/// loops over each row. Same integers as the reference.
constexpr int kChunk = 256; // pixels per chunk (the terms live on the stack)

void chromaTerms(const std::uint8_t* __restrict u, const std::uint8_t* __restrict v, int cStep,
                 int n, std::int32_t* __restrict ru, std::int32_t* __restrict gu,
                 std::int32_t* __restrict bu) {
    for (int i = 0; i < (n + 1) / 2; ++i) {
        const int uu = u[i * cStep] - 128, vv = v[i * cStep] - 128;
        const int r = color::kHalf + color::kCVR * vv;
        const int g = color::kHalf + color::kCVG * vv + color::kCUG * uu;
        const int b = color::kHalf + color::kCUB * uu;
        ru[2 * i] = ru[2 * i + 1] = r;
        gu[2 * i] = gu[2 * i + 1] = g;
        bu[2 * i] = bu[2 * i + 1] = b;
    }
}

inline int clamp255(int v) {
    return v < 0 ? 0 : (v > 255 ? 255 : v);
}

template <int Channels, bool Bgr>
void lumaRow(const std::uint8_t* __restrict y, const std::int32_t* __restrict ru,
             const std::int32_t* __restrict gu, const std::int32_t* __restrict bu,
             std::uint8_t* __restrict d, int n) {
    constexpr int R = Bgr ? 2 : 0, B = Bgr ? 0 : 2;
    for (int x = 0; x < n; ++x) {
        const int yy = (y[x] > 16 ? y[x] - 16 : 0) * color::kCY;
        d[Channels * x + R] = std::uint8_t(clamp255((yy + ru[x]) >> color::kShift));
        d[Channels * x + 1] = std::uint8_t(clamp255((yy + gu[x]) >> color::kShift));
        d[Channels * x + B] = std::uint8_t(clamp255((yy + bu[x]) >> color::kShift));
        if constexpr (Channels == 4)
            d[Channels * x + 3] = 255;
    }
}

/// Pixels [x0, width) of a row pair (x0 even).
template <int Channels, bool Bgr>
void rowPairPortable(const std::uint8_t* y0, const std::uint8_t* y1, const std::uint8_t* u,
                     const std::uint8_t* v, int cStep, std::uint8_t* d0, std::uint8_t* d1, int x0,
                     int width) {
    std::int32_t ru[kChunk], gu[kChunk], bu[kChunk];
    for (int x = x0; x < width; x += kChunk) {
        const int n = std::min(kChunk, width - x);
        const int c = (x / 2) * cStep;
        chromaTerms(u + c, v + c, cStep, n, ru, gu, bu);
        lumaRow<Channels, Bgr>(y0 + x, ru, gu, bu, d0 + x * Channels, n);
        lumaRow<Channels, Bgr>(y1 + x, ru, gu, bu, d1 + x * Channels, n);
    }
}

void yuv420Rows(const Frame& src, Frame& dst, int y0, int y1) {
    const YuvPlanes p = planes420(src);
    const int w = src.size.width;
    if (dst.format == PixelFormat::GRAY) {
        for (int y = y0; y < y1; ++y)
            std::memcpy(dst.pixels.ptr<std::uint8_t>(y), p.y + y * p.yStride, w);
        return;
    }
    const PackedLayout l = packedLayout(dst.format);
    const PackedTarget t{l.channels, l.b == 0};
    const ConversionKernel kernel = effectiveKernel();
    for (int y = y0; y < y1; y += 2) {
        const std::uint8_t* r0 = p.y + y * p.yStride;
        const std::uint8_t* r1 = r0 + p.yStride;
        const std::size_t c = (y / 2) * p.cStride;
        std::uint8_t* d0 = dst.pixels.ptr<std::uint8_t>(y);
        std::uint8_t* d1 = dst.pixels.ptr<std::uint8_t>(y + 1);
        int done = 0;
        if (kernel == ConversionKernel::Avx512)
            done = yuv420RowPairAvx512(r0, r1, p.u + c, p.v + c, p.cStep, d0, d1, w, t);
        else if (kernel == ConversionKernel::Avx2)
            done = yuv420RowPairAvx2(r0, r1, p.u + c, p.v + c, p.cStep, d0, d1, w, t);
        if (done == w)
            continue;
        if (t.channels == 4)
            t.bgr ? rowPairPortable<4, true>(r0, r1, p.u + c, p.v + c, p.cStep, d0, d1, done, w)
                  : rowPairPortable<4, false>(r0, r1, p.u + c, p.v + c, p.cStep, d0, d1, done, w);
        else
            t.bgr ? rowPairPortable<3, true>(r0, r1, p.u + c, p.v + c, p.cStep, d0, d1, done, w)
                  : rowPairPortable<3, false>(r0, r1, p.u + c, p.v + c, p.cStep, d0, d1, done, w);
    }
}

void yuyvRows(const Frame& src, Frame& dst, int y0, int y1) {
    const int w = src.size.width;
    const PackedLayout l = packedLayout(dst.format);
    for (int y = y0; y < y1; ++y) {
        const std::uint8_t* s = src.pixels.ptr<std::uint8_t>(y);
        std::uint8_t* d = dst.pixels.ptr<std::uint8_t>(y);
        if (dst.format == PixelFormat::GRAY) {
            for (int x = 0; x < w; ++x)
                d[x] = s[2 * x];
            continue;
        }
        for (int x = 0; x < w; x += 2) {
            const std::uint8_t* q = s + 2 * x;
            for (int k = 0; k < 2; ++k) {
                const color::Rgb c = color::yuvToRgb(q[2 * k], q[1], q[3]);
                std::uint8_t* o = d + (x + k) * l.channels;
                o[l.r] = c.r;
                o[l.g] = c.g;
                o[l.b] = c.b;
                if (l.a >= 0)
                    o[l.a] = 255;
            }
        }
    }
}

/// Packed -> packed, specialised on both layouts so the compiler can
/// vectorise the channel shuffles.
template <PixelFormat S, PixelFormat D>
void packedRow(const std::uint8_t* s, std::uint8_t* d, int w) {
    constexpr PackedLayout ls = [] {
        switch (S) {
        case PixelFormat::BGR:
            return PackedLayout{2, 1, 0, -1, 3};
        case PixelFormat::RGB:
            return PackedLayout{0, 1, 2, -1, 3};
        case PixelFormat::BGRA:
            return PackedLayout{2, 1, 0, 3, 4};
        case PixelFormat::RGBA:
            return PackedLayout{0, 1, 2, 3, 4};
        default:
            return PackedLayout{0, 0, 0, -1, 1};
        }
    }();
    constexpr PackedLayout ld = [] {
        switch (D) {
        case PixelFormat::BGR:
            return PackedLayout{2, 1, 0, -1, 3};
        case PixelFormat::RGB:
            return PackedLayout{0, 1, 2, -1, 3};
        case PixelFormat::BGRA:
            return PackedLayout{2, 1, 0, 3, 4};
        case PixelFormat::RGBA:
            return PackedLayout{0, 1, 2, 3, 4};
        default:
            return PackedLayout{0, 0, 0, -1, 1};
        }
    }();
    if constexpr (S == D) {
        std::memcpy(d, s, static_cast<std::size_t>(w) * ls.channels);
    } else if constexpr (D == PixelFormat::GRAY) {
        int x = 0;
#if defined(__wasm_simd128__)
        x = packedToGraySimd<ls.channels, ls.r, ls.g, ls.b>(s, d, w);
#endif
        for (; x < w; ++x) {
            const std::uint8_t* p = s + x * ls.channels;
            d[x] = color::rgbToGray(p[ls.r], p[ls.g], p[ls.b]);
        }
    } else {
        for (int x = 0; x < w; ++x) {
            const std::uint8_t* p = s + x * ls.channels;
            std::uint8_t* o = d + x * ld.channels;
            const std::uint8_t r = p[ls.r], g = p[ls.g], b = p[ls.b];
            o[ld.r] = r;
            o[ld.g] = g;
            o[ld.b] = b;
            if constexpr (ld.a >= 0)
                o[ld.a] = ls.a >= 0 ? p[ls.a] : 255;
        }
    }
}

using PackedRowFn = void (*)(const std::uint8_t*, std::uint8_t*, int);

template <PixelFormat S>
PackedRowFn packedRowFor(PixelFormat d) {
    switch (d) {
    case PixelFormat::BGR:
        return &packedRow<S, PixelFormat::BGR>;
    case PixelFormat::RGB:
        return &packedRow<S, PixelFormat::RGB>;
    case PixelFormat::BGRA:
        return &packedRow<S, PixelFormat::BGRA>;
    case PixelFormat::RGBA:
        return &packedRow<S, PixelFormat::RGBA>;
    default:
        return &packedRow<S, PixelFormat::GRAY>;
    }
}

PackedRowFn packedRowFor(PixelFormat s, PixelFormat d) {
    switch (s) {
    case PixelFormat::BGR:
        return packedRowFor<PixelFormat::BGR>(d);
    case PixelFormat::RGB:
        return packedRowFor<PixelFormat::RGB>(d);
    case PixelFormat::BGRA:
        return packedRowFor<PixelFormat::BGRA>(d);
    case PixelFormat::RGBA:
        return packedRowFor<PixelFormat::RGBA>(d);
    default:
        return packedRowFor<PixelFormat::GRAY>(d);
    }
}

} // namespace

ConversionKernel setConversionKernel(ConversionKernel kernel) {
    return g_kernel.exchange(kernel);
}

bool conversionKernelAvailable(ConversionKernel kernel) {
    switch (kernel) {
    case ConversionKernel::Avx512:
        return avx512Available();
    case ConversionKernel::Avx2:
        return avx2Available();
    default:
        return true;
    }
}

void convertRows(const Frame& src, Frame& dst, int y0, int y1) {
    switch (src.format) {
    case PixelFormat::NV21:
    case PixelFormat::NV12:
    case PixelFormat::I420:
        yuv420Rows(src, dst, y0, y1);
        return;
    case PixelFormat::YUYV:
        yuyvRows(src, dst, y0, y1);
        return;
    default:
        break;
    }
    const PackedRowFn fn = packedRowFor(src.format, dst.format);
    for (int y = y0; y < y1; ++y)
        fn(src.pixels.ptr<std::uint8_t>(y), dst.pixels.ptr<std::uint8_t>(y), src.size.width);
}

} // namespace detail

const char* conversionBackend() {
    switch (detail::effectiveKernel()) {
    case detail::ConversionKernel::Avx512:
        return "avx512";
    case detail::ConversionKernel::Avx2:
        return "avx2";
    default:
        return "portable";
    }
}

namespace {

/// Colour of pixel (x, y) of a packed frame (the encoder's input).
struct PackedReader {
    const Frame& f;
    detail::PackedLayout l;
    color::Rgb operator()(int x, int y) const {
        const std::uint8_t* p = f.pixels.ptr<std::uint8_t>(y) + x * l.channels;
        return {p[l.r], p[l.g], p[l.b]};
    }
};

} // namespace

void convertFrame(const Frame& src, PixelFormat to, Frame& dst) {
    checkFrame(src);
    if (&src == &dst || (dst.pixels.data && dst.pixels.data == src.pixels.data)) {
        Frame tmp;
        convertFrame(src, to, tmp);
        dst = std::move(tmp);
        return;
    }
    cv::Mat pixels = std::move(dst.pixels);
    dst = src;
    dst.pixels = std::move(pixels);
    dst.format = to;
    dst.pixels.create(storageSize(to, src.size), storageType(to));
    if (!isYuv(to)) {
        detail::convertRows(src, dst, 0, src.size.height);
        return;
    }
    if (src.format == to) {
        src.pixels.copyTo(dst.pixels);
        return;
    }
    if (isYuv(src.format)) {
        Frame bgr;
        convertFrame(src, PixelFormat::BGR, bgr);
        detail::encodeYuv(PackedReader{bgr, detail::packedLayout(PixelFormat::BGR)}, dst);
        return;
    }
    detail::encodeYuv(PackedReader{src, detail::packedLayout(src.format)}, dst);
}

} // namespace te
