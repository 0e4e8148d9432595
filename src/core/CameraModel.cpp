#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/persistence.hpp>
#include <sstream>
#include <string_view>
#include <system_error>
#include <thirdeye/core/CameraModel.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/InputFile.hpp>
#include <thirdeye/core/Log.hpp>
#include <vector>

namespace te {
namespace {

std::string sizeText(cv::Size s) {
    return std::to_string(s.width) + "x" + std::to_string(s.height);
}

// The first of `names` present in `fs`, or an empty node; `found` gets its name.
cv::FileNode findNode(const cv::FileStorage& fs, std::initializer_list<const char*> names,
                      std::string& found) {
    for (const char* n : names) {
        cv::FileNode node = fs[n];
        if (!node.empty() && !node.isNone()) {
            found = n;
            return node;
        }
    }
    return {};
}

// OpenCV allocates a !!opencv-matrix as its rows x cols (or `sizes`) declare
// before it counts the data: a 7-line file declaring 30000x30000 cost 7.2 GB.
// A calibration matrix is small, so the declared size is bounded first, each
// dimension read as OpenCV reads it ((int) of the node: a string or null is
// INT_MAX, "cols: $5" cost 16 GB; found by fuzz_camera).
void checkDeclaredSize(const cv::FileNode& node, const std::string& what) {
    constexpr double kMaxValues = 64;
    std::vector<cv::FileNode> dims;
    if (const cv::FileNode sizes = node["sizes"]; !sizes.empty() && sizes.isSeq()) {
        for (const auto& d : sizes)
            dims.push_back(d);
    } else if (!sizes.empty() && sizes.ptr()) {
        dims = {sizes};
    } else {
        dims = {node["rows"], node["cols"]};
    }
    if (dims.size() > 2)
        throw Error(what + " declares " + std::to_string(dims.size()) +
                    " dimensions; a calibration matrix has at most 2");
    double values = 1;
    std::string shown;
    bool sized = true;
    for (const auto& d : dims) {
        const int v = static_cast<int>(d); // 0 when missing; negative: OpenCV refuses it
        shown += (shown.empty() ? "" : "x") + std::to_string(v);
        if (v >= 1)
            values *= v;
        else
            sized = false;
    }
    if (values > kMaxValues)
        throw Error(what + " declares " + shown + " values; a calibration matrix holds at most " +
                    std::to_string(static_cast<int>(kMaxValues)));
    // OpenCV asserts (nelems == m.total()*m.channels(), its own text) when the
    // data does not fill the declared size: say it in the file's terms.
    const cv::FileNode data = node["data"];
    if (sized && data.isSeq()) {
        const std::string dt = node["dt"].isString() ? node["dt"].string() : std::string();
        const int channels = !dt.empty() && dt[0] >= '1' && dt[0] <= '4' ? dt[0] - '0' : 1;
        const double declared = values * channels;
        if (static_cast<double>(data.size()) != declared)
            throw Error(
                what + " is " + shown +
                (channels > 1 ? " x " + std::to_string(channels) + " channels" : std::string()) +
                " (" + std::to_string(static_cast<int>(declared)) + " values) but its data holds " +
                std::to_string(data.size()));
    }
}

cv::Mat readMatrix(const cv::FileNode& node, const std::string& what) {
    cv::Mat m;
    try {
        if (node.isMap()) {
            checkDeclaredSize(node, what);
            node >> m;
        } else if (node.isSeq()) { // a plain list of numbers
            std::vector<double> v;
            node >> v;
            m = cv::Mat(v, true).reshape(1, 1);
        }
    } catch (const cv::Exception& e) {
        throw Error(what + " is not a matrix (" + e.msg + ")");
    }
    if (m.empty())
        throw Error(what + " is not a matrix (expected !!opencv-matrix or a list)");
    m.convertTo(m, CV_64F);
    return m;
}

// The deepest nesting in a FileStorage text (XML elements; YAML/JSON flow
// brackets plus block indentation), so that a file nested 100000 levels deep
// is refused before OpenCV's recursive parser overflows the stack. Counts
// generously: each leading space or '-' of a YAML line is one level.
int nestingDepth(std::string_view t) {
    const bool xml = t.find_first_not_of(" \t\r\n") != std::string_view::npos &&
                     t[t.find_first_not_of(" \t\r\n")] == '<';
    int depth = 0, deepest = 0;
    if (xml) {
        for (std::size_t i = 0; i + 1 < t.size(); ++i) {
            if (t[i] != '<')
                continue;
            const char c = t[i + 1];
            if (c == '/')
                --depth;
            else if (c != '?' && c != '!') {
                const std::size_t close = t.find('>', i);
                if (close == std::string_view::npos)
                    break;
                if (t[close - 1] != '/')
                    deepest = std::max(deepest, ++depth);
                i = close;
            }
        }
        return deepest;
    }
    // Per line: indentation, plus each block indicator ("- ", "? ", ": ")
    // on it, since "a: - - - 1" nests as deep as indentation does.
    char quote = 0;
    bool lineStart = true, comment = false;
    int indent = 0, indicators = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const char c = t[i];
        if (c == '\n') {
            lineStart = true;
            comment = false;
            indent = 0;
            indicators = 0;
            quote = 0; // flow scalars spanning lines are rare; resync per line
            continue;
        }
        if (comment)
            continue;
        if (lineStart && (c == ' ' || c == '\t')) {
            ++indent;
            continue;
        }
        lineStart = false;
        if (quote) {
            if (c == quote)
                quote = 0;
            continue;
        }
        const bool blank = i + 1 >= t.size() || t[i + 1] == ' ' || t[i + 1] == '\t' ||
                           t[i + 1] == '\n' || t[i + 1] == '\r';
        if (c == '"' || c == '\'')
            quote = c;
        else if (c == '#')
            comment = true;
        else if (c == '[' || c == '{')
            ++depth;
        else if ((c == ']' || c == '}') && depth > 0)
            --depth;
        else if ((c == '-' || c == '?' || c == ':') && blank)
            ++indicators;
        deepest = std::max(deepest, depth + indent / 2 + indicators);
    }
    return deepest;
}

// camera_matrix, distortion and image size from the text of a calibration
// file; te::Error for what is missing or wrong, cv::Exception from OpenCV.
CameraIntrinsics readIntrinsics(const std::string& text, const std::string& where) {
    cv::FileStorage fs;
    try {
        if (!fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY))
            throw Error(where +
                        ": cannot be read as an OpenCV FileStorage file (XML, YAML or JSON)");
    } catch (const cv::Exception& e) {
        throw Error(where + ": malformed calibration file (OpenCV: " + e.msg + ")");
    }

    CameraIntrinsics in;
    std::string name;
    cv::FileNode kNode = findNode(fs, {"camera_matrix", "K", "cameraMatrix"}, name);
    if (kNode.empty())
        throw Error(where + ": missing node 'camera_matrix' (also accepted: 'K', 'cameraMatrix')");
    cv::Mat k = readMatrix(kNode, where + ": node '" + name + "'");
    if (k.total() != 9)
        throw Error(where + ": node '" + name + "' must be a 3x3 matrix (has " +
                    std::to_string(k.total()) + " values)");
    k = k.reshape(1, 3);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            in.K(r, c) = k.at<double>(r, c);
    if (!(in.fx() > 0) || !(in.fy() > 0) || std::abs(in.K(2, 2) - 1.0) > 1e-9 || in.K(1, 0) != 0 ||
        in.K(2, 0) != 0 || in.K(2, 1) != 0)
        throw Error(
            where + ": node '" + name +
            "' is not a camera matrix (expected fx s cx / 0 fy cy / 0 0 1 with fx, fy > 0)");

    if (in.K(0, 1) != 0)
        logWarning(where + ": camera matrix has a skew of " + std::to_string(in.K(0, 1)) +
                   "; OpenCV's pose estimation ignores it, and so does ThirdEye");

    std::string dname;
    cv::FileNode dNode = findNode(fs, {"distortion_coefficients", "D", "distCoeffs"}, dname);
    if (dNode.empty()) {
        logWarning(where + ": no node 'distortion_coefficients' (or 'D'); assuming no lens "
                           "distortion");
        in.distortion = cv::Mat::zeros(1, 5, CV_64F);
    } else {
        cv::Mat d = readMatrix(dNode, where + ": node '" + dname + "'");
        const std::size_t n = d.total();
        if (n != 4 && n != 5 && n != 8 && n != 12 && n != 14)
            throw Error(where + ": node '" + dname + "' has " + std::to_string(n) +
                        " values; OpenCV's distortion model takes 4, 5, 8, 12 or 14");
        in.distortion = d.reshape(1, 1).clone();
    }

    cv::FileNode w = fs["image_width"], h = fs["image_height"];
    if (!w.empty() && !h.empty() && !w.isNone() && !h.isNone()) {
        if (!w.isInt() || !h.isInt() || static_cast<int>(w) <= 0 || static_cast<int>(h) <= 0)
            throw Error(where + ": nodes 'image_width'/'image_height' must be positive integers");
        in.imageSize = {static_cast<int>(w), static_cast<int>(h)};
    } else if (!w.empty() || !h.empty()) {
        throw Error(where + ": has only one of 'image_width' and 'image_height'");
    }
    return in;
}

// The first line (1-based) of a YAML text that starts with "---" and holds
// more than a comment after it, or 0. JSON and XML texts are not YAML.
int yamlContentAfterDocumentStart(std::string_view t) {
    const std::size_t first = t.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos || t[first] == '{' || t[first] == '<')
        return 0;
    int lineNo = 0;
    for (std::size_t pos = 0; pos < t.size();) {
        std::size_t end = t.find('\n', pos);
        if (end == std::string_view::npos)
            end = t.size();
        const std::string_view line = t.substr(pos, end - pos);
        pos = end + 1;
        ++lineNo;
        if (line.substr(0, 3) != "---")
            continue;
        const std::size_t rest = line.find_first_not_of(" \t\r", 3);
        if (rest != std::string_view::npos && line[rest] != '#')
            return lineNo;
    }
    return 0;
}

} // namespace

CameraModel::CameraModel() : CameraModel(fromFieldOfView(60.0, {640, 480})) {}

CameraModel::CameraModel(CameraIntrinsics intrinsics, std::string origin)
    : m_intrinsics(std::move(intrinsics)), m_origin(std::move(origin)) {
    if (m_intrinsics.distortion.empty())
        m_intrinsics.distortion = cv::Mat::zeros(1, 5, CV_64F);
}

CameraModel CameraModel::fromFile(const std::filesystem::path& file, const std::string& key) {
    const std::string where = key + ": '" + file.string() + "'";
    std::error_code ec;
    if (!std::filesystem::exists(file, ec))
        throw Error(key + ": cannot open '" + file.string() +
                    "': no such file; give the path of an OpenCV calibration file "
                    "(camera_matrix, distortion_coefficients) or leave " +
                    key + " empty to use a generic camera");
    if (std::filesystem::is_directory(file, ec))
        throw Error(where + ": is a directory, not a calibration file");

    // Bounded before OpenCV sees it: size, then nesting depth.
    const Limits caps = limits();
    std::string text;
    try {
        text = readInputFile(file, caps.calibrationBytes, limitKeys::calibrationBytes);
    } catch (const Error& e) {
        throw Error(where + ": " + e.what());
    }
    if (text.empty())
        throw Error(where + ": the file is empty");
    // OpenCV's parsers stop at a NUL as at the end and then read through a
    // null pointer (found by fuzz_camera, an XML file); no text file holds one.
    if (const auto nul = text.find('\0'); nul != std::string::npos)
        throw Error(where + ": holds a NUL byte (at byte " + std::to_string(nul) +
                    "); a calibration file is text (YAML, JSON or XML)");
    if (const int depth = nestingDepth(text); depth > caps.calibrationDepth)
        throw Error(where + ": nested " + std::to_string(depth) + " levels deep; a calibration " +
                    "file nests at most " + std::to_string(caps.calibrationDepth) +
                    " (is it a calibration file? raise the limit with " +
                    limitKeys::calibrationDepth + ")");

    // OpenCV's YAML parser loops forever on some documents whose first
    // mapping starts on the "---" line ("---x:0\n-, -\ni", found by
    // fuzz_camera); OpenCV itself writes "---" alone on its line.
    if (const int line = yamlContentAfterDocumentStart(text))
        throw Error(where + ":" + std::to_string(line) +
                    ": content after '---' on the same line; put it on the next line");

    // OpenCV throws from more than open(): a node lookup on a document
    // whose root is not a map ("%YAML:1.0\n--%", found by fuzz_camera) threw
    // cv::Exception out of fromFile.
    // Nor only cv::Exception: "   :oc sl5" in a matrix made its parser throw
    // std::length_error (found by fuzz_camera).
    CameraIntrinsics in;
    try {
        in = readIntrinsics(text, where);
    } catch (const Error&) {
        throw;
    } catch (const cv::Exception& e) {
        throw Error(where + ": malformed calibration file (OpenCV: " + e.msg + ")");
    } catch (const std::exception& e) {
        throw Error(where + ": malformed calibration file (OpenCV's parser failed: " +
                    std::string(e.what()) + ")");
    }
    return CameraModel(std::move(in), file.string());
}

CameraModel CameraModel::fromFieldOfView(double horizontalFovDeg, cv::Size size) {
    if (!(horizontalFovDeg > 0 && horizontalFovDeg < 180))
        throw Error("camera field of view must be in (0, 180) degrees, got " +
                    std::to_string(horizontalFovDeg));
    if (size.width <= 0 || size.height <= 0)
        throw Error("camera image size must be positive, got " + sizeText(size));
    CameraIntrinsics in;
    const double f = 0.5 * size.width / std::tan(0.5 * horizontalFovDeg * CV_PI / 180.0);
    in.K = cv::Matx33d(f, 0, 0.5 * (size.width - 1), 0, f, 0.5 * (size.height - 1), 0, 0, 1);
    in.distortion = cv::Mat::zeros(1, 5, CV_64F);
    in.imageSize = size;
    std::ostringstream os;
    os << "generic camera, " << horizontalFovDeg << " deg horizontal field of view";
    CameraModel m(std::move(in), os.str());
    m.m_generic = true;
    m.m_fovDeg = horizontalFovDeg;
    return m;
}

bool CameraModel::hasDistortion() const {
    return cv::countNonZero(m_intrinsics.distortion) > 0;
}

CameraModel CameraModel::scaledTo(cv::Size size) const {
    if (size.width <= 0 || size.height <= 0)
        throw Error("camera model: cannot scale to an empty image size " + sizeText(size));
    if (m_generic)
        return fromFieldOfView(m_fovDeg, size);
    CameraModel out = *this;
    out.m_intrinsics.distortion = m_intrinsics.distortion.clone();
    const cv::Size from = m_intrinsics.imageSize;
    if (from.width <= 0 || from.height <= 0) {
        logWarning("tracker: calibration '" + m_origin +
                   "' has no image_width/image_height; assuming it was made at the frame size " +
                   sizeText(size) + " (no scaling)");
        out.m_intrinsics.imageSize = size;
        return out;
    }
    if (from == size)
        return out;
    const double sx = static_cast<double>(size.width) / from.width;
    const double sy = static_cast<double>(size.height) / from.height;
    if (std::abs(sx / sy - 1.0) > 0.01)
        logWarning("tracker: calibration '" + m_origin + "' was made at " + sizeText(from) +
                   " but frames are " + sizeText(size) +
                   " (another aspect ratio); scaling each axis separately, which is only right "
                   "if the frames are resized, not cropped");
    cv::Matx33d& K = out.m_intrinsics.K;
    // Scale about pixel edges: OpenCV's pixel centres sit at integers, so the
    // image spans [-0.5, w - 0.5].
    K(0, 0) *= sx;
    K(0, 1) *= sx;
    K(0, 2) = (K(0, 2) + 0.5) * sx - 0.5;
    K(1, 1) *= sy;
    K(1, 2) = (K(1, 2) + 0.5) * sy - 0.5;
    out.m_intrinsics.imageSize = size;
    return out;
}

glm::mat4 CameraModel::projectionMatrix(double n, double f) const {
    if (!(n > 0) || !(f > n))
        throw Error("camera model: projection needs 0 < near < far, got near " + std::to_string(n) +
                    ", far " + std::to_string(f));
    const cv::Size sz = m_intrinsics.imageSize;
    if (sz.width <= 0 || sz.height <= 0)
        throw Error("camera model '" + m_origin +
                    "': projection needs an image size; call scaledTo(frame size) first");
    const double w = sz.width, h = sz.height;
    const cv::Matx33d& K = m_intrinsics.K;
    // OpenGL camera (X, Y, Z) = OpenCV camera (X, -Y, -Z). Pixel u of OpenCV
    // is at window x = u + 0.5; v at window y = h - (v + 0.5). The skew
    // K(0, 1) is left out, as OpenCV's solvePnP and projectPoints do.
    glm::mat4 P(0.0f); // column-major: P[col][row]
    P[0][0] = static_cast<float>(2.0 * K(0, 0) / w);
    P[2][0] = static_cast<float>(1.0 - 2.0 * (K(0, 2) + 0.5) / w);
    P[1][1] = static_cast<float>(2.0 * K(1, 1) / h);
    P[2][1] = static_cast<float>(2.0 * (K(1, 2) + 0.5) / h - 1.0);
    P[2][2] = static_cast<float>(-(f + n) / (f - n));
    P[3][2] = static_cast<float>(-2.0 * f * n / (f - n));
    P[2][3] = -1.0f;
    return P;
}

void CameraModel::undistortMaps(cv::Mat& map1, cv::Mat& map2, int map1Type) const {
    const cv::Size sz = m_intrinsics.imageSize;
    if (sz.width <= 0 || sz.height <= 0)
        throw Error("camera model '" + m_origin +
                    "': undistortion needs an image size; call scaledTo(frame size) first");
    cv::initUndistortRectifyMap(cv::Mat(m_intrinsics.K), m_intrinsics.distortion, cv::noArray(),
                                cv::Mat(m_intrinsics.K), sz, map1Type, map1, map2);
}

void CameraModel::undistortPoints(const std::vector<cv::Point2f>& distorted,
                                  std::vector<cv::Point2f>& undistorted) const {
    if (distorted.empty()) {
        undistorted.clear();
        return;
    }
    cv::undistortPoints(distorted, undistorted, cv::Mat(m_intrinsics.K), m_intrinsics.distortion,
                        cv::noArray(), cv::Mat(m_intrinsics.K));
}

cv::Point2d CameraModel::project(const cv::Point3d& p) const {
    std::vector<cv::Point3d> in{p};
    std::vector<cv::Point2d> out;
    cv::projectPoints(in, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(m_intrinsics.K),
                      m_intrinsics.distortion, out);
    return out[0];
}

} // namespace te
