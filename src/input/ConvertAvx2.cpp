// AVX2 kernel for 4:2:0 -> RGB/BGR/RGBA/BGRA. Same integer maths as
// ColorMath.hpp in 32-bit lanes (vpmulld), so it is exact, not approximate:
// the tests compare it with the scalar reference byte for byte.
#include "ColorMath.hpp"
#include "ConvertKernels.hpp"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define TE_HAVE_AVX2_KERNEL 1
#define TE_AVX2 __attribute__((target("avx2")))
#endif

namespace te::detail {

#ifdef TE_HAVE_AVX2_KERNEL
namespace {

struct Chroma {
    __m256i rLo, rHi, gLo, gHi, bLo, bHi; // per-pixel chroma terms, pixels 0-7 and 8-15
};

TE_AVX2 inline Chroma chromaTerms(__m128i u8, __m128i v8) {
    const __m256i c128 = _mm256_set1_epi32(128);
    const __m256i half = _mm256_set1_epi32(color::kHalf);
    const __m256i uu = _mm256_sub_epi32(_mm256_cvtepu8_epi32(u8), c128);
    const __m256i vv = _mm256_sub_epi32(_mm256_cvtepu8_epi32(v8), c128);
    const __m256i r =
        _mm256_add_epi32(_mm256_mullo_epi32(vv, _mm256_set1_epi32(color::kCVR)), half);
    const __m256i g =
        _mm256_add_epi32(_mm256_add_epi32(_mm256_mullo_epi32(vv, _mm256_set1_epi32(color::kCVG)),
                                          _mm256_mullo_epi32(uu, _mm256_set1_epi32(color::kCUG))),
                         half);
    const __m256i b =
        _mm256_add_epi32(_mm256_mullo_epi32(uu, _mm256_set1_epi32(color::kCUB)), half);
    // Each chroma sample serves two neighbouring pixels.
    const __m256i lo = _mm256_setr_epi32(0, 0, 1, 1, 2, 2, 3, 3);
    const __m256i hi = _mm256_setr_epi32(4, 4, 5, 5, 6, 6, 7, 7);
    return {_mm256_permutevar8x32_epi32(r, lo), _mm256_permutevar8x32_epi32(r, hi),
            _mm256_permutevar8x32_epi32(g, lo), _mm256_permutevar8x32_epi32(g, hi),
            _mm256_permutevar8x32_epi32(b, lo), _mm256_permutevar8x32_epi32(b, hi)};
}

/// max(0, Y - 16) * CY for 16 pixels, as two vectors of 8.
TE_AVX2 inline void lumaTerms(__m128i y8, __m256i& lo, __m256i& hi) {
    const __m256i c16 = _mm256_set1_epi32(16);
    const __m256i zero = _mm256_setzero_si256();
    const __m256i cy = _mm256_set1_epi32(color::kCY);
    lo = _mm256_mullo_epi32(_mm256_max_epi32(_mm256_sub_epi32(_mm256_cvtepu8_epi32(y8), c16), zero),
                            cy);
    hi = _mm256_mullo_epi32(
        _mm256_max_epi32(_mm256_sub_epi32(_mm256_cvtepu8_epi32(_mm_srli_si128(y8, 8)), c16), zero),
        cy);
}

/// (y + c) >> 20 for 16 pixels, saturated to bytes in pixel order.
TE_AVX2 inline __m128i channel(__m256i yLo, __m256i yHi, __m256i cLo, __m256i cHi) {
    const __m256i a = _mm256_srai_epi32(_mm256_add_epi32(yLo, cLo), color::kShift);
    const __m256i b = _mm256_srai_epi32(_mm256_add_epi32(yHi, cHi), color::kShift);
    const __m256i s16 = _mm256_permute4x64_epi64(_mm256_packs_epi32(a, b), 0xD8);
    return _mm_packus_epi16(_mm256_castsi256_si128(s16), _mm256_extracti128_si256(s16, 1));
}

template <int Channels>
TE_AVX2 inline void store(std::uint8_t* d, __m128i c0, __m128i c1, __m128i c2) {
    const __m128i c3 = _mm_set1_epi8(static_cast<char>(0xFF));
    const __m128i lo01 = _mm_unpacklo_epi8(c0, c1), hi01 = _mm_unpackhi_epi8(c0, c1);
    const __m128i lo23 = _mm_unpacklo_epi8(c2, c3), hi23 = _mm_unpackhi_epi8(c2, c3);
    const __m128i p0 = _mm_unpacklo_epi16(lo01, lo23), p1 = _mm_unpackhi_epi16(lo01, lo23);
    const __m128i p2 = _mm_unpacklo_epi16(hi01, hi23), p3 = _mm_unpackhi_epi16(hi01, hi23);
    if constexpr (Channels == 4) {
        _mm_storeu_si128(reinterpret_cast<__m128i*>(d), p0);
        _mm_storeu_si128(reinterpret_cast<__m128i*>(d + 16), p1);
        _mm_storeu_si128(reinterpret_cast<__m128i*>(d + 32), p2);
        _mm_storeu_si128(reinterpret_cast<__m128i*>(d + 48), p3);
    } else {
        // Drop every fourth byte: 4 x 12 bytes, stitched into 3 x 16.
        const __m128i m = _mm_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1);
        const __m128i q0 = _mm_shuffle_epi8(p0, m), q1 = _mm_shuffle_epi8(p1, m);
        const __m128i q2 = _mm_shuffle_epi8(p2, m), q3 = _mm_shuffle_epi8(p3, m);
        _mm_storeu_si128(reinterpret_cast<__m128i*>(d), _mm_or_si128(q0, _mm_slli_si128(q1, 12)));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(d + 16),
                         _mm_or_si128(_mm_srli_si128(q1, 4), _mm_slli_si128(q2, 8)));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(d + 32),
                         _mm_or_si128(_mm_srli_si128(q2, 8), _mm_slli_si128(q3, 4)));
    }
}

template <int CStep, int Channels, bool Bgr>
TE_AVX2 int rowPair(const std::uint8_t* y0, const std::uint8_t* y1, const std::uint8_t* u,
                    const std::uint8_t* v, std::uint8_t* d0, std::uint8_t* d1, int width) {
    const int n = width & ~15;
    const __m128i even = _mm_setr_epi8(0, 2, 4, 6, 8, 10, 12, 14, -1, -1, -1, -1, -1, -1, -1, -1);
    const __m128i odd = _mm_setr_epi8(1, 3, 5, 7, 9, 11, 13, 15, -1, -1, -1, -1, -1, -1, -1, -1);
    const bool vFirst = v < u;
    const std::uint8_t* uv = vFirst ? v : u;
    for (int x = 0; x < n; x += 16) {
        __m128i u8, v8;
        if constexpr (CStep == 2) {
            const __m128i c = _mm_loadu_si128(reinterpret_cast<const __m128i*>(uv + x));
            const __m128i e = _mm_shuffle_epi8(c, even), o = _mm_shuffle_epi8(c, odd);
            u8 = vFirst ? o : e;
            v8 = vFirst ? e : o;
        } else {
            u8 = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(u + x / 2));
            v8 = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(v + x / 2));
        }
        const Chroma c = chromaTerms(u8, v8);
        const std::uint8_t* ys[2] = {y0, y1};
        std::uint8_t* ds[2] = {d0, d1};
        for (int row = 0; row < 2; ++row) {
            __m256i lo, hi;
            lumaTerms(_mm_loadu_si128(reinterpret_cast<const __m128i*>(ys[row] + x)), lo, hi);
            const __m128i r = channel(lo, hi, c.rLo, c.rHi);
            const __m128i g = channel(lo, hi, c.gLo, c.gHi);
            const __m128i b = channel(lo, hi, c.bLo, c.bHi);
            if constexpr (Bgr)
                store<Channels>(ds[row] + x * Channels, b, g, r);
            else
                store<Channels>(ds[row] + x * Channels, r, g, b);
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
