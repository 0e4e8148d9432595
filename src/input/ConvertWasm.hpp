// Packed colour -> grey with WebAssembly SIMD (private; the WASM SIMD build's
// fast path). OpenCV's cvtColor deinterleaves three channels with loads that
// WASM SIMD emulates by shuffles: 3.2 ms of a 1920x1080 BGR frame in
// Chromium, a third of the simd-mt tracker's time (docs/web.md). Here each
// four pixels are one 16-byte load and two constant shuffles into 16-bit
// (B, G) and (R, 0) pairs, and two dot products give ColorMath.hpp's sum.
#pragma once

#include "ColorMath.hpp"

#include <cstdint>

#if defined(__wasm_simd128__)
#include <wasm_simd128.h>

namespace te::detail {

// Byte k of pixel p within a load. In the shuffles below, index 16 is a byte
// of the zero vector (their second operand): the high byte of each lane.
#define TE_PX(p, k) ((p)*C + (k))

/// Grey of pixels [0, n) of a packed row with channels C and channel
/// offsets R, G, B; returns n (a multiple of 16 that the loads stay within
/// the row for). The rest is left to the caller's per-pixel loop.
template <int C, int R, int G, int B>
int packedToGraySimd(const std::uint8_t* s, std::uint8_t* d, int w) {
    static_assert(C == 3 || C == 4);
    const v128_t zero = wasm_i32x4_splat(0);
    const v128_t bg = wasm_i32x4_splat((color::kGG << 16) | color::kGB); // (B, G) lanes
    const v128_t r0 = wasm_i32x4_splat(color::kGR);                      // (R, 0) lanes
    const v128_t half = wasm_i32x4_splat(1 << (color::kGrayShift - 1));
    // Four pixels: 12 or 16 bytes of one load.
    const auto four = [&](const std::uint8_t* p) {
        const v128_t v = wasm_v128_load(p);
        const v128_t pairsBG = wasm_i8x16_shuffle(
            v, zero, TE_PX(0, B), 16, TE_PX(0, G), 16, TE_PX(1, B), 16, TE_PX(1, G), 16,
            TE_PX(2, B), 16, TE_PX(2, G), 16, TE_PX(3, B), 16, TE_PX(3, G), 16);
        const v128_t pairsR0 =
            wasm_i8x16_shuffle(v, zero, TE_PX(0, R), 16, 16, 16, TE_PX(1, R), 16, 16, 16,
                               TE_PX(2, R), 16, 16, 16, TE_PX(3, R), 16, 16, 16);
        const v128_t sum =
            wasm_i32x4_add(wasm_i32x4_dot_i16x8(pairsBG, bg), wasm_i32x4_dot_i16x8(pairsR0, r0));
        return wasm_u32x4_shr(wasm_i32x4_add(sum, half), color::kGrayShift);
    };
    int x = 0;
    // The last load of 16 pixels starts at byte 12 C and reads 16 bytes.
    for (; (x + 12) * C + 16 <= w * C; x += 16) {
        const std::uint8_t* p = s + x * C;
        const v128_t a = wasm_i16x8_narrow_i32x4(four(p), four(p + 4 * C));
        const v128_t b = wasm_i16x8_narrow_i32x4(four(p + 8 * C), four(p + 12 * C));
        wasm_v128_store(d + x, wasm_u8x16_narrow_i16x8(a, b));
    }
    return x;
}

#undef TE_PX

} // namespace te::detail

#endif
