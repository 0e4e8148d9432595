#include "ArucoBackend.hpp"

#include "CodeMargin.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/markers/Board.hpp>
#include <thirdeye/markers/Dictionary.hpp>
#include <thirdeye/tracking/DetectorRegistry.hpp>
#include <thirdeye/tracking/DictionaryProbe.hpp>

namespace te {

namespace {

// Bilinear grey value at (x, y); the caller keeps (x, y) inside the image.
float sample(const cv::Mat& g, float x, float y) {
    const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
    const float fx = x - static_cast<float>(x0), fy = y - static_cast<float>(y0);
    const uchar* r0 = g.ptr<uchar>(y0);
    const uchar* r1 = g.ptr<uchar>(std::min(y0 + 1, g.rows - 1));
    const int x1 = std::min(x0 + 1, g.cols - 1);
    return (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x1]) + fy * ((1 - fx) * r1[x0] + fx * r1[x1]);
}

// Whether the user left the smallest and largest threshold window at auto (0).
bool autoWindows(const ArucoOptions& o) {
    return o.adaptiveThreshWinSizeMin <= 0 && o.adaptiveThreshWinSizeMax <= 0;
}

} // namespace

bool isWhiteFrameOutline(const std::vector<cv::Point2f>& quad, const cv::Rect2f& content,
                         float tolerance) {
    if (content.empty() || quad.empty())
        return false;
    float x0 = quad[0].x, x1 = x0, y0 = quad[0].y, y1 = y0;
    for (const auto& p : quad) {
        x0 = std::min(x0, p.x);
        x1 = std::max(x1, p.x);
        y0 = std::min(y0, p.y);
        y1 = std::max(y1, p.y);
    }
    const bool wide = x0 <= content.x + tolerance && x1 >= content.br().x - 1 - tolerance;
    const bool tall = y0 <= content.y + tolerance && y1 >= content.br().y - 1 - tolerance;
    return wide || tall;
}

bool refineByEdges(const cv::Mat& gray, std::vector<cv::Point2f>& c, double range,
                   const EdgeCamera* camera, std::vector<cv::Point2f>& scratch) {
    if (c.size() != 4)
        return false;
    const cv::Point2f centre = (c[0] + c[1] + c[2] + c[3]) * 0.25f;
    // At least 3 px each way, finer steps on small markers.
    const float r = std::max(3.0f, static_cast<float>(range)), step = r < 5 ? 0.5f : 1.0f;
    const float lo = 1.0f, hiX = static_cast<float>(gray.cols) - 2.0f,
                hiY = static_cast<float>(gray.rows) - 2.0f;
    std::array<int, 5> start{}; // edge points of side k: scratch[start[k], start[k + 1])
    std::array<float, 64> profile{};
    scratch.clear();
    for (int k = 0; k < 4; ++k) {
        start[static_cast<std::size_t>(k)] = static_cast<int>(scratch.size());
        const cv::Point2f a = c[static_cast<std::size_t>(k)],
                          b = c[static_cast<std::size_t>((k + 1) % 4)];
        const cv::Point2f d = b - a;
        const float len = std::sqrt(d.dot(d));
        if (len < 8)
            return false;
        const cv::Point2f u = d * (1.0f / len);
        cv::Point2f n(u.y, -u.x); // outward: away from the centre
        if (n.dot((a + b) * 0.5f - centre) < 0)
            n = -n;
        const int m = std::clamp(static_cast<int>(len / 6), 6, 20);
        for (int i = 0; i < m; ++i) {
            // Away from the corners, where the other edge would interfere.
            const float t = 0.15f + 0.7f * (static_cast<float>(i) + 0.5f) / static_cast<float>(m);
            const cv::Point2f p = a + t * d;
            const cv::Point2f e0 = p - r * n, e1 = p + r * n;
            if (std::min({e0.x, e1.x, e0.y, e1.y}) < lo || std::max(e0.x, e1.x) > hiX ||
                std::max(e0.y, e1.y) > hiY)
                continue;
            // The strongest dark-to-bright step going outward: the black
            // border's outer edge (the inner bits' edges step the other way).
            int count = 0;
            for (float s = -r; s <= r + 1e-3f && count < static_cast<int>(profile.size());
                 s += step)
                profile[static_cast<std::size_t>(count++)] =
                    sample(gray, p.x + s * n.x, p.y + s * n.y);
            int best = -1;
            float bestD = 8.0f; // grey levels over two steps: ignore flat noise
            for (int j = 1; j + 1 < count; ++j) {
                const float dj = profile[static_cast<std::size_t>(j + 1)] -
                                 profile[static_cast<std::size_t>(j - 1)];
                if (dj > bestD) {
                    bestD = dj;
                    best = j;
                }
            }
            if (best < 2 || best + 2 >= count)
                continue;
            // Sub-sample peak of the derivative (parabola through 3 values).
            const float dm = profile[static_cast<std::size_t>(best)] -
                             profile[static_cast<std::size_t>(best - 2)];
            const float dp = profile[static_cast<std::size_t>(best + 2)] -
                             profile[static_cast<std::size_t>(best)];
            const float den = dm - 2 * bestD + dp;
            float off = 0;
            if (std::abs(den) > 1e-6f)
                off = std::clamp(0.5f * (dm - dp) / den, -0.5f, 0.5f);
            scratch.push_back(p + (-r + (static_cast<float>(best) + off) * step) * n);
        }
        if (static_cast<int>(scratch.size()) - start[static_cast<std::size_t>(k)] < 4)
            return false;
    }
    start[4] = static_cast<int>(scratch.size());
    // Straight edges are straight only without lens distortion: fit the
    // lines where they are straight, in the undistorted image.
    const bool undistort = camera && camera->distorted;
    if (undistort) {
        for (auto& p : scratch)
            p += camera->offset;
        cv::undistortPoints(scratch, scratch, camera->K, camera->D, cv::noArray(), camera->K);
    }
    std::array<cv::Vec4f, 4> lines;
    for (int k = 0; k < 4; ++k) {
        const auto first = scratch.begin() + start[static_cast<std::size_t>(k)];
        const auto last = scratch.begin() + start[static_cast<std::size_t>(k + 1)];
        cv::fitLine(std::vector<cv::Point2f>(first, last), lines[static_cast<std::size_t>(k)],
                    cv::DIST_HUBER, 0, 0.01, 0.01);
    }
    // Corner k is where side k-1 (ending at it) meets side k (starting at it).
    std::array<cv::Point2f, 4> out;
    for (int k = 0; k < 4; ++k) {
        const cv::Vec4f& l1 = lines[static_cast<std::size_t>((k + 3) % 4)];
        const cv::Vec4f& l2 = lines[static_cast<std::size_t>(k)];
        const float den = l1[0] * l2[1] - l1[1] * l2[0];
        if (std::abs(den) < 1e-3f)
            return false; // parallel: keep the corners as they are
        const float t = ((l2[2] - l1[2]) * l2[1] - (l2[3] - l1[3]) * l2[0]) / den;
        out[static_cast<std::size_t>(k)] = cv::Point2f(l1[2] + t * l1[0], l1[3] + t * l1[1]);
    }
    if (undistort) {
        // Back into the distorted image: K^-1, then projectPoints with D.
        std::array<cv::Point3f, 4> rays;
        for (int k = 0; k < 4; ++k) {
            const cv::Point2f& p = out[static_cast<std::size_t>(k)];
            rays[static_cast<std::size_t>(k)] =
                cv::Point3f(static_cast<float>((p.x - camera->K(0, 2)) / camera->K(0, 0)),
                            static_cast<float>((p.y - camera->K(1, 2)) / camera->K(1, 1)), 1.0f);
        }
        std::vector<cv::Point2f> projected;
        cv::projectPoints(std::vector<cv::Point3f>(rays.begin(), rays.end()), cv::Vec3d(0, 0, 0),
                          cv::Vec3d(0, 0, 0), camera->K, camera->D, projected);
        for (int k = 0; k < 4; ++k)
            out[static_cast<std::size_t>(k)] =
                projected[static_cast<std::size_t>(k)] - camera->offset;
    }
    for (int k = 0; k < 4; ++k)
        if (cv::norm(out[static_cast<std::size_t>(k)] - c[static_cast<std::size_t>(k)]) >
            3 * range + 2)
            return false; // implausible jump: keep the original corners
    for (int k = 0; k < 4; ++k)
        c[static_cast<std::size_t>(k)] = out[static_cast<std::size_t>(k)];
    return true;
}

int arucoBorderBits(double bw, int n) {
    return std::max(1, static_cast<int>(std::lround(bw * n / (1.0 - 2.0 * bw))));
}

double arucoErrorCorrectionRate(const ArucoOptions& o) {
    if (o.errorCorrectionRate >= 0)
        return o.errorCorrectionRate;
    return o.dictionary == "DICT_APRILTAG_16h5" || o.dictionary == "DICT_APRILTAG_25h9" ? 0.0 : 0.6;
}

cv::Ptr<cv::aruco::DetectorParameters> arucoParameters(const ArucoOptions& o) {
    auto p = cv::aruco::DetectorParameters::create();
    switch (o.cornerRefinement) {
    case CornerRefinement::None:
        p->cornerRefinementMethod = cv::aruco::CORNER_REFINE_NONE;
        break;
    case CornerRefinement::Subpix:
        p->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
        break;
    case CornerRefinement::Contour:
        p->cornerRefinementMethod = cv::aruco::CORNER_REFINE_CONTOUR;
        break;
    case CornerRefinement::AprilTag:
        p->cornerRefinementMethod = cv::aruco::CORNER_REFINE_APRILTAG;
        break;
    case CornerRefinement::Edges: // ThirdEye's, after detection
        p->cornerRefinementMethod = cv::aruco::CORNER_REFINE_NONE;
        break;
    }
    p->cornerRefinementWinSize = o.cornerRefinementWinSize;
    p->adaptiveThreshConstant = o.adaptiveThreshConstant;
    // Auto windows: the ArUco3 search image is scaled so that the smallest
    // marker is tau_c px wide, so one small window finds every marker edge
    // (measured on the synthetic sweep: no loss against three windows, about
    // half the time); the full-resolution search keeps OpenCV's three, and
    // so does a fast search that is not downscaled (search()).
    const int autoMin = o.fast ? kArucoFastWindow : kOpenCvWindowMin,
              autoMax = o.fast ? kArucoFastWindow : kOpenCvWindowMax;
    p->adaptiveThreshWinSizeMin =
        o.adaptiveThreshWinSizeMin > 0 ? o.adaptiveThreshWinSizeMin : autoMin;
    p->adaptiveThreshWinSizeMax =
        o.adaptiveThreshWinSizeMax > 0 ? o.adaptiveThreshWinSizeMax : autoMax;
    p->adaptiveThreshWinSizeMax =
        std::max(p->adaptiveThreshWinSizeMax, p->adaptiveThreshWinSizeMin);
    p->adaptiveThreshWinSizeStep =
        o.adaptiveThreshWinSizeStep > 0 ? o.adaptiveThreshWinSizeStep : 10;
    p->minMarkerPerimeterRate = o.minMarkerPerimeterRate;
    p->errorCorrectionRate = arucoErrorCorrectionRate(o);
    p->detectInvertedMarker = o.detectInverted;
    p->markerBorderBits = std::max(1, o.borderBits);
    // OpenCV 4.6 throws in ArUco3 mode unless both of these are set.
    p->useAruco3Detection = o.fast;
    p->minSideLengthCanonicalImg = o.minSideLengthCanonical;
    p->minMarkerLengthRatioOriginalImg =
        static_cast<float>(o.minMarkerLengthRatio >= 0 ? o.minMarkerLengthRatio : 0.0);
    return p;
}

void aruco3Scale(cv::aruco::DetectorParameters& p, double minSide, double maxDim, int tauC) {
    // ArUco3 searches an image scaled by tau_c / (tau_c + tau_i * max(w, h))
    // (Romero-Ramirez et al. 2018, eq. 2); the smallest wanted side L is
    // tc = min(tauC, L) px there.
    const double tc = std::clamp(minSide, 4.0, static_cast<double>(tauC));
    // But OpenCV 4.6 also drops every contour of fewer than 4 tau_c points
    // in that image, and a tc px square's contour has 4 (tc - 1) points, at
    // 45 degrees about 4 (0.71 tc - 1): at tau_c = tc it lost every marker
    // of the promised side (48 px at 1080p: 92 points against 96) and
    // turned ones up to about 1.4x it. So tau_c is set to the side of the
    // smallest marker's contour turned 45 degrees, less 2 px for the
    // threshold and blur, and tau_i so that the scale stays tc / L
    // (measured on 1216 markers of 48 px at 1080p, tc = 24: tau_c 16 still
    // found every one, tau_c 18 lost 192). OpenCV's own ArUco3 mode would
    // then decode in a coarser pyramid level (the one where the side is
    // still >= tau_c); search() decodes in the search image instead.
    const int gate = std::max(2, static_cast<int>(tc * std::sqrt(0.5)) - 2);
    p.minSideLengthCanonicalImg = gate;
    p.minMarkerLengthRatioOriginalImg =
        static_cast<float>(std::clamp(gate * (minSide / tc - 1) / maxDim, 0.0, 0.9));
    // OpenCV's 3 px from the image border, checked in the downscaled image,
    // also drops markers whose corner the border just clips (their contour
    // follows the border there) that a full-resolution search keeps.
    p.minDistanceToBorder = tc < minSide ? 0 : 3;
}

cv::Size aruco3SearchSize(const cv::aruco::DetectorParameters& p, cv::Size size) {
    if (!p.useAruco3Detection)
        return size;
    // OpenCV 4.6's own arithmetic (float), so that the sizes agree exactly.
    const float fxfy =
        static_cast<float>(p.minSideLengthCanonicalImg) /
        (static_cast<float>(p.minSideLengthCanonicalImg) +
         static_cast<float>(std::max(size.width, size.height)) * p.minMarkerLengthRatioOriginalImg);
    return {std::max(1, cvRound(fxfy * static_cast<float>(size.width))),
            std::max(1, cvRound(fxfy * static_cast<float>(size.height)))};
}

int aruco3FrameWidth(int minFrame, cv::Size size, const cv::aruco::DetectorParameters& params,
                     double minSide, int tauC) {
    // A frame that puts the content half a search pixel off the search grid
    // (2 px at 1280x720, where the search scale is 0.75) widened the
    // accuracy sweep's tails: rotation p95 0.29 -> 0.40 deg, jitter 0.04 ->
    // 0.06 mm; frames of 4 and 8 px (3 and 6 search px) gave 0.29 again, 6 px
    // (4.5) 0.40 (bench_tracking_accuracy). Measured with OpenCV's own
    // ArUco3 mode, which scales the corners back by 1 / scale alone, so the
    // sub-pixel phase of the grid showed; search() maps them with the
    // pixel-centre convention, and the rule stays (whole search pixels keep
    // the frame's grid on the search grid).
    cv::aruco::DetectorParameters p = params;
    int best = minFrame;
    double bestError = 1.0;
    for (int f = minFrame; f <= minFrame + 15; ++f) {
        const cv::Size framed(size.width + 2 * f, size.height + 2 * f);
        if (minSide > 0)
            aruco3Scale(p, minSide, std::max(framed.width, framed.height), tauC);
        const cv::Size s = aruco3SearchSize(p, framed);
        const double ex = f * static_cast<double>(s.width) / framed.width,
                     ey = f * static_cast<double>(s.height) / framed.height;
        const double error = std::max(std::abs(ex - std::round(ex)), std::abs(ey - std::round(ey)));
        if (error < bestError - 1e-3) {
            best = f;
            bestError = error;
        }
    }
    return best;
}

ArucoBackend::ArucoBackend(const ArucoOptions& options)
    : m_options(options), m_dictionary(arucoDictionary(options.dictionary)),
      m_params(arucoParameters(options)) {
    // The fast path always searches its regions in ArUco3 mode.
    ArucoOptions roi = options;
    roi.fast = true;
    m_roiParams = arucoParameters(roi);
    // Measured on OpenCV 4.6: with useAruco3Detection every
    // cornerRefinementMethod gives the unrefined corners. So in ArUco3
    // searches (fast mode and the fast path's regions) ThirdEye refines:
    // edges as asked, subpix as asked, contour/apriltag become edges.
    const CornerRefinement r = options.cornerRefinement;
    m_ownFast = r == CornerRefinement::None     ? CornerRefinement::None
                : r == CornerRefinement::Subpix ? CornerRefinement::Subpix
                                                : CornerRefinement::Edges;
    m_ownFull = r == CornerRefinement::Edges ? CornerRefinement::Edges : CornerRefinement::None;
    if (options.fast && (r == CornerRefinement::Contour || r == CornerRefinement::AprilTag))
        logWarning(std::string("tracker.aruco.cornerrefinement = ") + toString(r) +
                   " is ignored by OpenCV 4.6 in ArUco3 mode (tracker.aruco.fast = true); "
                   "corners are refined with edges instead");
    m_subpixCriteria = cv::TermCriteria(cv::TermCriteria::MAX_ITER | cv::TermCriteria::EPS,
                                        m_params->cornerRefinementMaxIterations,
                                        m_params->cornerRefinementMinAccuracy);
    if (options.fast)
        m_params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_NONE;
    m_roiParams->cornerRefinementMethod = cv::aruco::CORNER_REFINE_NONE;
    m_plainParams = cv::aruco::DetectorParameters::create();
}

void ArucoBackend::refine(const cv::Mat& gray, CornerRefinement method) {
    if (method == CornerRefinement::None)
        return;
    const int cells = m_dictionary->markerSize + 2 * std::max(1, m_options.borderBits);
    for (auto& c : m_corners) {
        double minEdge = 1e9;
        for (int k = 0; k < 4; ++k)
            minEdge = std::min(minEdge, cv::norm(c[k] - c[(k + 1) % 4]));
        const double cell = minEdge / cells;
        // ArUco3's corners come from a polygon fit in the downscaled image
        // and can be several pixels off on large markers (seen: 7 px on a
        // 220 px marker). Edge lines fitted at full resolution pull them in
        // (measured on the benchmark sweep: median 0.08 px, worst 0.48 px,
        // against 0.18 / 0.49 for cornerSubPix after them and 0.18 / 0.87
        // for OpenCV's full-resolution subpix).
        if (method == CornerRefinement::Edges &&
            refineByEdges(gray, c, std::clamp(0.6 * cell, 1.5, 10.0), &m_camera, m_edgePoints))
            continue;
        // cornerSubPix keeps its start point when the corner is outside its
        // window: first a window as large as a border cell, then the
        // configured one.
        const int coarse = std::clamp(static_cast<int>(cell) - 1, 2, 20);
        const int fine = std::clamp(static_cast<int>(minEdge / 10), 2,
                                    std::max(2, m_options.cornerRefinementWinSize));
        if (coarse > fine)
            cv::cornerSubPix(gray, c, cv::Size(coarse, coarse), cv::Size(-1, -1), m_subpixCriteria);
        cv::cornerSubPix(gray, c, cv::Size(fine, fine), cv::Size(-1, -1), m_subpixCriteria);
    }
}

// Reads the marker inside corners `c` (OpenCV order, outer corners of the
// black border) at full resolution: the marker warped to 8 px per cell,
// Otsu's threshold, each cell's majority over its inner 6x6 pixels, the
// border checked (at most 35 % wrong cells, OpenCV's default) and the data
// bits identified with the configured error correction. On success `c` is
// rotated so that c[0] is the marker's top-left, as detectMarkers does.
bool ArucoBackend::decodeAt(const cv::Mat& gray, std::vector<cv::Point2f>& c, int& id) {
    const int bits = m_dictionary->markerSize, border = std::max(1, m_options.borderBits);
    const int cells = bits + 2 * border, px = 8, side = cells * px;
    const std::array<cv::Point2f, 4> dst = {
        cv::Point2f(-0.5f, -0.5f), cv::Point2f(side - 0.5f, -0.5f),
        cv::Point2f(side - 0.5f, side - 0.5f), cv::Point2f(-0.5f, side - 0.5f)};
    const cv::Mat H = cv::getPerspectiveTransform(c.data(), dst.data());
    cv::warpPerspective(gray, m_canonical, H, cv::Size(side, side), cv::INTER_LINEAR);
    cv::Scalar mean, dev;
    cv::meanStdDev(m_canonical, mean, dev);
    if (dev[0] < 5)
        return false; // flat: no marker
    cv::threshold(m_canonical, m_binary, 125, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
    cv::Mat bitsAll(cells, cells, CV_8UC1);
    for (int y = 0; y < cells; ++y)
        for (int x = 0; x < cells; ++x) {
            const int n =
                cv::countNonZero(m_binary(cv::Rect(x * px + 1, y * px + 1, px - 2, px - 2)));
            bitsAll.at<uchar>(y, x) = n > (px - 2) * (px - 2) / 2 ? 1 : 0;
        }
    int borderErrors = 0;
    for (int y = 0; y < cells; ++y)
        for (int x = 0; x < cells; ++x)
            if ((x < border || y < border || x >= cells - border || y >= cells - border) &&
                bitsAll.at<uchar>(y, x))
                ++borderErrors;
    const int borderCells = cells * cells - bits * bits;
    if (borderErrors > static_cast<int>(0.35 * borderCells))
        return false;
    const cv::Mat onlyBits = bitsAll(cv::Rect(border, border, bits, bits)).clone();
    int rotation = 0;
    if (!m_dictionary->identify(onlyBits, id, rotation, m_params->errorCorrectionRate))
        return false;
    std::rotate(c.begin(), c.begin() + 4 - rotation, c.end());
    return true;
}

// ArUco3's second look. The search decodes a candidate in the downscaled
// image (OpenCV's own ArUco3 mode in the smallest pyramid level where its
// side is still >= tau_c: a 4x4 marker at 4-8 px per cell after two
// pyrDowns), and a candidate whose corners are one downscaled pixel off
// fails there (seen: a 102 px marker missed at every 4th x position). The
// candidates it rejects are read again here at full resolution, from corners
// refined on the full image — only where a candidate failed, so a frame
// without rejected candidates costs nothing more. A candidate that is the outline of the
// marker's paper (a narrow quiet zone on a darker background: the paper's
// edge is a second square just outside the black border, and OpenCV keeps
// it) is also tried shrunk to where the black border would be.
void ArucoBackend::secondLook(const cv::Mat& gray, const cv::aruco::DetectorParameters& params,
                              double minSide) {
    // The rejects are in the downscaled image's pixels (search()).
    const cv::Size search = aruco3SearchSize(params, gray.size());
    const float sx = static_cast<float>(gray.cols) / static_cast<float>(search.width),
                sy = static_cast<float>(gray.rows) / static_cast<float>(search.height);
    const int cells = m_dictionary->markerSize + 2 * std::max(1, m_options.borderBits);
    std::vector<cv::Point2f> c(4);
    for (const auto& r : m_rejected) {
        if (r.size() != 4)
            continue;
        for (int k = 0; k < 4; ++k)
            c[k] = cv::Point2f((r[k].x + 0.5f) * sx - 0.5f, (r[k].y + 0.5f) * sy - 0.5f);
        // The white frame's own outline (its corners a search pixel off).
        if (isWhiteFrameOutline(c, m_content, 1.5f * std::max(sx, sy) + 1.0f))
            continue;
        double minEdge = 1e9;
        for (int k = 0; k < 4; ++k)
            minEdge = std::min(minEdge, cv::norm(c[k] - c[(k + 1) % 4]));
        // Too small to be a wanted marker, or on an already found one.
        if (minEdge < 0.7 * minSide || minEdge < 4.0 * cells / 2)
            continue;
        const cv::Point2f centre = (c[0] + c[1] + c[2] + c[3]) * 0.25f;
        bool known = false;
        for (const auto& m : m_corners)
            known = known || cv::pointPolygonTest(m, centre, false) >= 0;
        if (known)
            continue;
        const std::vector<cv::Point2f> start = c;
        int id = -1;
        bool ok = false;
        for (int attempt = 0; attempt < 2 && !ok; ++attempt) {
            c = start;
            if (attempt == 1) {
                // The paper's outline: the black square of a quiet zone of
                // 1/8 of the side is 1/1.25 of it, about the same centre.
                for (auto& p : c)
                    p = centre + (p - centre) * 0.8f;
            }
            double edge = 1e9;
            for (int k = 0; k < 4; ++k)
                edge = std::min(edge, cv::norm(c[k] - c[(k + 1) % 4]));
            refineByEdges(gray, c, std::clamp(0.6 * edge / cells, 1.5, 10.0), &m_camera,
                          m_edgePoints);
            ok = decodeAt(gray, c, id);
        }
        if (!ok)
            continue;
        bool duplicate = false;
        for (std::size_t i = 0; i < m_ids.size(); ++i)
            duplicate = duplicate ||
                        (m_ids[i] == id && cv::pointPolygonTest(m_corners[i], centre, false) >= 0);
        if (duplicate)
            continue;
        m_corners.push_back(c);
        m_ids.push_back(id);
        ++m_secondLookFound;
    }
}

// ArUco3's search without OpenCV's decoding pyramid. OpenCV 4.6's ArUco3
// mode builds a Gaussian pyramid of the whole image, decodes each candidate
// in the coarsest level where it is still tau_c wide, and moves the corners
// down the levels with cornerSubPix; ThirdEye then refines them by edges
// and reads the failed candidates again at full resolution (the second
// look). Here the image is downscaled as cv::resize does (LinearResize) and
// size (aruco3SearchSize) and searched with ArUco3 off and the same gate on
// contour length (4 tau_c points, as a perimeter rate), so the candidates
// are the same; they are decoded in the search image itself (as fine as
// ArUco3's finest choice or finer) and mapped back with the pixel-centre
// convention (OpenCV scales by 1 / scale alone). The pyramid was about an
// eighth of detectMarkers' time (perf, bench_tracking_speed's tag36h11
// frames).
void ArucoBackend::search(const cv::Mat& img, const cv::Ptr<cv::aruco::DetectorParameters>& params,
                          bool rejected) {
    const cv::Mat* searched = &img;
    cv::Ptr<cv::aruco::DetectorParameters> used = params;
    const cv::Size s = aruco3SearchSize(*params, img.size());
    if (params->useAruco3Detection) {
        *m_plainParams = *params;
        m_plainParams->useAruco3Detection = false;
        m_plainParams->cornerRefinementMethod = cv::aruco::CORNER_REFINE_NONE;
        m_plainParams->minMarkerPerimeterRate =
            (4.0 * std::max(1, params->minSideLengthCanonicalImg) + 0.5) /
            std::max(s.width, s.height);
        used = m_plainParams;
        if (s != img.size()) {
            m_resize(img, m_search, s);
            searched = &m_search;
        } else if (autoWindows(m_options)) {
            // The smallest wanted marker is below tau_c, so the image is
            // searched as it is and one 7 px window is not enough: at
            // 640x480 (16 px markers, 1.8-2.7 px per cell) it lost 99
            // DICT_4X4_50 and 261 DICT_7X7_1000 markers of the phase sweep
            // that OpenCV's default found, 3 and 151 with OpenCV's windows
            // (bench_tracking_phase --size 640x480; docs/tracking.md).
            m_plainParams->adaptiveThreshWinSizeMin = kOpenCvWindowMin;
            m_plainParams->adaptiveThreshWinSizeMax = kOpenCvWindowMax;
        }
    }
    if (rejected)
        cv::aruco::detectMarkers(*searched, m_dictionary, m_corners, m_ids, used, m_rejected);
    else
        cv::aruco::detectMarkers(*searched, m_dictionary, m_corners, m_ids, used);
    if (searched == &img)
        return;
    const float sx = static_cast<float>(img.cols) / static_cast<float>(s.width),
                sy = static_cast<float>(img.rows) / static_cast<float>(s.height);
    // As OpenCV does for a search scaled by about 1/2 or less, cornerSubPix
    // on the full image (a 5x5 half-window above 1080 px, else 3x3; OpenCV
    // also on the levels between) before the edges are fitted: edges fitted
    // from the downscaled corners alone lost blurred markers
    // (bench_tracking_moving, three fast markers with motion blur: 183
    // marker-frames found by the full search, 196 with OpenCV's pyramid,
    // 198 with this).
    const bool subpix = std::lround(std::log2(std::max(sx, sy))) >= 1;
    const int win = std::max(img.cols, img.rows) > 1080 ? 5 : 3;
    for (auto& c : m_corners) {
        for (auto& p : c)
            p = cv::Point2f((p.x + 0.5f) * sx - 0.5f, (p.y + 0.5f) * sy - 0.5f);
        if (subpix)
            cv::cornerSubPix(img, c, cv::Size(win, win), cv::Size(-1, -1), m_subpixCriteria);
    }
}

void ArucoBackend::detect(const cv::Mat& gray, double minSidePx, cv::Point2f offset,
                          std::vector<Detection>& out) {
    cv::Ptr<cv::aruco::DetectorParameters> params = m_params;
    const double maxDim = std::max(gray.cols, gray.rows);
    // A marker that the frame's border clips is an open ring in ArUco3's
    // thresholded search image (the black runs on past the border), which
    // is no quadrilateral; OpenCV's full-resolution search still finds most.
    // Framed by white, the ring closes (measured on 1216 markers of 196 px
    // clipped by the border: 227 missed instead of 44... see
    // docs/tracking.md). Only the whole frame's search: the fast path's
    // regions are not clipped by the frame.
    // Not with detectinverted: white around a white-on-black marker's dark
    // surround makes OpenCV lose it (measured: found unframed, lost framed).
    const bool framed = framesWhole(gray, minSidePx);
    const cv::Mat& img = framed ? m_framed : gray;
    const bool scaled = m_options.minMarkerLengthRatio < 0; // else the user's fixed ratio
    const int frameW = framed ? aruco3FrameWidth(m_minFrame, gray.size(), *m_params,
                                                 scaled ? m_options.minMarkerSize * maxDim : -1.0,
                                                 m_options.minSideLengthCanonical)
                              : 0;
    const auto frameF = static_cast<float>(frameW);
    const cv::Point2f back(-frameF, -frameF);
    if (framed) {
        const cv::Size size(gray.cols + 2 * frameW, gray.rows + 2 * frameW);
        if (m_framed.size() != size) {
            m_framed.create(size, CV_8UC1);
            m_framed.setTo(255);
        }
        gray.copyTo(m_framed(cv::Rect(frameW, frameW, gray.cols, gray.rows)));
    }
    if (m_options.fast && scaled)
        aruco3Scale(*m_params, m_options.minMarkerSize * maxDim, std::max(img.cols, img.rows),
                    m_options.minSideLengthCanonical);
    if (minSidePx > 0) {
        // The fast path's hint, the same way, inside the region.
        aruco3Scale(*m_roiParams, minSidePx, maxDim, m_options.minSideLengthCanonical);
        params = m_roiParams;
    }
    m_corners.clear();
    m_ids.clear();
    m_rejected.clear();
    m_secondLookFound = 0;
    m_camera.offset = offset + back;
    const float frame = frameF + static_cast<float>(m_whitePad);
    m_content = frame > 0 ? cv::Rect2f(frame, frame, static_cast<float>(img.cols) - 2 * frame,
                                       static_cast<float>(img.rows) - 2 * frame)
                          : cv::Rect2f();
    const bool second = m_options.secondLook && params->useAruco3Detection;
    search(img, params, second);
    for (std::size_t i = m_ids.size(); i-- > 0;)
        if (isWhiteFrameOutline(m_corners[i], m_content, 3.0f)) {
            m_corners.erase(m_corners.begin() + static_cast<std::ptrdiff_t>(i));
            m_ids.erase(m_ids.begin() + static_cast<std::ptrdiff_t>(i));
        }
    if (second)
        secondLook(img, *params, minSidePx > 0 ? minSidePx : m_options.minMarkerSize * maxDim);
    refine(img, params->useAruco3Detection ? m_ownFast : m_ownFull);
    // OpenCV 4.6's AprilTag refinement keeps AprilTag's pixel convention
    // (centres at half-integers): its corners sit about +0.5 px off
    // (measured +0.43 px mean on the synthetic sweep, where subpix and
    // contour are within 0.003 px). Move them back to OpenCV's convention.
    const float shift =
        params->cornerRefinementMethod == cv::aruco::CORNER_REFINE_APRILTAG ? -0.5f : 0.0f;
    // A corner on the frame's edge may be where the frame cuts the marker,
    // not its corner: a rare code read there with a low margin had one 10
    // px off (DICT_6X6_250 at 140 px, 640x480), which the full margin drops.
    const cv::Rect2f content = m_content.area() > 0 ? m_content
                                                    : cv::Rect2f(0, 0, static_cast<float>(img.cols),
                                                                 static_cast<float>(img.rows));
    auto insideContent = [&](const std::vector<cv::Point2f>& quad) {
        constexpr float kEdge = 2.0f;
        return std::all_of(quad.begin(), quad.end(), [&](const cv::Point2f& p) {
            return p.x >= content.x + kEdge && p.y >= content.y + kEdge &&
                   p.x <= content.x + content.width - 1 - kEdge &&
                   p.y <= content.y + content.height - 1 - kEdge;
        });
    };
    for (std::size_t i = 0; i < m_ids.size(); ++i) {
        Detection d;
        d.id = m_ids[i];
        for (auto& p : m_corners[i])
            p += cv::Point2f(shift, shift);
        // How surely it reads as this id (CodeMargin.hpp): drops false ids.
        const int border = std::max(1, m_options.borderBits);
        CodeMargin q = arucoCodeMargin(img, m_corners[i], *m_dictionary, d.id, border,
                                       m_options.detectInverted);
        const CodeMargin first = q;
        if (m_options.minDecisionMargin > 0 && q.margin < m_options.minDecisionMargin) {
            // Perhaps the outline of the marker's paper (a narrow quiet
            // zone) read as the marker: try where its black border would
            // be, as the second look does; keep those corners if it reads.
            std::vector<cv::Point2f> inner = m_corners[i];
            const cv::Point2f centre = (inner[0] + inner[1] + inner[2] + inner[3]) * 0.25f;
            double edge = 1e9;
            for (int k = 0; k < 4; ++k) {
                inner[k] = centre + (inner[k] - centre) * 0.8f;
                edge = std::min(edge, cv::norm(m_corners[i][k] - m_corners[i][(k + 1) % 4]) * 0.8);
            }
            const int cells = m_dictionary->markerSize + 2 * border;
            std::vector<cv::Point2f> refined = inner;
            refineByEdges(img, refined, std::clamp(0.6 * edge / cells, 1.5, 10.0), &m_camera,
                          m_edgePoints);
            q = arucoCodeMargin(img, refined, *m_dictionary, d.id, border,
                                m_options.detectInverted);
            if (q.margin < m_options.minDecisionMargin) {
                refined = inner; // the edges may not refine on small markers
                q = arucoCodeMargin(img, refined, *m_dictionary, d.id, border,
                                    m_options.detectInverted);
            }
            if (q.margin >= m_options.minDecisionMargin) {
                m_corners[i] = refined;
            } else if (first.margin >= requiredMargin(m_options, *m_dictionary, first.hamming) &&
                       insideContent(m_corners[i])) {
                q = first; // a rare code, read surely enough where it was found
            } else {
                continue;
            }
        }
        d.hamming = q.hamming;
        d.decisionMargin = q.margin;
        for (int k = 0; k < 4; ++k)
            // In the searched image's pixels (framed: frameW px of white
            // around the frame), the shift already applied above.
            d.corners[static_cast<std::size_t>(k)] =
                m_corners[i][static_cast<std::size_t>(k)] + offset + back;
        out.push_back(d);
    }
}

bool ArucoBackend::framesWhole(const cv::Mat& gray, double minSidePx) const {
    return m_options.fast && minSidePx <= 0 && gray.type() == CV_8UC1 && !m_options.detectInverted;
}

void ArucoBackend::checkBoard(const BoardDefinition& board) const {
    if (arucoDictionaryId(board.dictionary) != arucoDictionaryId(m_options.dictionary))
        throw Error("tracker.board.dictionary (" + board.dictionary +
                    ") differs from tracker.aruco.dictionary (" + m_options.dictionary +
                    "): the tracker detects one dictionary; set both to the same name");
}

AutoArucoBackend::AutoArucoBackend(const TrackerOptions& options)
    : m_options(options), m_probe(std::make_unique<DictionaryProbe>(options)) {}

AutoArucoBackend::~AutoArucoBackend() = default;

void AutoArucoBackend::detect(const cv::Mat& gray, double minSidePx, cv::Point2f offset,
                              std::vector<Detection>& out) {
    if (!m_chosen) {
        // Before a choice there are no markers, so no fast-path regions:
        // every call is a whole frame.
        const int call = m_calls++;
        if (call >= kEveryFrame && (call - kEveryFrame) % kThenEvery != 0)
            return;
        m_probe->add(gray);
        const std::optional<DictionaryVote> v = m_probe->decision();
        if (!v)
            return;
        ArucoOptions a = m_options.aruco;
        a.dictionary = v->dictionary;
        a.borderBits =
            arucoBorderBits(m_options.borderWidth, arucoDictionary(v->dictionary)->markerSize);
        m_chosen = std::make_unique<ArucoBackend>(a);
        m_chosen->setCamera(m_K, m_D);
        std::string ids;
        for (int id : v->ids)
            ids += (ids.empty() ? "" : ", ") + std::to_string(id);
        logInfo("tracker: tracker.aruco.dictionary = auto chose " + v->dictionary + " (ids " + ids +
                " in " + std::to_string(v->frames) + " of " +
                std::to_string(m_probe->framesProbed()) + " probed frames)");
        m_probe.reset();
    }
    m_chosen->detect(gray, minSidePx, offset, out);
}

int AutoArucoBackend::idCount() const {
    return m_chosen ? m_chosen->idCount() : 1024;
}

std::string AutoArucoBackend::markerSet() const {
    return m_chosen ? m_chosen->markerSet() : "auto";
}

void AutoArucoBackend::checkBoard(const BoardDefinition& board) const {
    throw Error("tracker.aruco.dictionary = auto cannot be used with tracker.board: the board "
                "fixes the dictionary; set tracker.aruco.dictionary = " +
                board.dictionary);
}

void AutoArucoBackend::setCamera(const cv::Matx33d& K, const cv::Mat& distortion) {
    m_K = K;
    m_D = distortion.clone();
    if (m_chosen)
        m_chosen->setCamera(K, distortion);
}

namespace {

// Data bits along one side of a dictionary's markers (4 for DICT_4X4_50, ...).
int markerBits(const std::string& dictionary) {
    try {
        return arucoDictionary(dictionary)->markerSize;
    } catch (const Error& e) {
        throw Error(std::string("tracker.aruco.dictionary: ") + e.what());
    }
}

void describeAruco(Binder& tracker, TrackerOptions& o) {
    ArucoOptions& a = o.aruco;
    auto ar = tracker.group("aruco", "OpenCV ArUco backend (cv::aruco::DetectorParameters)");
    std::vector<std::string> dictionaries = arucoDictionaryNames();
    dictionaries.push_back("auto");
    ar.field("dictionary", &a.dictionary,
             "Marker dictionary; auto: probe the first frames in every family and keep the one "
             "whose markers decode (two ids, or one id in three frames; docs/tracking.md)")
        .oneOf(dictionaries);
    ar.field("cornerrefinement", &a.cornerRefinement,
             "Corner refinement: edges (ThirdEye: border edge lines at full resolution), subpix "
             "(cornerSubPix), contour, apriltag (OpenCV's; with fast = true only edges and "
             "subpix), none");
    ar.field("cornerrefinementwinsize", &a.cornerRefinementWinSize,
             "Half window of the corner refinement")
        .range(1, 50)
        .unit("px");
    ar.field("fast", &a.fast,
             "ArUco3 mode: search candidates in a downscaled image, refine at full resolution");
    ar.field("minsidelengthcanonical", &a.minSideLengthCanonical,
             "ArUco3: side of the smallest marker in the downscaled search image (tau_c), at "
             "most the smallest wanted marker's side")
        .range(8, 256)
        .unit("px");
    ar.field("minmarkersize", &a.minMarkerSize,
             "ArUco3: smallest marker side to find / larger image side; sets the downscaling "
             "(0.025: 48 px at 1920x1080, 16 px at 640x480)")
        .range(0, 1);
    ar.field("minmarkerlengthratio", &a.minMarkerLengthRatio,
             "ArUco3: OpenCV's minMarkerLengthRatioOriginalImg (tau_i) as is, overriding "
             "minmarkersize; -1: derived from minmarkersize")
        .range(-1, 1);
    ar.field("adaptivethreshconstant", &a.adaptiveThreshConstant,
             "Constant subtracted from the local mean when binarising")
        .range(0, 255)
        .unit("grey levels");
    ar.field("adaptivethreshwinsizemin", &a.adaptiveThreshWinSizeMin,
             "Smallest adaptive threshold window; 0 = auto (fast: one 7 px window where the "
             "search image is downscaled; else 3)")
        .range(0, 255)
        .unit("px");
    ar.field("adaptivethreshwinsizemax", &a.adaptiveThreshWinSizeMax,
             "Largest adaptive threshold window; 0 = auto (fast: 7 where the search image is "
             "downscaled; else 23)")
        .range(0, 255)
        .unit("px");
    ar.field("adaptivethreshwinsizestep", &a.adaptiveThreshWinSizeStep,
             "Step between threshold windows (one binarisation per window); 0 = auto (10)")
        .range(0, 255)
        .unit("px");
    ar.field("minmarkerperimeterrate", &a.minMarkerPerimeterRate,
             "Smallest marker perimeter / larger image side")
        .range(0, 4);
    ar.field("errorcorrectionrate", &a.errorCorrectionRate,
             "Share of the dictionary's error-correction capability used; -1: 0 for "
             "DICT_APRILTAG_16h5 and DICT_APRILTAG_25h9, 0.6 (OpenCV's) otherwise")
        .range(-1, 1);
    describeArucoDecisionMargin(ar, a);
    ar.field("detectinverted", &a.detectInverted, "Also find inverted (white on black) markers");
    ar.field("secondlook", &a.secondLook,
             "ArUco3: read the candidates OpenCV rejects again at full resolution (markers "
             "that fail to decode in the downscaled search image, and markers on paper with a "
             "narrow quiet zone); costs time only where a candidate was rejected");

    if (!tracker.reading())
        return;
    if (a.adaptiveThreshWinSizeMin > 0 && a.adaptiveThreshWinSizeMax > 0 &&
        a.adaptiveThreshWinSizeMax < a.adaptiveThreshWinSizeMin)
        throw Error("tracker.aruco.adaptivethreshwinsizemax (" +
                    std::to_string(a.adaptiveThreshWinSizeMax) +
                    ") must be >= tracker.aruco.adaptivethreshwinsizemin (" +
                    std::to_string(a.adaptiveThreshWinSizeMin) + ")");
    // borderwidth = b / (n + 2b) for b border bits around n data bits.
    // (auto: set when the dictionary is chosen)
    if (a.dictionary != "auto")
        a.borderBits = arucoBorderBits(o.borderWidth, markerBits(a.dictionary));
    if (o.backend == "aruco" && o.threshold >= 0)
        logWarning("tracker.threshold = " + std::to_string(o.threshold) +
                   " has no effect: ARToolKitPlus's fixed threshold has no counterpart in the "
                   "aruco backend, which binarises adaptively (tune "
                   "tracker.aruco.adaptivethreshconstant)");
}

} // namespace

DetectorBackend arucoDetectorBackend() {
    return {.name = "aruco",
            .describe = describeAruco,
            .create = [](const TrackerOptions& o) -> std::unique_ptr<MarkerDetector> {
                if (o.aruco.dictionary == "auto")
                    return std::make_unique<AutoArucoBackend>(o);
                return std::make_unique<ArucoBackend>(o.aruco);
            }};
}

} // namespace te
