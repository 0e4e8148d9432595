// AVX-512 (F + BW) kernel for 4:2:0 -> RGB/BGR/RGBA/BGRA: the AVX2 kernel's
// exact 16-bit scheme (see ConvertAvx2.cpp) on 64 pixels per row and
// iteration, with AVX-512's unsigned compares and masked adds for the carry.
// Used when the CPU has AVX-512BW; the tests compare it with the reference
// for every format and exhaustively for every (Y, U, V).
#include "ColorMath.hpp"
#include "ConvertKernels.hpp"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
// GCC 12's AVX-512 intrinsics start from _mm512_undefined_*() and trip its
// own -Wmaybe-uninitialized (a known false positive in its headers).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
#include <immintrin.h>
#define TE_HAVE_AVX512_KERNEL 1
#define TE_AVX512 __attribute__((target("avx512f,avx512bw")))
#define TE_AVX512_INLINE __attribute__((target("avx512f,avx512bw"), always_inline)) inline
#endif

namespace te::detail {

#ifdef TE_HAVE_AVX512_KERNEL
namespace {

constexpr int kCYHigh = color::kCY >> 16;   // 18
constexpr int kCYLow = color::kCY & 0xFFFF; // 40894

/// Puts the qwords of per-128-bit-lane pack results back in order.
TE_AVX512_INLINE __m512i laneOrder(__m512i v) {
    return _mm512_permutexvar_epi64(_mm512_setr_epi64(0, 2, 4, 6, 1, 3, 5, 7), v);
}

/// One channel's chroma term for 64 pixels, high and low 16 bits, pixels 0-31 and 32-63.
struct ChromaTerm {
    __m512i hiA, hiB, loA, loB;
};

TE_AVX512_INLINE ChromaTerm split(__m512i a, __m512i b) {
    const __m512i mask = _mm512_set1_epi32(0xFFFF);
    const __m512i lo =
        laneOrder(_mm512_packus_epi32(_mm512_and_si512(a, mask), _mm512_and_si512(b, mask)));
    const __m512i hi =
        laneOrder(_mm512_packs_epi32(_mm512_srai_epi32(a, 16), _mm512_srai_epi32(b, 16)));
    // Each of the 32 samples serves two neighbouring pixels.
    const __m512i dupA = _mm512_set_epi16(15, 15, 14, 14, 13, 13, 12, 12, 11, 11, 10, 10, 9, 9, 8,
                                          8, 7, 7, 6, 6, 5, 5, 4, 4, 3, 3, 2, 2, 1, 1, 0, 0);
    const __m512i dupB = _mm512_add_epi16(dupA, _mm512_set1_epi16(16));
    return {_mm512_permutexvar_epi16(dupA, hi), _mm512_permutexvar_epi16(dupB, hi),
            _mm512_permutexvar_epi16(dupA, lo), _mm512_permutexvar_epi16(dupB, lo)};
}

struct Chroma {
    ChromaTerm r, g, b;
};

TE_AVX512_INLINE __m512i mad(__m512i x, __m512i k, __m512i add) {
    return _mm512_add_epi32(_mm512_mullo_epi32(x, k), add);
}

/// Chroma terms of 32 samples given as bytes.
TE_AVX512_INLINE Chroma chroma(__m256i u8, __m256i v8) {
    const __m512i c128 = _mm512_set1_epi32(128), half = _mm512_set1_epi32(color::kHalf);
    const __m512i uA = _mm512_sub_epi32(_mm512_cvtepu8_epi32(_mm256_castsi256_si128(u8)), c128);
    const __m512i uB =
        _mm512_sub_epi32(_mm512_cvtepu8_epi32(_mm256_extracti128_si256(u8, 1)), c128);
    const __m512i vA = _mm512_sub_epi32(_mm512_cvtepu8_epi32(_mm256_castsi256_si128(v8)), c128);
    const __m512i vB =
        _mm512_sub_epi32(_mm512_cvtepu8_epi32(_mm256_extracti128_si256(v8, 1)), c128);
    const __m512i cvr = _mm512_set1_epi32(color::kCVR), cvg = _mm512_set1_epi32(color::kCVG);
    const __m512i cug = _mm512_set1_epi32(color::kCUG), cub = _mm512_set1_epi32(color::kCUB);
    Chroma c;
    c.r = split(mad(vA, cvr, half), mad(vB, cvr, half));
    c.g = split(mad(uA, cug, mad(vA, cvg, half)), mad(uB, cug, mad(vB, cvg, half)));
    c.b = split(mad(uA, cub, half), mad(uB, cub, half));
    return c;
}

/// Luma parts of 32 pixels: Pl and Yc * 18 + Ph.
struct Luma {
    __m512i pl, base;
};
TE_AVX512_INLINE Luma luma(__m256i y8) {
    const __m512i yc = _mm512_subs_epu16(_mm512_cvtepu8_epi16(y8), _mm512_set1_epi16(16));
    const __m512i low = _mm512_set1_epi16(static_cast<short>(kCYLow));
    return {_mm512_mullo_epi16(yc, low),
            _mm512_add_epi16(_mm512_mullo_epi16(yc, _mm512_set1_epi16(kCYHigh)),
                             _mm512_mulhi_epu16(yc, low))};
}

/// (Yc * CY + C) >> 20 for 32 pixels, as int16.
TE_AVX512_INLINE __m512i channel16(const Luma& l, __m512i hi, __m512i lo) {
    const __m512i s = _mm512_add_epi16(l.pl, lo);
    const __mmask32 carry = _mm512_cmplt_epu16_mask(s, l.pl);
    const __m512i t = _mm512_add_epi16(l.base, hi);
    return _mm512_srai_epi16(_mm512_mask_add_epi16(t, carry, t, _mm512_set1_epi16(1)), 4);
}

/// Two int16 vectors (pixels 0-31, 32-63) -> 64 saturated bytes in order.
TE_AVX512_INLINE __m512i bytes(__m512i a, __m512i b) {
    return laneOrder(_mm512_packus_epi16(a, b));
}

/// Stores 64 pixels of channels c0 c1 c2 (+ alpha 255 when Channels == 4).
template <int Channels>
TE_AVX512_INLINE void store64(std::uint8_t* d, __m512i c0, __m512i c1, __m512i c2) {
    const __m512i c3 = _mm512_set1_epi8(static_cast<char>(0xFF));
    const __m512i lo01 = _mm512_unpacklo_epi8(c0, c1), hi01 = _mm512_unpackhi_epi8(c0, c1);
    const __m512i lo23 = _mm512_unpacklo_epi8(c2, c3), hi23 = _mm512_unpackhi_epi8(c2, c3);
    // 128-bit lane k of p0..p3 holds pixels 16k+0..3, +4..7, +8..11, +12..15.
    const __m512i p0 = _mm512_unpacklo_epi16(lo01, lo23), p1 = _mm512_unpackhi_epi16(lo01, lo23);
    const __m512i p2 = _mm512_unpacklo_epi16(hi01, hi23), p3 = _mm512_unpackhi_epi16(hi01, hi23);
    if constexpr (Channels == 4) {
        const __m512i x01 = _mm512_shuffle_i64x2(p0, p1, 0x44),
                      y01 = _mm512_shuffle_i64x2(p2, p3, 0x44);
        const __m512i x23 = _mm512_shuffle_i64x2(p0, p1, 0xEE),
                      y23 = _mm512_shuffle_i64x2(p2, p3, 0xEE);
        _mm512_storeu_si512(d, _mm512_shuffle_i64x2(x01, y01, 0x88));
        _mm512_storeu_si512(d + 64, _mm512_shuffle_i64x2(x01, y01, 0xDD));
        _mm512_storeu_si512(d + 128, _mm512_shuffle_i64x2(x23, y23, 0x88));
        _mm512_storeu_si512(d + 192, _mm512_shuffle_i64x2(x23, y23, 0xDD));
    } else {
        // Drop every fourth byte: 12 useful bytes per 4 pixels, stitched
        // into 16-byte stores, 16 pixels (48 bytes) per 128-bit lane.
        const __m512i m = _mm512_broadcast_i32x4(
            _mm_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1));
        const __m512i q0 = _mm512_shuffle_epi8(p0, m), q1 = _mm512_shuffle_epi8(p1, m);
        const __m512i q2 = _mm512_shuffle_epi8(p2, m), q3 = _mm512_shuffle_epi8(p3, m);
        const __m128i a[4] = {_mm512_extracti32x4_epi32(q0, 0), _mm512_extracti32x4_epi32(q0, 1),
                              _mm512_extracti32x4_epi32(q0, 2), _mm512_extracti32x4_epi32(q0, 3)};
        const __m128i b[4] = {_mm512_extracti32x4_epi32(q1, 0), _mm512_extracti32x4_epi32(q1, 1),
                              _mm512_extracti32x4_epi32(q1, 2), _mm512_extracti32x4_epi32(q1, 3)};
        const __m128i c[4] = {_mm512_extracti32x4_epi32(q2, 0), _mm512_extracti32x4_epi32(q2, 1),
                              _mm512_extracti32x4_epi32(q2, 2), _mm512_extracti32x4_epi32(q2, 3)};
        const __m128i e[4] = {_mm512_extracti32x4_epi32(q3, 0), _mm512_extracti32x4_epi32(q3, 1),
                              _mm512_extracti32x4_epi32(q3, 2), _mm512_extracti32x4_epi32(q3, 3)};
        for (int k = 0; k < 4; ++k) {
            auto* out = reinterpret_cast<__m128i*>(d + 48 * k);
            _mm_storeu_si128(out, _mm_or_si128(a[k], _mm_slli_si128(b[k], 12)));
            _mm_storeu_si128(out + 1,
                             _mm_or_si128(_mm_srli_si128(b[k], 4), _mm_slli_si128(c[k], 8)));
            _mm_storeu_si128(out + 2,
                             _mm_or_si128(_mm_srli_si128(c[k], 8), _mm_slli_si128(e[k], 4)));
        }
    }
}

template <int CStep, int Channels, bool Bgr>
TE_AVX512 int rowPair(const std::uint8_t* y0, const std::uint8_t* y1, const std::uint8_t* u,
                      const std::uint8_t* v, std::uint8_t* d0, std::uint8_t* d1, int width) {
    const int n = width & ~63;
    // Within each 128-bit lane: even bytes to the low half, odd to the high.
    const __m512i split =
        _mm512_broadcast_i32x4(_mm_setr_epi8(0, 2, 4, 6, 8, 10, 12, 14, 1, 3, 5, 7, 9, 11, 13, 15));
    const bool vFirst = v < u;
    const std::uint8_t* uv = vFirst ? v : u;
    for (int x = 0; x < n; x += 64) {
        __m256i u8, v8;
        if constexpr (CStep == 2) {
            const __m512i c = _mm512_loadu_si512(uv + x);
            const __m512i t = laneOrder(_mm512_shuffle_epi8(c, split)); // [even 0-31 | odd 0-31]
            const __m256i even = _mm512_castsi512_si256(t);
            const __m256i odd = _mm512_extracti64x4_epi64(t, 1);
            u8 = vFirst ? odd : even;
            v8 = vFirst ? even : odd;
        } else {
            u8 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(u + x / 2));
            v8 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(v + x / 2));
        }
        const Chroma c = chroma(u8, v8);
        const std::uint8_t* ys[2] = {y0, y1};
        std::uint8_t* ds[2] = {d0, d1};
        for (int row = 0; row < 2; ++row) {
            const Luma a = luma(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(ys[row] + x)));
            const Luma b =
                luma(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(ys[row] + x + 32)));
            const __m512i r = bytes(channel16(a, c.r.hiA, c.r.loA), channel16(b, c.r.hiB, c.r.loB));
            const __m512i g = bytes(channel16(a, c.g.hiA, c.g.loA), channel16(b, c.g.hiB, c.g.loB));
            const __m512i bl =
                bytes(channel16(a, c.b.hiA, c.b.loA), channel16(b, c.b.hiB, c.b.loB));
            if constexpr (Bgr)
                store64<Channels>(ds[row] + x * Channels, bl, g, r);
            else
                store64<Channels>(ds[row] + x * Channels, r, g, bl);
        }
    }
    return n;
}

} // namespace

bool avx512Available() {
    static const bool yes = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw");
    return yes;
}

int yuv420RowPairAvx512(const std::uint8_t* y0, const std::uint8_t* y1, const std::uint8_t* u,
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

bool avx512Available() {
    return false;
}
int yuv420RowPairAvx512(const std::uint8_t*, const std::uint8_t*, const std::uint8_t*,
                        const std::uint8_t*, int, std::uint8_t*, std::uint8_t*, int, PackedTarget) {
    return 0;
}

#endif

} // namespace te::detail
