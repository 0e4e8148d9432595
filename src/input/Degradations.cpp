// The synthetic scene's degradations. The gain and noise loops are written
// for the auto-vectoriser (hence -O3 in CMakeLists.txt).
#include "Degradations.hpp"

#include "SceneMath.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace te::detail {
namespace {

// Noise comes from one tile of Gaussian samples made at start, read at a
// per-frame random offset with wrap-around (a fresh field per frame would
// cost more than the rest of the frame).
constexpr int kNoiseTileWidth = 1024, kNoiseTileHeight = 512;

void applyGain(std::uint8_t* __restrict p, const std::uint16_t* __restrict g, int n) {
    for (int x = 0; x < n; ++x) {
        const unsigned v = (unsigned(p[x]) * g[x] + 2048u) >> 12;
        p[x] = static_cast<std::uint8_t>(v < 255u ? v : 255u);
    }
}

void addNoise(std::uint8_t* __restrict p, const std::int16_t* __restrict noise, int n) {
    for (int x = 0; x < n; ++x) {
        int v = int(p[x]) + noise[x];
        v = v < 0 ? 0 : v;
        p[x] = static_cast<std::uint8_t>(v > 255 ? 255 : v);
    }
}

} // namespace

Degradations::Degradations(const SyntheticDegradations& d, cv::Size size, std::uint64_t seed)
    : m_d(d), m_size(size), m_seed(seed) {
    const int W = size.width, H = size.height;
    if (d.exposure != 0 || d.gradient > 0) {
        m_gain.create(H, W, CV_16UC3); // per channel, so applying it is one flat loop
        const double g0 = std::pow(2.0, d.exposure);
        const double ca = std::cos(rad(d.gradientAngle)), sa = std::sin(rad(d.gradientAngle));
        const double half = 0.5 * std::hypot(W, H);
        cv::parallel_for_(cv::Range(0, H), [&](const cv::Range& r) {
            for (int y = r.start; y < r.end; ++y) {
                std::uint16_t* row = m_gain.ptr<std::uint16_t>(y);
                for (int x = 0; x < W; ++x) {
                    const double ramp = ((x - W / 2.0) * ca + (y - H / 2.0) * sa) / half;
                    const double g = std::clamp(g0 * (1 + d.gradient * ramp), 0.0, 15.0);
                    const auto q = static_cast<std::uint16_t>(g * 4096 + 0.5);
                    row[3 * x] = row[3 * x + 1] = row[3 * x + 2] = q;
                }
            }
        });
    }
    if (d.noise > 0) {
        m_noise.create(kNoiseTileHeight, kNoiseTileWidth, CV_16SC3);
        cv::RNG rng(seed * 104729 + 3);
        rng.fill(m_noise, cv::RNG::NORMAL, 0, d.noise);
    }
    if (d.defocus > 0) {
        const int r = int(std::ceil(d.defocus));
        m_defocusKernel.create(2 * r + 1, 2 * r + 1, CV_32F);
        constexpr int ss = 8; // coverage of each kernel cell by the disk
        for (int ky = -r; ky <= r; ++ky)
            for (int kx = -r; kx <= r; ++kx) {
                int inside = 0;
                for (int i = 0; i < ss; ++i)
                    for (int j = 0; j < ss; ++j) {
                        const double px = kx - 0.5 + (j + 0.5) / ss, py = ky - 0.5 + (i + 0.5) / ss;
                        inside += px * px + py * py <= d.defocus * d.defocus;
                    }
                m_defocusKernel.at<float>(ky + r, kx + r) = float(inside);
            }
        m_defocusKernel /= cv::sum(m_defocusKernel)[0];
    }
    if (d.motionBlur > 0) {
        const int r = int(std::ceil(d.motionBlur / 2)) + 1;
        m_motionKernel = cv::Mat::zeros(2 * r + 1, 2 * r + 1, CV_32F);
        const double ca = std::cos(rad(d.motionBlurAngle)), sa = std::sin(rad(d.motionBlurAngle));
        const int steps = std::max(2, int(std::ceil(d.motionBlur * 8)));
        // Symmetric samples along the segment, splatted bilinearly: the
        // kernel's centre of mass is exactly the centre (no image shift).
        for (int i = 0; i < steps; ++i) {
            const double t = (i + 0.5) / steps - 0.5;
            const double px = r + t * d.motionBlur * ca, py = r + t * d.motionBlur * sa;
            const int x0 = int(std::floor(px)), y0 = int(std::floor(py));
            const double fx = px - x0, fy = py - y0;
            m_motionKernel.at<float>(y0, x0) += float((1 - fx) * (1 - fy));
            m_motionKernel.at<float>(y0, x0 + 1) += float(fx * (1 - fy));
            m_motionKernel.at<float>(y0 + 1, x0) += float((1 - fx) * fy);
            m_motionKernel.at<float>(y0 + 1, x0 + 1) += float(fx * fy);
        }
        m_motionKernel /= cv::sum(m_motionKernel)[0];
    }
}

void Degradations::apply(cv::Mat& bgr, std::int64_t index) {
    const int W = m_size.width, H = m_size.height;
    if (!m_gain.empty()) {
        cv::parallel_for_(cv::Range(0, H), [&](const cv::Range& r) {
            for (int y = r.start; y < r.end; ++y)
                applyGain(bgr.ptr<uchar>(y), m_gain.ptr<std::uint16_t>(y), 3 * W);
        });
    }
    if (!m_defocusKernel.empty()) {
        cv::filter2D(bgr, m_tmp, -1, m_defocusKernel, {-1, -1}, 0, cv::BORDER_REFLECT_101);
        std::swap(bgr, m_tmp);
    }
    if (!m_motionKernel.empty()) {
        cv::filter2D(bgr, m_tmp, -1, m_motionKernel, {-1, -1}, 0, cv::BORDER_REFLECT_101);
        std::swap(bgr, m_tmp);
    }
    if (!m_noise.empty()) {
        // One noise field made at start, read at a per-frame offset.
        Rng rng = frameRng(m_seed, index, 2);
        const int ox = int(rng.next() % kNoiseTileWidth);
        const int oy = int(rng.next() % kNoiseTileHeight);
        cv::parallel_for_(cv::Range(0, H), [&](const cv::Range& r) {
            for (int y = r.start; y < r.end; ++y) {
                uchar* p = bgr.ptr<uchar>(y);
                const std::int16_t* n = m_noise.ptr<std::int16_t>((y + oy) % kNoiseTileHeight);
                for (int x = 0; x < W;) {
                    const int off = (x + ox) % kNoiseTileWidth;
                    const int len = std::min(W - x, kNoiseTileWidth - off);
                    addNoise(p + 3 * x, n + 3 * off, 3 * len);
                    x += len;
                }
            }
        });
    }
    if (m_d.jpegQuality > 0) {
        cv::imencode(".jpg", bgr, m_jpeg, {cv::IMWRITE_JPEG_QUALITY, m_d.jpegQuality});
        cv::imdecode(m_jpeg, cv::IMREAD_COLOR, &bgr);
    }
}

} // namespace te::detail
