// AVX2 kernel for 4:2:0 -> RGB/BGR/RGBA/BGRA, exact: it computes the same
// integers as ColorMath.hpp, in 16-bit lanes (twice as many per instruction
// as 32-bit ones). The tests compare it with the scalar reference for every
// format and, exhaustively, for every (Y, U, V).
//
// The reference is  out = clamp((Yc * CY + C) >> 20)  with Yc = max(0, Y - 16),
// CY = 1220542 and C the per-chroma term (HALF + coefficients * (U-128, V-128)).
// Split CY = 18 * 2^16 + 40894 and C = Ch * 2^16 + Cl (0 <= Cl < 2^16), and
// let Yc * 40894 = Ph * 2^16 + Pl (one mulhi, one mullo). Then
//   Yc * CY + C = (Yc * 18 + Ph + Ch + carry) * 2^16 + low16,
// where carry = 1 when Pl + Cl overflows 16 bits, and since low16 < 2^16,
//   (Yc * CY + C) >> 20 = (Yc * 18 + Ph + Ch + carry) >> 4,
// a sum that fits in int16 (-4133 .. 8585). The chroma terms are computed in
// 32 bits once per chroma sample and split into Ch, Cl.
#include "ColorMath.hpp"
#include "ConvertKernels.hpp"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define TE_HAVE_AVX2_KERNEL 1
#define TE_AVX2 __attribute__((target("avx2")))
#define TE_AVX2_INLINE __attribute__((target("avx2"), always_inline)) inline
#endif

namespace te::detail {

#ifdef TE_HAVE_AVX2_KERNEL
namespace {

constexpr int kCYHigh = color::kCY >> 16;   // 18
constexpr int kCYLow = color::kCY & 0xFFFF; // 40894
static_assert(kCYHigh * 65536 + kCYLow == color::kCY);

/// One channel's chroma term for 32 pixels (2 per chroma sample), as the
/// high and low 16 bits, pixels 0-15 and 16-31.
struct ChromaTerm {
    __m256i hiA, hiB, loA, loB;
};

/// 16 int32 chroma terms (samples 0-7 in a, 8-15 in b) -> ChromaTerm.
TE_AVX2_INLINE ChromaTerm split(__m256i a, __m256i b) {
    const __m256i mask = _mm256_set1_epi32(0xFFFF);
    // Pack to 16 bits in sample order (packs interleave the 128-bit lanes).
    const __m256i lo = _mm256_permute4x64_epi64(
        _mm256_packus_epi32(_mm256_and_si256(a, mask), _mm256_and_si256(b, mask)), 0xD8);
    const __m256i hi = _mm256_permute4x64_epi64(
        _mm256_packs_epi32(_mm256_srai_epi32(a, 16), _mm256_srai_epi32(b, 16)), 0xD8);
    // Each sample serves two neighbouring pixels.
    const __m256i loP0 = _mm256_permute4x64_epi64(lo, 0xD4),
                  loP1 = _mm256_permute4x64_epi64(lo, 0xFA);
    const __m256i hiP0 = _mm256_permute4x64_epi64(hi, 0xD4),
                  hiP1 = _mm256_permute4x64_epi64(hi, 0xFA);
    return {_mm256_unpacklo_epi16(hiP0, hiP0), _mm256_unpacklo_epi16(hiP1, hiP1),
            _mm256_unpacklo_epi16(loP0, loP0), _mm256_unpacklo_epi16(loP1, loP1)};
}

struct Chroma {
    ChromaTerm r, g, b;
};

TE_AVX2_INLINE __m256i mad(__m256i x, __m256i k, __m256i add) {
    return _mm256_add_epi32(_mm256_mullo_epi32(x, k), add);
}

/// Chroma terms of 16 samples given as bytes.
TE_AVX2_INLINE Chroma chroma(__m128i u8, __m128i v8) {
    const __m256i c128 = _mm256_set1_epi32(128), half = _mm256_set1_epi32(color::kHalf);
    const __m256i uA = _mm256_sub_epi32(_mm256_cvtepu8_epi32(u8), c128);
    const __m256i uB = _mm256_sub_epi32(_mm256_cvtepu8_epi32(_mm_srli_si128(u8, 8)), c128);
    const __m256i vA = _mm256_sub_epi32(_mm256_cvtepu8_epi32(v8), c128);
    const __m256i vB = _mm256_sub_epi32(_mm256_cvtepu8_epi32(_mm_srli_si128(v8, 8)), c128);
    const __m256i cvr = _mm256_set1_epi32(color::kCVR), cvg = _mm256_set1_epi32(color::kCVG);
    const __m256i cug = _mm256_set1_epi32(color::kCUG), cub = _mm256_set1_epi32(color::kCUB);
    Chroma c;
    c.r = split(mad(vA, cvr, half), mad(vB, cvr, half));
    c.g = split(mad(uA, cug, mad(vA, cvg, half)), mad(uB, cug, mad(vB, cvg, half)));
    c.b = split(mad(uA, cub, half), mad(uB, cub, half));
    return c;
}

/// Luma parts for 16 pixels: Pl and base = Yc * 18 + Ph + 1.
struct Luma {
    __m256i pl, base;
};
TE_AVX2_INLINE Luma luma(__m128i y8) {
    const __m256i yc = _mm256_subs_epu16(_mm256_cvtepu8_epi16(y8), _mm256_set1_epi16(16));
    const __m256i low = _mm256_set1_epi16(static_cast<short>(kCYLow));
    const __m256i ph = _mm256_mulhi_epu16(yc, low);
    const __m256i y18 = _mm256_mullo_epi16(yc, _mm256_set1_epi16(kCYHigh));
    return {_mm256_mullo_epi16(yc, low),
            _mm256_add_epi16(_mm256_add_epi16(y18, ph), _mm256_set1_epi16(1))};
}

/// (Yc * CY + C) >> 20 for 16 pixels, as int16.
TE_AVX2_INLINE __m256i channel16(const Luma& l, __m256i hi, __m256i lo) {
    const __m256i s = _mm256_add_epi16(l.pl, lo);
    const __m256i noCarry = _mm256_cmpeq_epi16(_mm256_max_epu16(s, l.pl), s); // -1 or 0
    return _mm256_srai_epi16(_mm256_add_epi16(_mm256_add_epi16(l.base, hi), noCarry), 4);
}

/// Two int16 vectors (pixels 0-15, 16-31) -> 32 saturated bytes in order.
TE_AVX2_INLINE __m256i bytes(__m256i a, __m256i b) {
    return _mm256_permute4x64_epi64(_mm256_packus_epi16(a, b), 0xD8);
}

/// Stores 32 pixels of channels c0 c1 c2 (+ alpha 255 when Channels == 4).
template <int Channels>
TE_AVX2_INLINE void store32(std::uint8_t* d, __m256i c0, __m256i c1, __m256i c2) {
    const __m256i c3 = _mm256_set1_epi8(static_cast<char>(0xFF));
    const __m256i lo01 = _mm256_unpacklo_epi8(c0, c1), hi01 = _mm256_unpackhi_epi8(c0, c1);
    const __m256i lo23 = _mm256_unpacklo_epi8(c2, c3), hi23 = _mm256_unpackhi_epi8(c2, c3);
    // Per 128-bit lane: p0 = pixels 0-3 | 16-19, p1 = 4-7 | 20-23, p2 = 8-11 | 24-27, p3 = 12-15 |
    // 28-31.
    const __m256i p0 = _mm256_unpacklo_epi16(lo01, lo23), p1 = _mm256_unpackhi_epi16(lo01, lo23);
    const __m256i p2 = _mm256_unpacklo_epi16(hi01, hi23), p3 = _mm256_unpackhi_epi16(hi01, hi23);
    if constexpr (Channels == 4) {
        auto* out = reinterpret_cast<__m256i*>(d);
        _mm256_storeu_si256(out, _mm256_permute2x128_si256(p0, p1, 0x20));
        _mm256_storeu_si256(out + 1, _mm256_permute2x128_si256(p2, p3, 0x20));
        _mm256_storeu_si256(out + 2, _mm256_permute2x128_si256(p0, p1, 0x31));
        _mm256_storeu_si256(out + 3, _mm256_permute2x128_si256(p2, p3, 0x31));
    } else {
        // Drop every fourth byte: 12 useful bytes per 4 pixels, stitched
        // into 16-byte stores.
        const __m256i m = _mm256_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1,
                                           0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1);
        const __m256i q[4] = {_mm256_shuffle_epi8(p0, m), _mm256_shuffle_epi8(p1, m),
                              _mm256_shuffle_epi8(p2, m), _mm256_shuffle_epi8(p3, m)};
        for (int half = 0; half < 2; ++half) {
            __m128i a, b, c, e;
            if (half == 0) {
                a = _mm256_castsi256_si128(q[0]), b = _mm256_castsi256_si128(q[1]);
                c = _mm256_castsi256_si128(q[2]), e = _mm256_castsi256_si128(q[3]);
            } else {
                a = _mm256_extracti128_si256(q[0], 1), b = _mm256_extracti128_si256(q[1], 1);
                c = _mm256_extracti128_si256(q[2], 1), e = _mm256_extracti128_si256(q[3], 1);
            }
            auto* out = reinterpret_cast<__m128i*>(d + 48 * half);
            _mm_storeu_si128(out, _mm_or_si128(a, _mm_slli_si128(b, 12)));
            _mm_storeu_si128(out + 1, _mm_or_si128(_mm_srli_si128(b, 4), _mm_slli_si128(c, 8)));
            _mm_storeu_si128(out + 2, _mm_or_si128(_mm_srli_si128(c, 8), _mm_slli_si128(e, 4)));
        }
    }
}

template <int CStep, int Channels, bool Bgr>
TE_AVX2 int rowPair(const std::uint8_t* y0, const std::uint8_t* y1, const std::uint8_t* u,
                    const std::uint8_t* v, std::uint8_t* d0, std::uint8_t* d1, int width) {
    const int n = width & ~31;
    // Within each 128-bit lane: even bytes to the low half, odd to the high.
    const __m256i split = _mm256_setr_epi8(0, 2, 4, 6, 8, 10, 12, 14, 1, 3, 5, 7, 9, 11, 13, 15, 0,
                                           2, 4, 6, 8, 10, 12, 14, 1, 3, 5, 7, 9, 11, 13, 15);
    const bool vFirst = v < u;
    const std::uint8_t* uv = vFirst ? v : u;
    for (int x = 0; x < n; x += 32) {
        __m128i u8, v8;
        if constexpr (CStep == 2) {
            const __m256i c = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(uv + x));
            // qwords [even 0-7, odd 0-7, even 8-15, odd 8-15] -> [even 0-15, odd 0-15]
            const __m256i t = _mm256_permute4x64_epi64(_mm256_shuffle_epi8(c, split), 0xD8);
            const __m128i even = _mm256_castsi256_si128(t), odd = _mm256_extracti128_si256(t, 1);
            u8 = vFirst ? odd : even;
            v8 = vFirst ? even : odd;
        } else {
            u8 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(u + x / 2));
            v8 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(v + x / 2));
        }
        const Chroma c = chroma(u8, v8);
        const std::uint8_t* ys[2] = {y0, y1};
        std::uint8_t* ds[2] = {d0, d1};
        for (int row = 0; row < 2; ++row) {
            const Luma a = luma(_mm_loadu_si128(reinterpret_cast<const __m128i*>(ys[row] + x)));
            const Luma b =
                luma(_mm_loadu_si128(reinterpret_cast<const __m128i*>(ys[row] + x + 16)));
            const __m256i r = bytes(channel16(a, c.r.hiA, c.r.loA), channel16(b, c.r.hiB, c.r.loB));
            const __m256i g = bytes(channel16(a, c.g.hiA, c.g.loA), channel16(b, c.g.hiB, c.g.loB));
            const __m256i bl =
                bytes(channel16(a, c.b.hiA, c.b.loA), channel16(b, c.b.hiB, c.b.loB));
            if constexpr (Bgr)
                store32<Channels>(ds[row] + x * Channels, bl, g, r);
            else
                store32<Channels>(ds[row] + x * Channels, r, g, bl);
        }
    }
    return n;
}

} // namespace

bool avx2Available() {
    static const bool yes = __builtin_cpu_supports("avx2");
    return yes;
}

int yuv420RowPairAvx2(const std::uint8_t* y0, const std::uint8_t* y1, const std::uint8_t* u,
                      const std::uint8_t* v, int cStep, std::uint8_t* d0, std::uint8_t* d1,
                      int width, PackedTarget t) {
    const int key = (cStep == 2 ? 4 : 0) | (t.channels == 4 ? 2 : 0) | (t.bgr ? 1 : 0);
    switch (key) {
    case 0:
        return rowPair<1, 3, false>(y0, y1, u, v, d0, d1, width);
    case 1:
        return rowPair<1, 3, true>(y0, y1, u, v, d0, d1, width);
    case 2:
        return rowPair<1, 4, false>(y0, y1, u, v, d0, d1, width);
    case 3:
        return rowPair<1, 4, true>(y0, y1, u, v, d0, d1, width);
    case 4:
        return rowPair<2, 3, false>(y0, y1, u, v, d0, d1, width);
    case 5:
        return rowPair<2, 3, true>(y0, y1, u, v, d0, d1, width);
    case 6:
        return rowPair<2, 4, false>(y0, y1, u, v, d0, d1, width);
    default:
        return rowPair<2, 4, true>(y0, y1, u, v, d0, d1, width);
    }
}

#else

bool avx2Available() {
    return false;
}
int yuv420RowPairAvx2(const std::uint8_t*, const std::uint8_t*, const std::uint8_t*,
                      const std::uint8_t*, int, std::uint8_t*, std::uint8_t*, int, PackedTarget) {
    return 0;
}

#endif

} // namespace te::detail
