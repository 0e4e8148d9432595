#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <numeric>
#include <opencv2/aruco.hpp>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <thirdeye/calib/Calibrator.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/markers/Board.hpp>
#include <thirdeye/markers/Dictionary.hpp>

namespace te {
namespace {

std::string px(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f px", v);
    return buf;
}

std::string sizeText(cv::Size s) {
    return std::to_string(s.width) + "x" + std::to_string(s.height);
}

double median(std::vector<double> v) {
    if (v.empty())
        return 0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string localTimeIso() {
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    localtime_r(&now, &tm);
    char buf[64];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S%z", &tm);
    return buf;
}

// The largest complete block (at least 3x3) of corners of a ChArUco corner
// grid, in row-major order, for estimateChessboardSharpness.
bool largestFullBlock(const std::vector<int>& ids, const std::vector<cv::Point2f>& pts, int gw,
                      int gh, std::vector<cv::Point2f>& block, cv::Size& blockSize) {
    std::vector<int> present(static_cast<std::size_t>(gw * gh), 0);
    std::vector<cv::Point2f> at(static_cast<std::size_t>(gw * gh));
    for (std::size_t i = 0; i < ids.size(); ++i)
        if (ids[i] >= 0 && ids[i] < gw * gh) {
            present[ids[i]] = 1;
            at[ids[i]] = pts[i];
        }
    // Prefix sums make each rectangle test O(1).
    std::vector<int> sum(static_cast<std::size_t>((gw + 1) * (gh + 1)), 0);
    auto S = [&](int x, int y) -> int& { return sum[static_cast<std::size_t>(y * (gw + 1) + x)]; };
    for (int y = 0; y < gh; ++y)
        for (int x = 0; x < gw; ++x)
            S(x + 1, y + 1) = present[y * gw + x] + S(x, y + 1) + S(x + 1, y) - S(x, y);
    int best = 0, bx0 = 0, by0 = 0, bx1 = 0, by1 = 0;
    for (int y0 = 0; y0 < gh; ++y0)
        for (int y1 = y0 + 2; y1 < gh; ++y1)
            for (int x0 = 0; x0 < gw; ++x0)
                for (int x1 = x0 + 2; x1 < gw; ++x1) {
                    const int area = (x1 - x0 + 1) * (y1 - y0 + 1);
                    if (area <= best)
                        continue;
                    const int n = S(x1 + 1, y1 + 1) - S(x0, y1 + 1) - S(x1 + 1, y0) + S(x0, y0);
                    if (n == area)
                        best = area, bx0 = x0, by0 = y0, bx1 = x1, by1 = y1;
                }
    if (best == 0)
        return false;
    block.clear();
    for (int y = by0; y <= by1; ++y)
        for (int x = bx0; x <= bx1; ++x)
            block.push_back(at[y * gw + x]);
    blockSize = {bx1 - bx0 + 1, by1 - by0 + 1};
    return true;
}

bool collinear(const std::vector<cv::Point3f>& p) {
    if (p.size() < 3)
        return true;
    const cv::Point3f a = p[0];
    std::size_t j = 1;
    while (j < p.size() && cv::norm(p[j] - a) < 1e-12)
        ++j;
    if (j == p.size())
        return true;
    const cv::Point3f d = p[j] - a;
    for (std::size_t i = j + 1; i < p.size(); ++i) {
        const cv::Point3f e = p[i] - a;
        if (std::abs(d.x * e.y - d.y * e.x) > 1e-9 * (cv::norm(d) * cv::norm(e) + 1e-30))
            return false;
    }
    return true;
}

// Mean grey value over a 5x5 grid of points around the square whose grid
// coordinates are (cx, cy) +- 0.125 (lens distortion bends the
// extrapolated grid), mapped by H; false when a point is
// outside the image.
bool squareLevel(const cv::Mat& g, const cv::Matx33d& H, double cx, double cy, double& level) {
    double sum = 0;
    for (int v = -2; v <= 2; ++v)
        for (int u = -2; u <= 2; ++u) {
            const cv::Vec3d p = H * cv::Vec3d(cx + 0.0625 * u, cy + 0.0625 * v, 1.0);
            if (!(std::abs(p[2]) > 1e-12))
                return false;
            const double x = p[0] / p[2], y = p[1] / p[2];
            if (!(x >= 0 && y >= 0 && x <= g.cols - 2 && y <= g.rows - 2))
                return false;
            const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
            const double fx = x - x0, fy = y - y0;
            const uchar* r0 = g.ptr<uchar>(y0);
            const uchar* r1 = g.ptr<uchar>(y0 + 1);
            sum += (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x0 + 1]) +
                   fy * ((1 - fx) * r1[x0] + fx * r1[x0 + 1]);
        }
    level = sum / 25;
    return true;
}

} // namespace

GridContinuation chessboardContinuation(const cv::Mat& grey, cv::Size size,
                                        const std::vector<cv::Point2f>& corners) {
    GridContinuation out;
    const int w = size.width, h = size.height;
    if (w < 2 || h < 2 || static_cast<int>(corners.size()) != w * h || grey.type() != CV_8UC1)
        return out;
    auto at = [&](int x, int y) { return corners[static_cast<std::size_t>(y * w + x)]; };
    // The checker's parity and contrast from the inner squares (their
    // centres are the means of their four corners).
    double sums[2] = {0, 0};
    int counts[2] = {0, 0};
    for (int y = 0; y + 1 < h; ++y)
        for (int x = 0; x + 1 < w; ++x) {
            std::vector<cv::Point2f> src = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
            std::vector<cv::Point2f> dst = {at(x, y), at(x + 1, y), at(x + 1, y + 1), at(x, y + 1)};
            const cv::Matx33d H(cv::getPerspectiveTransform(src, dst));
            double level = 0;
            if (squareLevel(grey, H, 0.5, 0.5, level)) {
                sums[(x + y) % 2] += level;
                ++counts[(x + y) % 2];
            }
        }
    if (counts[0] == 0 || counts[1] == 0)
        return out;
    const double m0 = sums[0] / counts[0], m1 = sums[1] / counts[1];
    const double contrast = std::abs(m0 - m1), mid = 0.5 * (m0 + m1);
    if (contrast < 20)
        return out; // too flat to tell
    const int darkParity = m0 < m1 ? 0 : 1;

    // Side k: 0 top, 1 bottom, 2 left, 3 right. Ring r = 1 is the found
    // pattern's own outer squares (a check of the prediction), r >= 2 lies
    // beyond it.
    for (int side = 0; side < 4; ++side) {
        const bool rows = side < 2;
        const int n = rows ? h : w, along = rows ? w : h;
        const int k0 = (side == 0 || side == 2) ? 0 : std::max(0, n - 3);
        const int k1 = std::min(n, k0 + 3);
        std::vector<cv::Point2f> src, dst;
        for (int k = k0; k < k1; ++k)
            for (int a = 0; a < along; ++a) {
                const int x = rows ? a : k, y = rows ? k : a;
                src.emplace_back(static_cast<float>(x), static_cast<float>(y));
                dst.push_back(at(x, y));
            }
        const cv::Mat Hm = cv::findHomography(src, dst, 0);
        if (Hm.empty())
            continue;
        const cv::Matx33d H(Hm);
        int extra = 0;
        for (int r = 1; r <= 12; ++r) {
            // The ring's square index across the side (grid units: square
            // j spans [j, j + 1]).
            const int j = (side == 0 || side == 2) ? -r : n - 2 + r;
            int evaluated = 0, matched = 0, nd = 0, nl = 0;
            double sd = 0, sl = 0;
            for (int i = -1; i < along; ++i) {
                const int sx = rows ? i : j, sy = rows ? j : i;
                double level = 0;
                if (!squareLevel(grey, H, sx + 0.5, sy + 0.5, level))
                    continue;
                ++evaluated;
                const bool dark = (((sx + sy) % 2) + 2) % 2 == darkParity;
                matched += (level < mid) == dark ? 1 : 0;
                (dark ? sd : sl) += level;
                ++(dark ? nd : nl);
            }
            const bool enough = evaluated >= std::max(3, (along + 2) / 2) && nd > 0 && nl > 0;
            const bool checker =
                enough && matched >= 0.8 * evaluated && sl / nl - sd / nd >= 0.3 * contrast;
            if (r == 1) {
                if (!checker)
                    break; // the prediction does not fit the board itself
                continue;
            }
            if (!checker)
                break;
            ++extra;
        }
        (side == 0 ? out.top : side == 1 ? out.bottom : side == 2 ? out.left : out.right) = extra;
    }
    return out;
}

cv::Size detectChessboardSize(const cv::Mat& grey) {
    std::vector<cv::Point2f> seed;
    cv::Mat meta;
    if (!cv::findChessboardCornersSB(grey, {3, 3}, seed, cv::CALIB_CB_LARGER, meta) ||
        meta.total() != seed.size())
        return {};
    const cv::Size seedSize(meta.cols, meta.rows);
    const cv::Size grown = chessboardContinuation(grey, seedSize, seed).size(seedSize);
    // Candidates near the grown size, largest first; each must be found by
    // the classic detector (the one the calibration uses) and not continue.
    std::vector<cv::Size> tried;
    std::vector<cv::Size> candidates;
    for (int dw = 0; dw <= 2; ++dw)
        for (int dh = 0; dh <= 2; ++dh)
            if (grown.width - dw >= 3 && grown.height - dh >= 3)
                candidates.emplace_back(grown.width - dw, grown.height - dh);
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](cv::Size a, cv::Size b) { return a.area() > b.area(); });
    const int flags =
        cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK;
    std::vector<cv::Point2f> corners;
    for (std::size_t c = 0; c < candidates.size() && c < 12; ++c) {
        const cv::Size s = candidates[c];
        if (std::find(tried.begin(), tried.end(), s) != tried.end())
            continue;
        tried.push_back(s);
        if (!cv::findChessboardCorners(grey, s, corners, flags))
            continue;
        const GridContinuation more = chessboardContinuation(grey, s, corners);
        if (!more.continues())
            return s.width >= s.height ? s : cv::Size(s.height, s.width);
        // A sub-grid: try the size it points to once.
        const cv::Size bigger = more.size(s);
        if (std::find(tried.begin(), tried.end(), bigger) == tried.end())
            candidates.insert(candidates.begin() + static_cast<std::ptrdiff_t>(c) + 1, bigger);
    }
    return {};
}

namespace {

std::string continuationText(const GridContinuation& g) {
    std::string out;
    auto part = [&](int n, const char* what, const char* where) {
        if (n <= 0)
            return;
        out += (out.empty() ? "" : ", ") + std::to_string(n) + " more " + what +
               (n == 1 ? "" : "s") + " " + where;
    };
    part(g.top, "row", "at the top");
    part(g.bottom, "row", "at the bottom");
    part(g.left, "column", "on the left");
    part(g.right, "column", "on the right");
    return out;
}

} // namespace

std::string CalibrationPattern::describe() const {
    char buf[200];
    if (type == PatternType::Chessboard && size.area() == 0)
        std::snprintf(buf, sizeof buf,
                      "chessboard (inner corners found from the views), square %.1f mm",
                      squareSize * 1000);
    else if (type == PatternType::Chessboard)
        std::snprintf(buf, sizeof buf, "chessboard %dx%d inner corners, square %.1f mm", size.width,
                      size.height, squareSize * 1000);
    else
        std::snprintf(buf, sizeof buf,
                      "ChArUco board %dx%d squares, square %.1f mm, marker %.1f mm, %s", size.width,
                      size.height, squareSize * 1000, markerSize * 1000, dictionary.c_str());
    return buf;
}

int CalibrationPattern::cornerCount() const {
    return type == PatternType::Chessboard ? size.area() : (size.width - 1) * (size.height - 1);
}

struct Calibrator::Impl {
    CalibratorOptions o;
    cv::Ptr<cv::aruco::Dictionary> dict;
    cv::Ptr<cv::aruco::CharucoBoard> board;
    cv::Ptr<cv::aruco::DetectorParameters> params;
    std::vector<cv::Point3f> chessObject;
    cv::Size imageSize;
    std::vector<ViewReport> views;
    struct Detection {
        std::size_t view = 0;
        std::vector<cv::Point2f> image;
        std::vector<cv::Point3f> object;
        std::vector<int> ids;
    };
    std::vector<Detection> detections; // accepted views
    cv::Mat grey;                      // reused between views

    bool detect(const cv::Mat& g, Detection& d, ViewReport& r);
    void setChessboardSize(cv::Size size) {
        o.pattern.size = size;
        chessObject.clear();
        for (int y = 0; y < size.height; ++y)
            for (int x = 0; x < size.width; ++x)
                chessObject.emplace_back(static_cast<float>(x * o.pattern.squareSize),
                                         static_cast<float>(y * o.pattern.squareSize), 0.0f);
    }
    bool tooSimilar(const Detection& d, ViewReport& r) const;
};

Calibrator::Calibrator(CalibratorOptions options) : m_impl(std::make_unique<Impl>()) {
    Impl& m = *m_impl;
    m.o = std::move(options);
    const CalibrationPattern& p = m.o.pattern;
    if (!(p.squareSize > 0))
        throw Error("calibration pattern: the square size must be > 0 (--square)");
    if (m.o.minViews < 1)
        throw Error("calibration: at least 1 view is needed (--min-views)");
    if (m.o.coverageGrid.width < 1 || m.o.coverageGrid.height < 1)
        throw Error("calibration: the coverage grid needs at least 1x1 cells");
    if (p.type == PatternType::Chessboard) {
        if (p.size.area() == 0 && p.size.width == 0 && p.size.height == 0)
            return; // auto: the first view with a board sets it (setChessboardSize)
        if (p.size.width < 3 || p.size.height < 3)
            throw Error("chessboard size " + sizeText(p.size) +
                        ": give the inner corners, at least 3x3 (--size; a board of 10x7 "
                        "squares has 9x6 inner corners)");
        m.setChessboardSize(p.size);
        return;
    }
    if (p.size.width < 3 || p.size.height < 3)
        throw Error("ChArUco board size " + sizeText(p.size) +
                    ": give the squares (columns x rows), at least 3x3 (--size)");
    if (!(p.markerSize > 0) || p.markerSize >= p.squareSize)
        throw Error("ChArUco marker side (--marker) must be > 0 and smaller than the square side "
                    "(--square)");
    BoardDefinition def;
    def.type = BoardType::Charuco;
    def.dictionary = p.dictionary;
    def.columns = p.size.width;
    def.rows = p.size.height;
    def.markerSize = p.markerSize;
    def.squareSize = p.squareSize;
    try {
        m.dict = arucoDictionary(p.dictionary);
    } catch (const Error& e) {
        throw Error(std::string("ChArUco dictionary (--dictionary): ") + e.what());
    }
    if (def.lastMarkerId() >= m.dict->bytesList.rows)
        throw Error("a " + sizeText(p.size) + " ChArUco board needs marker ids 0.." +
                    std::to_string(def.lastMarkerId()) + " but " + p.dictionary + " has only " +
                    std::to_string(m.dict->bytesList.rows) + "; check --size and --dictionary");
    // makeBoard builds a CharucoBoard for this type; OpenCV 4.6's Board has no
    // virtual functions, so the cast back is static.
    m.board = cv::Ptr<cv::aruco::CharucoBoard>(
        std::static_pointer_cast<cv::aruco::CharucoBoard>(makeBoard(def, "charuco")));
    m.params = cv::aruco::DetectorParameters::create();
}

Calibrator::~Calibrator() = default;
Calibrator::Calibrator(Calibrator&&) noexcept = default;
Calibrator& Calibrator::operator=(Calibrator&&) noexcept = default;

const std::vector<ViewReport>& Calibrator::views() const {
    return m_impl->views;
}
int Calibrator::acceptedViews() const {
    return static_cast<int>(m_impl->detections.size());
}
cv::Size Calibrator::imageSize() const {
    return m_impl->imageSize;
}
const CalibratorOptions& Calibrator::options() const {
    return m_impl->o;
}

CoverageReport Calibrator::coverage() const {
    CoverageReport c(m_impl->imageSize, m_impl->o.coverageGrid);
    for (const auto& d : m_impl->detections)
        c.addView(d.image);
    return c;
}

const ViewReport& Calibrator::addUnreadable(const std::string& name, const std::string& reason) {
    ViewReport r;
    r.name = name;
    r.status = ViewReport::Status::Unreadable;
    r.reason = reason;
    m_impl->views.push_back(r);
    return m_impl->views.back();
}

bool Calibrator::Impl::detect(const cv::Mat& g, Detection& d, ViewReport& r) {
    const CalibrationPattern& p = o.pattern;
    if (p.type == PatternType::Chessboard) {
        if (p.size.area() == 0) {
            const cv::Size found = detectChessboardSize(g);
            if (found.area() == 0) {
                r.status = ViewReport::Status::NotFound;
                r.reason = "no chessboard found (--size auto)";
                return false;
            }
            setChessboardSize(found);
            logInfo("calibrate: --size auto: " + r.name + " shows a chessboard of " +
                    sizeText(found) + " inner corners; using that size for every view");
        }
        const int flags = cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE |
                          (o.fastCheck ? cv::CALIB_CB_FAST_CHECK : 0);
        if (!cv::findChessboardCorners(g, p.size, d.image, flags)) {
            r.status = ViewReport::Status::NotFound;
            r.reason = "chessboard " + sizeText(p.size) + " not found";
            return false;
        }
        // findChessboardCorners also finds sub-grids of a larger board in
        // some views; a fit on those is wrong (seen: fx 949, cy 115 instead
        // of fx 879, cy 218 with --size 7x6 on a 7x7 board).
        const GridContinuation more = chessboardContinuation(g, p.size, d.image);
        if (more.continues()) {
            r.status = ViewReport::Status::LargerGrid;
            r.largerGrid = more.size(p.size);
            r.corners = static_cast<int>(d.image.size());
            r.reason = "the chessboard continues past the " + sizeText(p.size) +
                       " inner corners found (" + continuationText(more) +
                       " of squares): the board has at least " + sizeText(r.largerGrid) +
                       " inner corners";
            return false;
        }
        double minDist = 1e30;
        for (int y = 0; y < p.size.height; ++y)
            for (int x = 0; x < p.size.width; ++x) {
                const std::size_t i = static_cast<std::size_t>(y * p.size.width + x);
                if (x + 1 < p.size.width)
                    minDist = std::min(minDist, cv::norm(d.image[i] - d.image[i + 1]));
                if (y + 1 < p.size.height)
                    minDist = std::min(minDist, cv::norm(d.image[i] - d.image[i + p.size.width]));
            }
        const int half = std::clamp(static_cast<int>(minDist / 3), 2, 11);
        cv::cornerSubPix(
            g, d.image, {half, half}, {-1, -1},
            cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 40, 0.001));
        d.object = chessObject;
        d.ids.resize(d.image.size());
        std::iota(d.ids.begin(), d.ids.end(), 0);
        r.corners = static_cast<int>(d.image.size());
        r.edgeWidth = cv::estimateChessboardSharpness(g, p.size, d.image)[0];
        return true;
    }
    std::vector<std::vector<cv::Point2f>> markers, rejected;
    std::vector<int> markerIds;
    cv::aruco::detectMarkers(g, dict, markers, markerIds, params, rejected);
    if (markerIds.empty()) {
        r.status = ViewReport::Status::NotFound;
        r.reason = "no " + p.dictionary + " markers found";
        return false;
    }
    cv::aruco::refineDetectedMarkers(g, board, markers, markerIds, rejected);
    cv::Mat corners, ids;
    const int n = cv::aruco::interpolateCornersCharuco(markers, markerIds, g, board, corners, ids);
    if (n <= 0) {
        r.status = ViewReport::Status::NotFound;
        r.reason = std::to_string(markerIds.size()) +
                   " markers found but no ChArUco corners between them (check --size, "
                   "--square and --marker)";
        return false;
    }
    d.image.assign(corners.begin<cv::Point2f>(), corners.end<cv::Point2f>());
    d.ids.assign(ids.begin<int>(), ids.end<int>());
    for (int id : d.ids)
        d.object.push_back(board->chessboardCorners[id]);
    r.corners = n;
    if (n < o.minCorners) {
        r.status = ViewReport::Status::TooFewCorners;
        r.reason = "only " + std::to_string(n) + " ChArUco corners (need " +
                   std::to_string(o.minCorners) + "; show more of the board)";
        return false;
    }
    if (collinear(d.object)) {
        r.status = ViewReport::Status::TooFewCorners;
        r.reason = "the " + std::to_string(n) + " ChArUco corners found lie on one line";
        return false;
    }
    std::vector<cv::Point2f> block;
    cv::Size blockSize;
    if (largestFullBlock(d.ids, d.image, p.size.width - 1, p.size.height - 1, block, blockSize))
        r.edgeWidth = cv::estimateChessboardSharpness(g, blockSize, block)[0];
    return true;
}

bool Calibrator::Impl::tooSimilar(const Detection& d, ViewReport& r) const {
    if (!(o.minMotion > 0) || detections.empty())
        return false;
    const double need = o.minMotion * std::hypot(imageSize.width, imageSize.height);
    double best = 1e30;
    std::size_t bestView = 0;
    for (const auto& a : detections) {
        std::map<int, cv::Point2f> at;
        for (std::size_t i = 0; i < a.ids.size(); ++i)
            at[a.ids[i]] = a.image[i];
        double sum = 0;
        int n = 0;
        for (std::size_t i = 0; i < d.ids.size(); ++i)
            if (auto it = at.find(d.ids[i]); it != at.end())
                sum += cv::norm(d.image[i] - it->second), ++n;
        if (n < 4)
            continue; // different parts of the board: not similar
        if (sum / n < best)
            best = sum / n, bestView = a.view;
    }
    if (best >= need)
        return false;
    r.status = ViewReport::Status::TooSimilar;
    r.reason = "too similar to " + views[bestView].name + " (corners moved " + px(best) +
               " on average; need " + px(need) + ": move or tilt the board)";
    return true;
}

const ViewReport& Calibrator::addView(const cv::Mat& image, const std::string& name) {
    Impl& m = *m_impl;
    ViewReport r;
    r.name = name;
    if (image.empty() || image.depth() != CV_8U) {
        r.status = ViewReport::Status::Unreadable;
        r.reason = image.empty() ? "empty image" : "not an 8-bit image";
        m.views.push_back(r);
        return m.views.back();
    }
    if (m.imageSize.area() == 0) {
        m.imageSize = image.size();
    } else if (image.size() != m.imageSize) {
        throw Error("view '" + name + "' is " + sizeText(image.size()) + " but '" +
                    m.views.front().name + "' was " + sizeText(m.imageSize) +
                    "; every view must come from the same camera at the same resolution");
    }
    if (image.channels() == 1)
        m.grey = image;
    else
        cv::cvtColor(image, m.grey,
                     image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);

    Impl::Detection d;
    d.view = m.views.size();
    if (m.detect(m.grey, d, r)) {
        if (m.o.maxEdgeWidth > 0 && r.edgeWidth > m.o.maxEdgeWidth) {
            r.status = ViewReport::Status::Blurred;
            r.reason = "blurred: edge width " + px(r.edgeWidth) + " > " + px(m.o.maxEdgeWidth) +
                       " (hold the camera still, add light, focus)";
        } else if (!m.tooSimilar(d, r)) {
            r.status = ViewReport::Status::Accepted;
            m.detections.push_back(std::move(d));
        }
    }
    m.views.push_back(r);
    return m.views.back();
}

namespace {

// "3 not found, 1 blurred: a.jpg (chessboard 9x6 not found); b.jpg (...)".
std::string rejectionSummary(const std::vector<ViewReport>& views) {
    std::map<ViewReport::Status, int> counts;
    for (const auto& v : views)
        if (!v.used())
            ++counts[v.status];
    std::string out;
    for (const auto& [status, n] : counts)
        out += (out.empty() ? "" : ", ") + std::to_string(n) + " " + toString(status);
    int listed = 0, rest = 0;
    std::string list;
    for (const auto& v : views) {
        if (v.used())
            continue;
        if (listed < 6) {
            list += (list.empty() ? "" : "; ") + v.name + ": " + v.reason;
            ++listed;
        } else {
            ++rest;
        }
    }
    if (rest > 0)
        list += "; and " + std::to_string(rest) + " more";
    return out.empty() ? "" : out + " (" + list + ")";
}

} // namespace

CalibrationResult Calibrator::calibrate() const {
    const Impl& m = *m_impl;
    const CalibrationPattern& p = m.o.pattern;
    const std::size_t total = m.views.size();
    if (total == 0)
        throw Error("calibration: no views were given");
    // A sub-grid in any view means --size is wrong, whatever the other
    // views say: stop and name the likely size (the most common one seen).
    {
        std::map<std::pair<int, int>, int> larger;
        int n = 0;
        for (const auto& v : m.views)
            if (v.status == ViewReport::Status::LargerGrid) {
                ++larger[{v.largerGrid.width, v.largerGrid.height}];
                ++n;
            }
        if (n > 0) {
            auto best = larger.begin();
            for (auto it = larger.begin(); it != larger.end(); ++it)
                if (it->second > best->second)
                    best = it;
            const std::string size =
                std::to_string(best->first.first) + "x" + std::to_string(best->first.second);
            throw Error("the chessboard continues past the " + sizeText(p.size) +
                        " inner corners found in " + std::to_string(n) + " of " +
                        std::to_string(total) +
                        " views: --size names fewer corners than the board has, and a fit on "
                        "part of the board is wrong. The board probably has " +
                        size + " inner corners: calibrate with --size " + size +
                        " (or --size auto). " + rejectionSummary(m.views));
        }
    }
    if (m.detections.empty() && p.type == PatternType::Chessboard && p.size.area() == 0)
        throw Error("--size auto: no chessboard was found in any of the " + std::to_string(total) +
                    " views; give the inner corners with --size (a board of 10x7 squares has "
                    "9x6) and check that the whole board is in view. " +
                    rejectionSummary(m.views));
    if (m.detections.empty()) {
        bool anyFound = false;
        for (const auto& v : m.views)
            anyFound = anyFound || (v.status != ViewReport::Status::NotFound &&
                                    v.status != ViewReport::Status::Unreadable);
        std::string hint =
            p.type == PatternType::Chessboard
                ? "check --pattern and --size (inner corners: a board of 10x7 squares has 9x6) "
                  "and that the whole board is in view"
                : "check --pattern, --size (squares), --dictionary, --square and --marker, and "
                  "that the board is in view";
        if (!anyFound)
            throw Error("the " + p.describe() + " was not found in any of the " +
                        std::to_string(total) + " views; " + hint + ". " +
                        rejectionSummary(m.views));
        throw Error("none of the " + std::to_string(total) +
                    " views can be used: " + rejectionSummary(m.views));
    }
    const std::string rejected = rejectionSummary(m.views);
    if (static_cast<int>(m.detections.size()) < m.o.minViews)
        throw Error("only " + std::to_string(m.detections.size()) + " of " + std::to_string(total) +
                    " views can be used, but calibration needs at least " +
                    std::to_string(m.o.minViews) + " (--min-views)" +
                    (rejected.empty() ? std::string() : "; rejected: " + rejected) +
                    ". Add views with the whole board visible from different angles and places");

    CalibrationResult result;
    result.pattern = p;
    result.flags = m.o.flags;
    result.views = m.views;
    std::vector<std::size_t> used(m.detections.size());
    std::iota(used.begin(), used.end(), 0);

    cv::Mat K, D;
    std::vector<double> perView;
    for (;;) {
        ++result.fits;
        std::vector<std::vector<cv::Point3f>> obj;
        std::vector<std::vector<cv::Point2f>> img;
        for (std::size_t i : used) {
            obj.push_back(m.detections[i].object);
            img.push_back(m.detections[i].image);
        }
        K = cv::Mat::eye(3, 3, CV_64F);
        D = cv::Mat();
        std::vector<cv::Mat> rvecs, tvecs;
        cv::Mat stdIn, stdEx, errs;
        try {
            result.rms = cv::calibrateCamera(
                obj, img, m.imageSize, K, D, rvecs, tvecs, stdIn, stdEx, errs, m.o.flags,
                cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100,
                                 DBL_EPSILON));
        } catch (const cv::Exception& e) {
            throw Error("calibration failed on " + std::to_string(used.size()) +
                        " views (OpenCV: " + e.msg +
                        "); add views with the board tilted in different directions");
        }
        perView.assign(errs.begin<double>(), errs.end<double>());
        char line[160];
        std::snprintf(line, sizeof line,
                      "fit %d: %zu views, RMS reprojection error %.3f px, fx %.1f fy %.1f",
                      result.fits, used.size(), result.rms, K.at<double>(0, 0), K.at<double>(1, 1));
        logInfo(std::string("calibrate: ") + line);
        if (!(m.o.outlierFactor > 0))
            break;
        const double med = median(perView);
        const double limit = std::max(m.o.outlierFactor * med, m.o.outlierMinError);
        std::vector<std::size_t> order(used.size());
        std::iota(order.begin(), order.end(), 0);
        std::sort(order.begin(), order.end(),
                  [&](auto a, auto b) { return perView[a] > perView[b]; });
        std::vector<std::size_t> drop;
        for (std::size_t k : order)
            if (perView[k] > limit)
                drop.push_back(k);
        if (drop.empty())
            break;
        const int room = static_cast<int>(used.size()) - m.o.minViews;
        if (room <= 0) {
            logWarning("calibrate: " + std::to_string(drop.size()) +
                       " views have a high error (> " + px(limit) +
                       ") but dropping them would leave fewer than --min-views; keeping them");
            break;
        }
        if (static_cast<int>(drop.size()) > room)
            drop.resize(static_cast<std::size_t>(room));
        char why[160];
        for (std::size_t k : drop) {
            ViewReport& v = result.views[m.detections[used[k]].view];
            std::snprintf(why, sizeof why, "outlier: error %.2f px > %.1f x median %.2f px",
                          perView[k], m.o.outlierFactor, med);
            v.status = ViewReport::Status::Outlier;
            v.reason = why;
            v.error = perView[k];
            logInfo("calibrate: dropping " + v.name + " (" + why + "), fitting again");
        }
        std::vector<std::size_t> keep;
        for (std::size_t k = 0; k < used.size(); ++k)
            if (std::find(drop.begin(), drop.end(), k) == drop.end())
                keep.push_back(used[k]);
        used = keep;
    }

    result.usedViews = static_cast<int>(used.size());
    result.coverage = CoverageReport(m.imageSize, m.o.coverageGrid);
    for (std::size_t k = 0; k < used.size(); ++k) {
        result.views[m.detections[used[k]].view].error = perView[k];
        result.coverage.addView(m.detections[used[k]].image);
    }
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            result.camera.K(r, c) = K.at<double>(r, c);
    result.camera.distortion = D.reshape(1, 1).clone();
    result.camera.distortion.convertTo(result.camera.distortion, CV_64F);
    result.camera.imageSize = m.imageSize;
    result.calibrationTime = localTimeIso();
    return result;
}

} // namespace te
