// PixelConversion: conversion between the pixel formats of Frame.hpp on the
// CPU, in three implementations that produce identical bytes:
//
//  - convertFrameReference(): scalar, one pixel at a time — the definition;
//  - convertFrame(): the fast single-thread path (AVX-512 or AVX2 kernels for
//    the 4:2:0 formats when the CPU has them, portable loops otherwise);
//  - ParallelConverter (ParallelConverter.hpp): the fast path split over a
//    persistent pool of threads.
//
// Colour maths, chosen to match OpenCV 4.6 bit for bit (the tests compare
// with cv::cvtColor for every format):
//  - YUV -> RGB: BT.601 limited range ("TV" range, Y 16..235, UV 16..240) in
//    OpenCV's 20-bit fixed point: R = (1.164 (Y-16) + 1.596 (V-128)),
//    G = 1.164 (Y-16) - 0.391 (U-128) - 0.813 (V-128), B = 1.164 (Y-16) +
//    2.018 (U-128), i.e. COLOR_YUV2RGB_NV21 / _NV12 / _I420 / _YUYV.
//  - RGB -> GRAY: 0.299 R + 0.587 G + 0.114 B in 15-bit fixed point (COLOR_BGR2GRAY).
//  - YUV -> GRAY: the Y plane as it is (COLOR_YUV2GRAY_*).
//  - GRAY -> RGB(A): replicated. Alpha is copied from a source that has it
//    (BGRA, RGBA), 255 otherwise.
//  - RGB -> YUV (synthetic YUV frames, tests): BT.601 limited range with
//    OpenCV's RGB2YUV coefficients; 4:2:0 and 4:2:2 chroma is computed from
//    the rounded mean RGB of the 2x2 (or 2x1) block. Encoding has one
//    implementation, used by every path.
//
// Any format converts to any other. Destination buffers are reused: dst.pixels
// is reallocated only when its shape or type differs (so a loop that
// converts into the same Frame allocates nothing after the first frame).
// dst receives src's metadata (index, timestamps, origin, truth).
//
//   te::Frame rgba;
//   te::convertFrame(nv21Frame, te::PixelFormat::RGBA, rgba);
#pragma once

#include <thirdeye/input/Frame.hpp>

namespace te {

/// Fast single-thread conversion.
void convertFrame(const Frame& src, PixelFormat to, Frame& dst);
/// Scalar reference conversion (slow; the definition the others match).
void convertFrameReference(const Frame& src, PixelFormat to, Frame& dst);

/// Throws te::Error (naming frame.origin) unless frame.pixels has the shape
/// and type that frame.format and frame.size need.
void checkFrame(const Frame& frame);

/// A Frame of `size` in `format` with storage allocated (contents undefined).
Frame makeFrame(PixelFormat format, cv::Size size);

/// Which kernels convertFrame uses for 4:2:0 input: "avx512", "avx2" or "portable".
const char* conversionBackend();

namespace detail {
/// Converts rows [rowBegin, rowEnd) of the image (even bounds for 4:2:0
/// sources) from src into dst, whose storage must already have the right
/// shape. Only for destinations BGR, RGB, BGRA, RGBA and GRAY. The building
/// block of convertFrame (whole image) and ParallelConverter (bands).
void convertRows(const Frame& src, Frame& dst, int rowBegin, int rowEnd);
/// Which 4:2:0 kernels to use: Auto picks the best the CPU has; the others
/// force one (falling back to Portable when the CPU lacks it), so tests and
/// benchmarks can compare them. Returns the previous choice.
enum class ConversionKernel { Auto, Avx512, Avx2, Portable };
ConversionKernel setConversionKernel(ConversionKernel kernel);
/// Whether this CPU (and build) can run `kernel`.
bool conversionKernelAvailable(ConversionKernel kernel);
} // namespace detail

} // namespace te
