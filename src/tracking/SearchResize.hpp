// SearchResize: the fast search's downscale, cv::resize(src, dst, size)
// with INTER_LINEAR on 8-bit grey, to the byte. OpenCV 4.6 computes its
// horizontal pass with a gather of source pixel pairs (v_lut_pairs), which
// WebAssembly SIMD has no instruction for: at 1280x720 (search scale 0.75)
// that pass was the largest item of the WASM tracker's profile (16 % of
// track(), docs/web.md). Here the pairs of eight outputs are picked from one
// 16-byte load with a byte shuffle whose pattern is computed once per size.
// Only the WASM SIMD build uses it; elsewhere it calls cv::resize (natively
// OpenCV's AVX2 and threads are faster than this), and `own` is there so that
// the tests can compare it with OpenCV on both.
//
//   te::LinearResize resize;
//   resize(gray, search, cv::Size(960, 540)); // the same bytes as cv::resize
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace te {

class LinearResize {
public:
    /// cv::resize(src, dst, size) (INTER_LINEAR): own() where it is faster.
    void operator()(const cv::Mat& src, cv::Mat& dst, cv::Size size);

    /// This implementation, wherever it runs (the shuffle in a WASM SIMD
    /// build, plain C++ elsewhere). Needs CV_8UC1 and size != src.size().
    void own(const cv::Mat& src, cv::Mat& dst, cv::Size size);

    /// Whether own() computes what cv::resize does for these: grey 8 bits,
    /// the size changed, not exactly halved (OpenCV takes its area path).
    static bool handles(const cv::Mat& src, cv::Size size);

private:
    void prepare(cv::Size from, cv::Size to);
    void horizontal(const std::uint8_t* row, std::int32_t* out) const;

    cv::Size m_from, m_to;
    // OpenCV's tables: the left source pixel of each output column and row,
    // and their two weights in 11-bit fixed point.
    std::vector<int> m_xofs, m_yofs;
    std::vector<std::int16_t> m_alpha, m_beta;
    int m_xmax = 0; // columns from here on copy one pixel (the right edge)
    // Eight outputs at a time: the group's first source pixel, or -1 where
    // its pairs do not fit in 16 bytes of the row; and the shuffle pattern.
    std::vector<int> m_groupBase;
    std::vector<std::uint8_t> m_shuffle;
    // The two horizontally resized rows the current output row blends.
    std::vector<std::int32_t> m_rows[2];
    int m_rowOf[2] = {-1, -1};
};

} // namespace te
