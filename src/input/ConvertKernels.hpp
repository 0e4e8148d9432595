// Row kernels of the fast conversion path (private).
#pragma once

#include <cstdint>

namespace te::detail {

/// Destination of a 4:2:0 row-pair kernel.
struct PackedTarget {
    int channels; // 3 or 4
    bool bgr;     // B first (BGR, BGRA) instead of R first
};

/// Converts pixels [0, n) of two image rows sharing one chroma row, where
/// n is the largest multiple of 16 with the row width; returns n. `u`/`v`
/// point at the row's first chroma samples, `cStep` is 1 (planar) or 2
/// (interleaved). Only callable when avx2Available().
int yuv420RowPairAvx2(const std::uint8_t* y0, const std::uint8_t* y1, const std::uint8_t* u,
                      const std::uint8_t* v, int cStep, std::uint8_t* d0, std::uint8_t* d1,
                      int width, PackedTarget target);
bool avx2Available();
/// The same with AVX-512 (F, BW), 64 pixels at a time; only callable when
/// avx512Available().
int yuv420RowPairAvx512(const std::uint8_t* y0, const std::uint8_t* y1, const std::uint8_t* u,
                        const std::uint8_t* v, int cStep, std::uint8_t* d0, std::uint8_t* d1,
                        int width, PackedTarget target);
bool avx512Available();

} // namespace te::detail
