// The synthetic scene's image degradations (private): lighting gain
// (exposure, gradient), defocus, motion blur, Gaussian noise and a JPEG
// round trip, applied in that order to a rendered BGR frame. Everything
// that does not change per frame (gain image, kernels, noise tile) is built
// once here.
//
//   detail::Degradations d(options.degrade, options.size, options.seed);
//   d.apply(bgr, frameIndex); // bgr: CV_8UC3 of that size, replaced in place
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <thirdeye/input/SyntheticScene.hpp>
#include <vector>

namespace te::detail {

class Degradations {
public:
    /// `d` is validated; `seed` fixes the noise.
    Degradations(const SyntheticDegradations& d, cv::Size size, std::uint64_t seed);

    /// Degrades `bgr` in place; `index` picks the frame's part of the noise.
    /// The filters swap `bgr` with an internal buffer (no copies, no allocation).
    void apply(cv::Mat& bgr, std::int64_t index);

private:
    SyntheticDegradations m_d;
    cv::Size m_size;
    std::uint64_t m_seed;
    cv::Mat m_gain;  // CV_16UC3 gain, 12 fractional bits; empty when off
    cv::Mat m_noise; // CV_16SC3 noise tile; empty when off
    cv::Mat m_motionKernel, m_defocusKernel;
    cv::Mat m_tmp;
    std::vector<unsigned char> m_jpeg;
};

} // namespace te::detail
