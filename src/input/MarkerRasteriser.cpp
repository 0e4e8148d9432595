// The synthetic scene's marker rasteriser. The map and composite loops run
// per supersample and pixel (hence -O3 in CMakeLists.txt).
#include "MarkerRasteriser.hpp"

#include "SceneMath.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/markers/Dictionary.hpp>

namespace te::detail {
namespace {

constexpr int kPaper = 235; // white of the printed sheet
constexpr int kInk = 22;    // black of the printed marker
constexpr int kMaxCellTexels = 512;
// Marker texels per sample in the most compressed direction: below 1 the
// bitmap is never undersampled (measured edge error: 0.05 px worst at 0.7,
// 0.07 at 1.0, 0.1 at 2).
constexpr double kTexelsPerSample = 0.7;

/// Map for n pixel positions (u0 + x du, v) (no distortion: h includes K^-1).
void mapPixels(float u0, float du, float v, float* __restrict map, int n, Projective h, float lim) {
    for (int x = 0; x < n; ++x)
        mapEntry(h, u0 + float(x) * du, v, lim, map + 2 * x);
}

} // namespace

MarkerRasteriser::MarkerRasteriser(const SyntheticOptions& o, const SceneCamera& camera)
    : m_camera(camera), m_markerSize(o.markerSize), m_quietZone(o.quietZone),
      m_supersample(o.supersample) {
    m_dict = arucoDictionary(o.dictionary);
    m_cells = m_dict->markerSize + 2;
    for (int id : o.ids) {
        if (id < 0 || id >= m_dict->bytesList.rows)
            throw Error("input.synthetic.ids: id " + std::to_string(id) + " is not in " +
                        o.dictionary + " (ids 0.." + std::to_string(m_dict->bytesList.rows - 1) +
                        ")");
        m_art.push_back({id, {}});
    }
}

const cv::Mat& MarkerRasteriser::level(int i, int k) {
    auto& levels = m_art[i].levels;
    if (int(levels.size()) <= k)
        levels.resize(k + 1);
    if (levels[k].empty()) {
        const int c = 1 << k;
        const int side = m_cells * c;
        const int qt = int(std::lround(m_quietZone * side));
        cv::Mat bits;
        cv::aruco::drawMarker(m_dict, m_art[i].id, side, bits, 1);
        cv::Mat tex(side + 2 * qt, side + 2 * qt, CV_8UC2, cv::Scalar(kPaper, 255));
        for (int y = 0; y < side; ++y) {
            const uchar* b = bits.ptr<uchar>(y);
            cv::Vec2b* t = tex.ptr<cv::Vec2b>(y + qt) + qt;
            for (int x = 0; x < side; ++x)
                t[x] = cv::Vec2b(b[x] ? kPaper : kInk, 255);
        }
        levels[k] = tex;
    }
    return levels[k];
}

void MarkerRasteriser::render(int i, const cv::Matx44d& markerToCamera, cv::Mat& bgr) {
    const SceneCamera& cam = m_camera;
    const int W = cam.width(), H = cam.height(), S = m_supersample;
    const double s = m_markerSize, halfPaper = s * (0.5 + m_quietZone);
    // Image region of the sheet: its outline sampled densely (edges bow
    // under distortion), plus a margin for the filter footprint.
    double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
    bool behind = false;
    constexpr int kSteps = 16;
    for (int side = 0; side < 4; ++side)
        for (int k = 0; k < kSteps; ++k) {
            const double t = -1 + 2.0 * k / kSteps;
            const double mx = side == 0 ? t : side == 1 ? 1 : side == 2 ? -t : -1;
            const double my = side == 0 ? 1 : side == 1 ? -t : side == 2 ? -1 : t;
            const cv::Vec4d pc = markerToCamera * cv::Vec4d(mx * halfPaper, my * halfPaper, 0, 1);
            cv::Point2d q;
            if (!cam.project({pc[0], pc[1], pc[2]}, q)) {
                behind = true;
                continue;
            }
            x0 = std::min(x0, q.x), y0 = std::min(y0, q.y);
            x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
        }
    int rx0, ry0, rx1, ry1;
    if (behind) {
        rx0 = 0, ry0 = 0, rx1 = W, ry1 = H;
    } else {
        rx0 = std::max(0, int(std::floor(x0)) - 2);
        ry0 = std::max(0, int(std::floor(y0)) - 2);
        rx1 = std::min(W, int(std::ceil(x1)) + 3);
        ry1 = std::min(H, int(std::ceil(y1)) + 3);
    }
    if (rx0 >= rx1 || ry0 >= ry1)
        return;
    const int rw = rx1 - rx0, rh = ry1 - ry0;

    // Texture level: the finest whose texels still cover at least one
    // sample in every direction over the whole square (the smallest
    // singular value of the marker -> image Jacobian, at its corners and
    // centre), so the bitmap is never undersampled (no aliasing; the
    // edges are as sharp as that allows, and unbiased either way).
    double minScale = 1e30; // image px per marker metre
    for (int c = 0; c < 5 && !behind; ++c) {
        const double mx = c == 4 ? 0 : (c == 1 || c == 2 ? 0.5 : -0.5) * s;
        const double my = c == 4 ? 0 : (c < 2 ? 0.5 : -0.5) * s;
        const double h = 1e-5;
        cv::Point2d q0, qx, qy;
        auto at = [&](double x, double y, cv::Point2d& q) {
            const cv::Vec4d pc = markerToCamera * cv::Vec4d(x, y, 0, 1);
            return cam.project({pc[0], pc[1], pc[2]}, q);
        };
        if (!at(mx, my, q0) || !at(mx + h, my, qx) || !at(mx, my + h, qy))
            continue;
        const cv::Matx22d J((qx.x - q0.x) / h, (qy.x - q0.x) / h, (qx.y - q0.y) / h,
                            (qy.y - q0.y) / h);
        cv::Matx21d w;
        cv::SVD::compute(J, w, cv::SVD::NO_UV);
        minScale = std::min(minScale, w(1));
    }
    const double samplesAcross = behind ? 4096.0 : minScale * s * S * kTexelsPerSample;
    int lv = 0;
    while ((1 << lv) < kMaxCellTexels && m_cells * (2 << lv) <= samplesAcross)
        ++lv;
    const cv::Mat& tex = level(i, lv);
    const int side = m_cells << lv;
    const double qt = std::lround(m_quietZone * side);
    const double texel = s / side;
    const double c0 = qt + side / 2.0 - 0.5;
    const cv::Matx33d A(1 / texel, 0, c0, 0, -1 / texel, c0, 0, 0, 1);
    cv::Matx33d T = A * rayToPlane(markerToCamera);
    cv::Mat super = scratch(m_superBuf, rh * S, rw * S, CV_8UC2);
    // Supersample (sx, sy) of the region <-> image point (u, v).
    const cv::Matx33d fromSample(1.0 / S, 0, rx0 + 0.5 / S - 0.5, 0, 1.0 / S, ry0 + 0.5 / S - 0.5,
                                 0, 0, 1);
    const cv::Matx33d& Kinv = cam.Kinv();
    if (cam.distortion().none &&
        inFront(T * Kinv * fromSample, {0, 0, rw * S - 1.0, rh * S - 1.0})) {
        cv::warpPerspective(tex, super, cv::Mat(T * Kinv * fromSample), super.size(),
                            cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT,
                            cv::Scalar(0, 0));
    } else {
        remap(T, tex, rx0, ry0, rw, rh, super);
    }
    composite(super, rx0, ry0, rw, rh, bgr);
}

void MarkerRasteriser::remap(cv::Matx33d T, const cv::Mat& tex, int rx0, int ry0, int rw, int rh,
                             cv::Mat& super) {
    const SceneCamera& cam = m_camera;
    const bool pinhole = cam.distortion().none;
    const int S = m_supersample;
    // Without distortion, pixels map to texels by one homography; it
    // works on region-relative pixels so the floats keep their precision.
    if (pinhole)
        T = T * cam.Kinv() * cv::Matx33d(1, 0, rx0, 0, 1, ry0, 0, 0, 1);
    const Projective h(T);
    const float lim = float(tex.cols + 16);

    cv::Mat map = scratch(m_mapBuf, rh * S, rw * S, CV_32FC2);
    cv::parallel_for_(cv::Range(0, rh * S), [&](const cv::Range& r) {
        const float du = 1.0f / S, u0 = 0.5f / S - 0.5f;
        for (int sy = r.start; sy < r.end; ++sy) {
            float* m = map.ptr<float>(sy);
            const float v = (sy + 0.5f) / S - 0.5f;
            if (pinhole) {
                mapPixels(u0, du, v, m, rw * S, h, lim);
                continue;
            }
            for (int sx = 0; sx < rw * S; ++sx) {
                const cv::Vec2f ray = cam.rayAt(rx0 + u0 + sx * du, ry0 + v);
                mapEntry(h, ray[0], ray[1], lim, m + 2 * sx);
            }
        }
    });
    cv::remap(tex, super, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
              cv::Scalar(0, 0));
}

void MarkerRasteriser::composite(const cv::Mat& super, int rx0, int ry0, int rw, int rh,
                                 cv::Mat& bgr) {
    const int S = m_supersample;
    cv::Mat sheet = super;
    if (S > 1) {
        sheet = scratch(m_areaBuf, rh, rw, CV_8UC2);
        cv::resize(super, sheet, sheet.size(), 0, 0, cv::INTER_AREA);
    }
    // Premultiplied "over": out = grey + (1 - alpha) * table.
    for (int y = 0; y < rh; ++y) {
        const cv::Vec2b* p = sheet.ptr<cv::Vec2b>(y);
        uchar* o3 = bgr.ptr<uchar>(ry0 + y) + 3 * rx0;
        for (int x = 0; x < rw; ++x) {
            const int a = p[x][1];
            if (a == 0)
                continue;
            const int g = p[x][0], inv = 255 - a;
            for (int c = 0; c < 3; ++c)
                o3[3 * x + c] = cv::saturate_cast<uchar>(g + (inv * o3[3 * x + c] + 127) / 255);
        }
    }
}

} // namespace te::detail
