// Fixed-point colour maths shared by every conversion path (private).
// The constants are OpenCV 4.6's (modules/imgproc/src/color_yuv.simd.hpp and
// color_rgb.simd.hpp), so results equal cv::cvtColor bit for bit.
#pragma once

#include <algorithm>
#include <cstdint>

namespace te::color {

// YUV -> RGB, BT.601 limited range, 20 fractional bits.
inline constexpr int kShift = 20;
inline constexpr int kHalf = 1 << (kShift - 1);
inline constexpr int kCY = 1220542;  // 1.164 * 2^20
inline constexpr int kCUB = 2116026; // 2.018
inline constexpr int kCUG = -409993; // -0.391
inline constexpr int kCVG = -852492; // -0.813
inline constexpr int kCVR = 1673527; // 1.596

// RGB -> YUV, BT.601 limited range, 20 fractional bits.
inline constexpr int kCRY = 269484, kCGY = 528482, kCBY = 102760;
inline constexpr int kCRU = -155188, kCGU = -305135, kCBU = 460324;
inline constexpr int kCGV = -385875, kCBV = -74448; // CRV == CBU

// RGB -> GRAY, 15 fractional bits (OpenCV's RY15, GY15, BY15).
inline constexpr int kGrayShift = 15;
inline constexpr int kGR = 9798, kGG = 19235, kGB = 3735;

inline std::uint8_t sat8(int v) {
    return static_cast<std::uint8_t>(std::clamp(v, 0, 255));
}

struct Rgb {
    std::uint8_t r, g, b;
};

/// The per-pixel definition of YUV -> RGB.
inline Rgb yuvToRgb(int y, int u, int v) {
    const int yy = std::max(0, y - 16) * kCY;
    const int uu = u - 128, vv = v - 128;
    return {sat8((yy + kHalf + kCVR * vv) >> kShift),
            sat8((yy + kHalf + kCVG * vv + kCUG * uu) >> kShift),
            sat8((yy + kHalf + kCUB * uu) >> kShift)};
}

inline std::uint8_t rgbToGray(int r, int g, int b) {
    return static_cast<std::uint8_t>((r * kGR + g * kGG + b * kGB + (1 << (kGrayShift - 1))) >>
                                     kGrayShift);
}

inline std::uint8_t rgbToY(int r, int g, int b) {
    return sat8((kCRY * r + kCGY * g + kCBY * b + kHalf + (16 << kShift)) >> kShift);
}
inline std::uint8_t rgbToU(int r, int g, int b) {
    return sat8((kCRU * r + kCGU * g + kCBU * b + kHalf + (128 << kShift)) >> kShift);
}
inline std::uint8_t rgbToV(int r, int g, int b) {
    return sat8((kCBU * r + kCGV * g + kCBV * b + kHalf + (128 << kShift)) >> kShift);
}

} // namespace te::color
