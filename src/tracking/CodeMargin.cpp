#include "CodeMargin.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/markers/Dictionary.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>

namespace te {

namespace {

// Bilinear grey value at (x, y), clamped to the image.
float sampleClamped(const cv::Mat& g, float x, float y) {
    x = std::clamp(x, 0.0f, static_cast<float>(g.cols - 1));
    y = std::clamp(y, 0.0f, static_cast<float>(g.rows - 1));
    const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
    const float fx = x - static_cast<float>(x0), fy = y - static_cast<float>(y0);
    const uchar* r0 = g.ptr<uchar>(y0);
    const uchar* r1 = g.ptr<uchar>(std::min(y0 + 1, g.rows - 1));
    const int x1 = std::min(x0 + 1, g.cols - 1);
    return (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x1]) + fy * ((1 - fx) * r1[x0] + fx * r1[x1]);
}

struct Cell {
    float x = 0, y = 0; // centre, in cells from the marker's centre / half its side
    float mean = 0;
    bool white = false, border = false, used = true;
};

// Least squares v = a + b x + c y + k [white]: a shared gradient, a black
// level a and a contrast k. Returns false when it is not determined.
bool fitLevels(const std::vector<Cell>& cells, cv::Vec4d& p) {
    cv::Matx44d A = cv::Matx44d::zeros();
    cv::Vec4d r(0, 0, 0, 0);
    int whites = 0, blacks = 0;
    for (const Cell& c : cells) {
        if (!c.used)
            continue;
        const cv::Vec4d f(1, c.x, c.y, c.white ? 1 : 0);
        A += f * f.t();
        r += f * static_cast<double>(c.mean);
        (c.white ? whites : blacks) += 1;
    }
    if (whites == 0 || blacks < 3)
        return false;
    return cv::solve(A, r, p, cv::DECOMP_LU);
}

CodeMargin margin(const cv::Mat& gray, const std::vector<cv::Point2f>& c,
                  const cv::aruco::Dictionary& dict, int id, int border, bool inverted) {
    CodeMargin out;
    if (c.size() != 4 || gray.empty() || id < 0 || id >= dict.bytesList.rows)
        return out;
    const int bits = dict.markerSize, n = bits + 2 * border;
    const cv::Mat code = cv::aruco::Dictionary::getBitsFromByteList(dict.bytesList.row(id), bits);
    // Marker coordinates in cells (0..n) -> image.
    const std::array<cv::Point2f, 4> src = {
        cv::Point2f(0, 0), cv::Point2f(static_cast<float>(n), 0),
        cv::Point2f(static_cast<float>(n), static_cast<float>(n)),
        cv::Point2f(0, static_cast<float>(n))};
    const cv::Matx33d H(cv::getPerspectiveTransform(src.data(), c.data()));
    // 2x2 samples per cell, at 0.4 and 0.6 of it: its centre, where blur
    // across cell edges counts least (more samples cost time and changed
    // nothing measurable on bench_tracking_margin).
    constexpr int s = 2;
    // Mean grey of cell (x, y) (may lie outside the marker); false when a
    // sample is outside the image.
    auto cellMean = [&](int x, int y, float& mean) {
        float sum = 0;
        for (int j = 0; j < s; ++j)
            for (int i = 0; i < s; ++i) {
                const double u = x + 0.4 + 0.2 * i, v = y + 0.4 + 0.2 * j;
                const double w = H(2, 0) * u + H(2, 1) * v + H(2, 2);
                const double px = (H(0, 0) * u + H(0, 1) * v + H(0, 2)) / w,
                             py = (H(1, 0) * u + H(1, 1) * v + H(1, 2)) / w;
                // Written so that NaN (degenerate corners) counts as outside.
                if (!(px >= 0 && py >= 0 && px <= gray.cols - 1 && py <= gray.rows - 1))
                    return false;
                sum += sampleClamped(gray, static_cast<float>(px), static_cast<float>(py));
            }
        mean = sum / static_cast<float>(s * s);
        if (inverted)
            mean = 255.0f - mean;
        return true;
    };
    std::vector<Cell> cells;
    cells.reserve(static_cast<std::size_t>(n * n));
    const float half = 0.5f * static_cast<float>(n);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            Cell cell;
            cell.border = x < border || y < border || x >= n - border || y >= n - border;
            cell.white = !cell.border && code.at<uchar>(y - border, x - border) != 0;
            cell.x = (static_cast<float>(x) + 0.5f - half) / half;
            cell.y = (static_cast<float>(y) + 0.5f - half) / half;
            if (!cellMean(x, y, cell.mean))
                cellMean(std::clamp(x, 0, n - 1), std::clamp(y, 0, n - 1), cell.mean);
            cells.push_back(cell);
        }
    // The quiet zone: the ring of cells just outside the black border (the
    // parts inside the image).
    std::vector<Cell> ring;
    for (int y = -1; y <= n; ++y)
        for (int x = -1; x <= n; ++x) {
            Cell cell;
            if ((x >= 0 && x < n && y >= 0 && y < n) || !cellMean(x, y, cell.mean))
                continue;
            cell.x = (static_cast<float>(x) + 0.5f - half) / half;
            cell.y = (static_cast<float>(y) + 0.5f - half) / half;
            ring.push_back(cell);
        }
    // The grid's inner vertices: where the four cells around one have the
    // same colour it is as far from an edge between colours as an
    // isolated cell's centre or farther, so blur hardly moves it; a pattern
    // that is not made of uniform cells (a thin bright outline read as a
    // block of white cells) fails there.
    struct Vertex {
        int i, j;
        float x, y, mean;
    };
    std::vector<Vertex> vertices;
    for (int j = 1; j < n; ++j)
        for (int i = 1; i < n; ++i) {
            const bool w = cells[static_cast<std::size_t>(j * n + i)].white;
            if (cells[static_cast<std::size_t>((j - 1) * n + i - 1)].white != w ||
                cells[static_cast<std::size_t>((j - 1) * n + i)].white != w ||
                cells[static_cast<std::size_t>(j * n + i - 1)].white != w)
                continue;
            float sum = 0;
            bool inside = true;
            for (const double du : {-0.1, 0.1})
                for (const double dv : {-0.1, 0.1}) {
                    const double u = i + du, v = j + dv;
                    const double ww = H(2, 0) * u + H(2, 1) * v + H(2, 2);
                    const double px = (H(0, 0) * u + H(0, 1) * v + H(0, 2)) / ww,
                                 py = (H(1, 0) * u + H(1, 1) * v + H(1, 2)) / ww;
                    // NaN (degenerate corners) counts as outside.
                    inside =
                        inside && px >= 0 && py >= 0 && px <= gray.cols - 1 && py <= gray.rows - 1;
                    if (inside)
                        sum += sampleClamped(gray, static_cast<float>(px), static_cast<float>(py));
                }
            if (!inside)
                continue;
            float mean = sum / 4;
            if (inverted)
                mean = 255.0f - mean;
            vertices.push_back({i, j, (static_cast<float>(i) - half) / half,
                                (static_cast<float>(j) - half) / half, mean});
        }
    // Two rounds: the second fit leaves out the data cells the first one
    // put on the wrong side (corrected bits), which would bias the levels.
    cv::Vec4d p;
    for (int round = 0; round < 2; ++round) {
        if (!fitLevels(cells, p) || p[3] <= 1e-6) {
            return CodeMargin{}; // no white above black: not this code
        }
        // White is the brighter of the white cells' level and the quiet
        // zone's (its median, less the gradient): a pattern whose "white"
        // cells are dimmer than the paper around it (thin bright strokes on
        // a dark symbol) reads less surely than a printed marker's.
        double quiet = 0;
        if (ring.size() >= 8) {
            std::vector<double> q;
            for (const Cell& r : ring)
                q.push_back(r.mean - p[1] * r.x - p[2] * r.y - p[0]);
            std::nth_element(q.begin(), q.begin() + static_cast<long>(q.size() / 2), q.end());
            quiet = q[q.size() / 2];
        }
        const double h = 0.5 * std::max(p[3], quiet);
        out = CodeMargin{};
        out.contrast = static_cast<float>(p[3]);
        out.quietContrast = static_cast<float>(quiet);
        float dataMin = 1e9f, borderMin = 1e9f;
        for (Cell& cell : cells) {
            const double t = p[0] + p[1] * cell.x + p[2] * cell.y + h;
            const float m = static_cast<float>((cell.white ? cell.mean - t : t - cell.mean) / h);
            if (cell.border) {
                borderMin = std::min(borderMin, m);
            } else if (m < 0) {
                ++out.hamming;
                cell.used = false;
            } else {
                dataMin = std::min(dataMin, m);
                cell.used = true;
            }
        }
        float vertexMin = 1e9f;
        for (const Vertex& v : vertices) {
            // Not beside a corrected cell (its colour is not the code's).
            if (!cells[static_cast<std::size_t>(v.j * n + v.i)].used ||
                !cells[static_cast<std::size_t>((v.j - 1) * n + v.i - 1)].used ||
                !cells[static_cast<std::size_t>((v.j - 1) * n + v.i)].used ||
                !cells[static_cast<std::size_t>(v.j * n + v.i - 1)].used)
                continue;
            const bool w = cells[static_cast<std::size_t>(v.j * n + v.i)].white;
            const double t = p[0] + p[1] * v.x + p[2] * v.y + h;
            vertexMin = std::min(vertexMin, static_cast<float>((w ? v.mean - t : t - v.mean) / h));
        }
        out.dataMargin = dataMin > 1e8f ? 0 : dataMin;
        out.borderMargin = borderMin;
        out.vertexMargin = vertexMin > 1e8f ? 1 : vertexMin;
        // At worst on the threshold: what is below is a border cell read
        // wrong (OpenCV tolerates some), no less certain.
        out.margin = std::max(0.0f, std::min({out.dataMargin, out.borderMargin, out.vertexMargin}));
    }
    return out;
}

} // namespace

CodeMargin arucoCodeMargin(const cv::Mat& gray, const std::vector<cv::Point2f>& corners,
                           const cv::aruco::Dictionary& dict, int id, int border,
                           bool alsoInverted) {
    CodeMargin q = margin(gray, corners, dict, id, border, false);
    if (alsoInverted && q.margin <= 0) { // 0 also when no black/white fit reads it
        const CodeMargin i = margin(gray, corners, dict, id, border, true);
        if (i.margin > q.margin)
            q = i;
    }
    return q;
}

double chanceOfCode(const cv::aruco::Dictionary& dict, int hamming, bool alsoInverted) {
    const int n = dict.markerSize * dict.markerSize;
    // Patterns within `hamming` bits of one code: sum of C(n, k), k <= hamming.
    double within = 0, binomial = 1;
    for (int k = 0; k <= std::min(hamming, n); ++k) {
        within += binomial;
        binomial = binomial * (n - k) / (k + 1);
    }
    const double codes = 4.0 * dict.bytesList.rows * (alsoInverted ? 2 : 1);
    return std::min(1.0, codes * within / std::ldexp(1.0, n));
}

double requiredMargin(const ArucoOptions& o, const cv::aruco::Dictionary& dict, int hamming) {
    // One in a million: a textured frame gives the decoder some hundred
    // candidates, so a read this rare comes by chance about once in
    // 10,000 such frames before the margin (which must still be above
    // rareCodeMargin: every cell on its code's side) looks at it.
    constexpr double kRareCode = 1e-6;
    if (o.rareCodeMargin < o.minDecisionMargin &&
        chanceOfCode(dict, std::max(0, hamming), o.detectInverted) < kRareCode)
        return o.rareCodeMargin;
    return o.minDecisionMargin;
}

double arucoRequiredMargin(const ArucoOptions& o, int hamming) {
    return requiredMargin(o, *arucoDictionary(o.dictionary), hamming);
}

void describeArucoDecisionMargin(Binder& ar, ArucoOptions& a) {
    ar.field("mindecisionmargin", &a.minDecisionMargin,
             "Drop markers whose least certain cell or grid vertex is closer to the black/white "
             "threshold than this fraction of half the black-white contrast (1: every cell as "
             "dark or bright as the marker's levels; 0 keeps all; the default is chosen from "
             "bench_tracking_margin, docs/tracking.md)")
        .range(0, 1);
    ar.field("rarecodemargin", &a.rareCodeMargin,
             "The decision margin that suffices instead when the code read is too rare to come "
             "by chance (fewer than one in a million random bit patterns within its corrected "
             "bits of a code: DICT_6X6_* and larger at 0-1 bits; blurred markers of 2-3 px per "
             "cell read so); at most mindecisionmargin (docs/tracking.md)")
        .range(0, 1);
}

} // namespace te
