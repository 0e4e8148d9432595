#include "SearchResize.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <opencv2/imgproc.hpp>

#if defined(__wasm_simd128__)
#include <wasm_simd128.h>
#endif

namespace te {
namespace {

// OpenCV 4.6's INTER_RESIZE_COEF_BITS (imgproc/src/resize.cpp).
constexpr int kCoefScale = 1 << 11;
constexpr int kGroup = 8; // outputs per shuffle: 8 pairs of bytes

// OpenCV's clip(): rows above and below the image repeat its edge rows.
int clampRow(int y, int rows) {
    return y < 0 ? 0 : (y < rows ? y : rows - 1);
}

} // namespace

bool LinearResize::handles(const cv::Mat& src, cv::Size size) {
    if (src.type() != CV_8UC1 || src.empty() || size.empty() || size == src.size())
        return false;
    // OpenCV's test for its area path, with its arithmetic.
    const double sx = 1. / (static_cast<double>(size.width) / src.cols),
                 sy = 1. / (static_cast<double>(size.height) / src.rows);
    const int ix = cv::saturate_cast<int>(sx), iy = cv::saturate_cast<int>(sy);
    const bool areaFast = std::abs(sx - ix) < DBL_EPSILON && std::abs(sy - iy) < DBL_EPSILON;
    return !(areaFast && ix == 2 && iy == 2);
}

void LinearResize::operator()(const cv::Mat& src, cv::Mat& dst, cv::Size size) {
#if defined(__wasm_simd128__)
    if (handles(src, size)) {
        own(src, dst, size);
        return;
    }
#endif
    cv::resize(src, dst, size);
}

// The tables as cv::hal::resize computes them for INTER_LINEAR (float
// positions from double scales, cvFloor, saturate_cast to short), so that
// each weight is OpenCV's.
void LinearResize::prepare(cv::Size from, cv::Size to) {
    if (from == m_from && to == m_to)
        return;
    m_from = from;
    m_to = to;
    const double scaleX = 1. / (static_cast<double>(to.width) / from.width),
                 scaleY = 1. / (static_cast<double>(to.height) / from.height);
    m_xofs.assign(static_cast<std::size_t>(to.width), 0);
    m_alpha.assign(2 * static_cast<std::size_t>(to.width), 0);
    m_xmax = to.width;
    for (int dx = 0; dx < to.width; ++dx) {
        float fx = static_cast<float>((dx + 0.5) * scaleX - 0.5);
        int sx = cvFloor(fx);
        fx -= static_cast<float>(sx);
        if (sx < 0) {
            fx = 0;
            sx = 0;
        }
        if (sx + 1 >= from.width) {
            m_xmax = std::min(m_xmax, dx);
            if (sx >= from.width - 1) {
                fx = 0;
                sx = from.width - 1;
            }
        }
        const auto i = static_cast<std::size_t>(dx);
        m_xofs[i] = sx;
        m_alpha[2 * i] = cv::saturate_cast<std::int16_t>((1.f - fx) * kCoefScale);
        m_alpha[2 * i + 1] = cv::saturate_cast<std::int16_t>(fx * kCoefScale);
    }
    m_yofs.assign(static_cast<std::size_t>(to.height), 0);
    m_beta.assign(2 * static_cast<std::size_t>(to.height), 0);
    for (int dy = 0; dy < to.height; ++dy) {
        float fy = static_cast<float>((dy + 0.5) * scaleY - 0.5);
        const int sy = cvFloor(fy);
        fy -= static_cast<float>(sy);
        const auto i = static_cast<std::size_t>(dy);
        m_yofs[i] = sy;
        m_beta[2 * i] = cv::saturate_cast<std::int16_t>((1.f - fy) * kCoefScale);
        m_beta[2 * i + 1] = cv::saturate_cast<std::int16_t>(fy * kCoefScale);
    }
    // A group of eight outputs can be shuffled from one 16-byte load when
    // all its pairs lie within 16 bytes that the row holds.
    const int groups = m_xmax / kGroup;
    m_groupBase.assign(static_cast<std::size_t>(groups), -1);
    m_shuffle.assign(static_cast<std::size_t>(groups) * 16, 0);
    for (int g = 0; g < groups; ++g) {
        const int first = g * kGroup, base = m_xofs[static_cast<std::size_t>(first)];
        const int last = m_xofs[static_cast<std::size_t>(first + kGroup - 1)] + 1;
        if (last - base >= 16 || base + 16 > from.width)
            continue;
        m_groupBase[static_cast<std::size_t>(g)] = base;
        for (int j = 0; j < kGroup; ++j) {
            const int d = m_xofs[static_cast<std::size_t>(first + j)] - base;
            const auto k = static_cast<std::size_t>(g) * 16 + 2 * static_cast<std::size_t>(j);
            m_shuffle[k] = static_cast<std::uint8_t>(d);
            m_shuffle[k + 1] = static_cast<std::uint8_t>(d + 1);
        }
    }
    for (auto& r : m_rows)
        r.assign(static_cast<std::size_t>(to.width), 0);
}

// OpenCV's HResizeLinear for one row: exact integers (pixel x weight), so
// the order of the work does not matter.
void LinearResize::horizontal(const std::uint8_t* row, std::int32_t* out) const {
    const int groups = static_cast<int>(m_groupBase.size());
    for (int g = 0; g < groups; ++g) {
        const int first = g * kGroup, base = m_groupBase[static_cast<std::size_t>(g)];
        const std::int16_t* a = m_alpha.data() + 2 * static_cast<std::size_t>(first);
#if defined(__wasm_simd128__)
        if (base >= 0) {
            const v128_t pairs = wasm_i8x16_swizzle(
                wasm_v128_load(row + base),
                wasm_v128_load(m_shuffle.data() + static_cast<std::size_t>(g) * 16));
            // (left, right) pixel pairs times (1 - f, f): one dot product each.
            wasm_v128_store(out + first, wasm_i32x4_dot_i16x8(wasm_u16x8_extend_low_u8x16(pairs),
                                                              wasm_v128_load(a)));
            wasm_v128_store(
                out + first + 4,
                wasm_i32x4_dot_i16x8(wasm_u16x8_extend_high_u8x16(pairs), wasm_v128_load(a + 8)));
            continue;
        }
#endif
        (void)base;
        for (int j = 0; j < kGroup; ++j) {
            const int sx = m_xofs[static_cast<std::size_t>(first + j)];
            out[first + j] = row[sx] * a[2 * j] + row[sx + 1] * a[2 * j + 1];
        }
    }
    for (int dx = groups * kGroup; dx < m_xmax; ++dx) {
        const auto i = static_cast<std::size_t>(dx);
        const int sx = m_xofs[i];
        out[dx] = row[sx] * m_alpha[2 * i] + row[sx + 1] * m_alpha[2 * i + 1];
    }
    for (int dx = m_xmax; dx < m_to.width; ++dx)
        out[dx] = row[m_xofs[static_cast<std::size_t>(dx)]] * kCoefScale;
}

void LinearResize::own(const cv::Mat& input, cv::Mat& dst, cv::Size size) {
    CV_Assert(input.type() == CV_8UC1 && !input.empty() && !size.empty() && size != input.size());
    const cv::Mat src = input; // keeps the pixels when dst is input's own header
    prepare(src.size(), size);
    dst.create(size, CV_8UC1);
    m_rowOf[0] = m_rowOf[1] = -1;
    for (int dy = 0; dy < size.height; ++dy) {
        const auto i = static_cast<std::size_t>(dy);
        const int want[2] = {clampRow(m_yofs[i], src.rows), clampRow(m_yofs[i] + 1, src.rows)};
        // When the output moves down one source row, the lower row becomes
        // the upper one: reuse what was computed.
        if (m_rowOf[0] != want[0] && m_rowOf[1] == want[0]) {
            std::swap(m_rows[0], m_rows[1]);
            std::swap(m_rowOf[0], m_rowOf[1]);
        }
        for (int k = 0; k < 2; ++k) {
            if (m_rowOf[k] == want[k])
                continue;
            if (k == 1 && m_rowOf[0] == want[1]) {
                m_rows[1] = m_rows[0];
            } else {
                horizontal(src.ptr<std::uint8_t>(want[k]),
                           m_rows[static_cast<std::size_t>(k)].data());
            }
            m_rowOf[k] = want[k];
        }
        // OpenCV's VResizeLinear for 8 bits (its SIMD and plain code agree):
        // each row's value scaled down by 16, times its weight, the top
        // 16 bits kept, the sum rounded by 4.
        const std::int32_t b0 = m_beta[2 * i], b1 = m_beta[2 * i + 1];
        const std::int32_t* s0 = m_rows[0].data();
        const std::int32_t* s1 = m_rows[1].data();
        std::uint8_t* d = dst.ptr<std::uint8_t>(dy);
        for (int x = 0; x < size.width; ++x)
            d[x] = static_cast<std::uint8_t>(
                (((b0 * (s0[x] >> 4)) >> 16) + ((b1 * (s1[x] >> 4)) >> 16) + 2) >> 2);
    }
}

} // namespace te
