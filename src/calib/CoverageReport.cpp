#include <algorithm>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <thirdeye/calib/CoverageReport.hpp>

namespace te {
namespace {

const char* kRegionNames[3][3] = {{"top-left", "top", "top-right"},
                                  {"left", "centre", "right"},
                                  {"bottom-left", "bottom", "bottom-right"}};

std::string joinAnd(const std::vector<std::string>& parts) {
    std::string out;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        if (i > 0)
            out += i + 1 == parts.size() ? " and " : ", ";
        out += parts[i];
    }
    return out;
}

// Splits text into lines that putText can draw within `width` pixels.
std::vector<std::string> wrap(const std::string& text, int width, double scale) {
    std::vector<std::string> lines;
    std::string line, word;
    auto fits = [&](const std::string& s) {
        int base = 0;
        return cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base).width <= width;
    };
    for (std::size_t i = 0; i <= text.size(); ++i) {
        if (i < text.size() && text[i] != ' ') {
            word += text[i];
            continue;
        }
        const std::string candidate = line.empty() ? word : line + " " + word;
        if (!line.empty() && !fits(candidate)) {
            lines.push_back(line);
            line = word;
        } else {
            line = candidate;
        }
        word.clear();
    }
    if (!line.empty())
        lines.push_back(line);
    return lines;
}

// Hershey fonts are ASCII only.
std::string ascii(std::string s) {
    const std::string dash = "\u2014";
    for (std::size_t p; (p = s.find(dash)) != std::string::npos;)
        s.replace(p, dash.size(), "-");
    return s;
}

// Cells and cells holding a corner per region of the 3x3 split; a cell
// belongs to the region its centre falls in.
void regionStats(const cv::Mat1i& counts, int hit[3][3], int cells[3][3]) {
    for (int y = 0; y < counts.rows; ++y)
        for (int x = 0; x < counts.cols; ++x) {
            const int ry = std::min(2, (2 * y + 1) * 3 / (2 * counts.rows));
            const int rx = std::min(2, (2 * x + 1) * 3 / (2 * counts.cols));
            ++cells[ry][rx];
            if (counts(y, x) > 0)
                ++hit[ry][rx];
        }
}

} // namespace

CoverageReport::CoverageReport(cv::Size imageSize, cv::Size grid)
    : m_imageSize(imageSize), m_grid(grid.width > 0 && grid.height > 0 ? grid : cv::Size(12, 9)),
      m_counts(m_grid.height, m_grid.width, 0) {}

int CoverageReport::cellOf(cv::Point2f p) const {
    if (m_imageSize.width <= 0 || m_imageSize.height <= 0)
        return -1;
    if (!(p.x >= 0 && p.y >= 0 && p.x < m_imageSize.width && p.y < m_imageSize.height))
        return -1;
    const int cx =
        std::min(m_grid.width - 1, static_cast<int>(p.x * m_grid.width / m_imageSize.width));
    const int cy =
        std::min(m_grid.height - 1, static_cast<int>(p.y * m_grid.height / m_imageSize.height));
    return cy * m_grid.width + cx;
}

void CoverageReport::addView(const std::vector<cv::Point2f>& corners) {
    m_views.push_back(corners);
    for (const auto& p : corners) {
        const int c = cellOf(p);
        if (c >= 0)
            ++m_counts(c / m_grid.width, c % m_grid.width);
    }
}

int CoverageReport::cellsHit() const {
    return cv::countNonZero(m_counts);
}

double CoverageReport::fraction() const {
    return static_cast<double>(cellsHit()) / (m_grid.width * m_grid.height);
}

std::vector<std::string> CoverageReport::emptyRegions() const {
    std::vector<std::string> out;
    int hit[3][3] = {}, cells[3][3] = {};
    regionStats(m_counts, hit, cells);
    for (int ry = 0; ry < 3; ++ry)
        for (int rx = 0; rx < 3; ++rx)
            if (cells[ry][rx] > 0 && hit[ry][rx] == 0)
                out.emplace_back(kRegionNames[ry][rx]);
    return out;
}

std::vector<std::string> CoverageReport::sparseRegions() const {
    std::vector<std::string> out;
    int hit[3][3] = {}, cells[3][3] = {};
    regionStats(m_counts, hit, cells);
    for (int ry = 0; ry < 3; ++ry)
        for (int rx = 0; rx < 3; ++rx)
            if (hit[ry][rx] > 0 && 2 * hit[ry][rx] < cells[ry][rx])
                out.emplace_back(kRegionNames[ry][rx]);
    return out;
}

std::string CoverageReport::summary() const {
    char buf[160];
    std::snprintf(
        buf, sizeof buf, "corners cover %.0f %% of the image (%d of %d cells of a %dx%d grid)",
        100.0 * fraction(), cellsHit(), m_grid.width * m_grid.height, m_grid.width, m_grid.height);
    return buf;
}

std::string CoverageReport::advice() const {
    if (cellsHit() == 0)
        return "no corners yet \u2014 hold the board in front of the camera";
    const auto empty = emptyRegions();
    const auto sparse = sparseRegions();
    std::string out;
    if (!empty.empty())
        out = "no corners in the " + joinAnd(empty);
    if (!sparse.empty())
        out += (out.empty() ? "few corners in the " : "; few in the ") + joinAnd(sparse);
    if (out.empty())
        return "corners reach every part of the image; for more accuracy add views with the "
               "board tilted";
    return out + " \u2014 hold the board there next";
}

cv::Mat CoverageReport::render() const {
    const cv::Size size =
        m_imageSize.width > 0 && m_imageSize.height > 0 ? m_imageSize : cv::Size(640, 480);
    cv::Mat img(size, CV_8UC3, cv::Scalar(255, 255, 255));
    double maxCount = 1;
    cv::minMaxLoc(m_counts, nullptr, &maxCount);
    maxCount = std::max(1.0, maxCount);
    for (int y = 0; y < m_grid.height; ++y)
        for (int x = 0; x < m_grid.width; ++x) {
            const cv::Point a(x * size.width / m_grid.width, y * size.height / m_grid.height);
            const cv::Point b((x + 1) * size.width / m_grid.width,
                              (y + 1) * size.height / m_grid.height);
            const int n = m_counts(y, x);
            cv::Scalar colour(205, 205, 255); // empty: light red (BGR)
            if (n > 0) {
                const double t = 0.3 + 0.7 * n / maxCount;
                colour = cv::Scalar(235 - 150 * t, 250 - 60 * t, 235 - 150 * t);
            }
            cv::rectangle(img, a, b - cv::Point(1, 1), colour, cv::FILLED);
        }
    for (int x = 0; x <= m_grid.width; ++x) {
        const int px = std::min(size.width - 1, x * size.width / m_grid.width);
        cv::line(img, {px, 0}, {px, size.height - 1}, cv::Scalar(215, 215, 215), 1);
    }
    for (int y = 0; y <= m_grid.height; ++y) {
        const int py = std::min(size.height - 1, y * size.height / m_grid.height);
        cv::line(img, {0, py}, {size.width - 1, py}, cv::Scalar(215, 215, 215), 1);
    }
    for (int i = 1; i < 3; ++i) { // the 3x3 regions the advice names
        cv::line(img, {i * size.width / 3, 0}, {i * size.width / 3, size.height - 1},
                 cv::Scalar(120, 120, 120), 1);
        cv::line(img, {0, i * size.height / 3}, {size.width - 1, i * size.height / 3},
                 cv::Scalar(120, 120, 120), 1);
    }
    static const cv::Scalar palette[] = {{180, 60, 30}, {30, 120, 220}, {150, 40, 150},
                                         {40, 140, 40}, {20, 20, 180},  {140, 120, 0}};
    const int dot = std::max(2, size.width / 320);
    for (std::size_t v = 0; v < m_views.size(); ++v) {
        const cv::Scalar c = palette[v % 6];
        if (m_views[v].size() >= 3) {
            std::vector<cv::Point2f> hull;
            cv::convexHull(m_views[v], hull);
            std::vector<cv::Point> poly(hull.begin(), hull.end());
            cv::polylines(img, poly, true, c, 1, cv::LINE_AA);
        }
        for (const auto& p : m_views[v])
            cv::circle(img, p, dot, c, cv::FILLED, cv::LINE_AA);
    }
    const double scale = std::max(0.35, size.width / 1400.0);
    const int lineH = static_cast<int>(30 * scale) + 4;
    for (const auto& r : emptyRegions()) {
        for (int ry = 0; ry < 3; ++ry)
            for (int rx = 0; rx < 3; ++rx)
                if (r == kRegionNames[ry][rx]) {
                    const std::string t = "no corners";
                    int base = 0;
                    const cv::Size ts =
                        cv::getTextSize(t, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base);
                    const cv::Point at((2 * rx + 1) * size.width / 6 - ts.width / 2,
                                       (2 * ry + 1) * size.height / 6 + ts.height / 2);
                    cv::putText(img, t, at, cv::FONT_HERSHEY_SIMPLEX, scale, {30, 30, 160}, 1,
                                cv::LINE_AA);
                }
    }
    std::vector<std::string> lines = wrap(ascii(summary()), size.width - 16, scale);
    for (const auto& l : wrap(ascii(advice()), size.width - 16, scale))
        lines.push_back(l);
    const int boxH = static_cast<int>(lines.size()) * lineH + 8;
    cv::Mat band = img(cv::Rect(0, 0, size.width, std::min(boxH, size.height)));
    band = band * 0.25 + cv::Scalar(191, 191, 191);
    for (std::size_t i = 0; i < lines.size(); ++i)
        cv::putText(img, lines[i], {8, 4 + static_cast<int>(i + 1) * lineH - 6},
                    cv::FONT_HERSHEY_SIMPLEX, scale, {0, 0, 0}, 1, cv::LINE_AA);
    return img;
}

} // namespace te
