#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <thirdeye/effects/EnvironmentFaces.hpp>

namespace te {

namespace {

constexpr double kPi = 3.14159265358979323846;

bool sameK(const cv::Matx33d& a, const cv::Matx33d& b) {
    for (int i = 0; i < 9; ++i)
        if (a.val[i] != b.val[i])
            return false;
    return true;
}

} // namespace

glm::vec3 EnvironmentFaces::texelDirection(int face, int i, int j, int n) {
    const float sc = 2.0f * (static_cast<float>(i) + 0.5f) / static_cast<float>(n) - 1.0f;
    const float tc = 2.0f * (static_cast<float>(j) + 0.5f) / static_cast<float>(n) - 1.0f;
    glm::vec3 d;
    // The inverse of the face selection table of the OpenGL specification
    // (§8.13, "Cube Map Texture Selection").
    switch (face) {
    case 0:
        d = {1.0f, -tc, -sc};
        break;
    case 1:
        d = {-1.0f, -tc, sc};
        break;
    case 2:
        d = {sc, 1.0f, tc};
        break;
    case 3:
        d = {sc, -1.0f, -tc};
        break;
    case 4:
        d = {sc, -tc, 1.0f};
        break;
    default:
        d = {-sc, -tc, -1.0f};
        break;
    }
    const float len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    return d / len;
}

double EnvironmentFaces::texelSolidAngle(int i, int j, int n) {
    // Exact: the solid angle of the rectangle [x0, x1] x [y0, y1] on the
    // plane at distance 1 is the sum of atan2(xy, sqrt(x^2 + y^2 + 1)) over
    // its corners with alternating signs.
    auto area = [](double x, double y) {
        return std::atan2(x * y, std::sqrt(x * x + y * y + 1.0));
    };
    const double inv = 2.0 / n;
    const double x0 = i * inv - 1.0, x1 = (i + 1) * inv - 1.0;
    const double y0 = j * inv - 1.0, y1 = (j + 1) * inv - 1.0;
    return area(x0, y0) - area(x0, y1) - area(x1, y0) + area(x1, y1);
}

cv::Point2d EnvironmentFaces::imagePoint(const glm::vec3& dirGl, const cv::Matx33d& K,
                                         cv::Size imageSize) {
    // OpenCV camera frame: x right, y down, z forward.
    const double x = dirGl.x, y = -static_cast<double>(dirGl.y), z = -static_cast<double>(dirGl.z);
    const double len = std::sqrt(x * x + y * y + z * z);
    const double fx = K(0, 0), fy = K(1, 1), cx = K(0, 2), cy = K(1, 2);
    const double w = imageSize.width, h = imageSize.height;
    if (len <= 0)
        return {cx, cy};
    const double theta = std::acos(std::clamp(z / len, -1.0, 1.0));
    const double lateral = std::sqrt(x * x + y * y);
    if (lateral < 1e-12 * len)
        return {cx, cy}; // straight ahead, or straight behind: the image centre
    const double cp = x / lateral, sp = y / lateral;
    // Distance t on the normalised image plane from the principal point to
    // the image border (pixel edges) along the azimuth (cp, sp); a point
    // there lands at u = cx + t cp fx, v = cy + t sp fy.
    double r = std::numeric_limits<double>::max();
    const double left = -0.5, right = w - 0.5, top = -0.5, bottom = h - 0.5;
    if (cp > 0)
        r = std::min(r, (right - cx) / (cp * fx));
    if (cp < 0)
        r = std::min(r, (left - cx) / (cp * fx));
    if (sp > 0)
        r = std::min(r, (bottom - cy) / (sp * fy));
    if (sp < 0)
        r = std::min(r, (top - cy) / (sp * fy));
    r = std::max(r, 0.0);
    const double thetaEdge = std::atan(r);
    double t; // distance on the normalised plane where d lands
    if (theta <= thetaEdge) {
        t = std::tan(theta);
    } else {
        const double mirrored = thetaEdge * (kPi - theta) / (kPi - thetaEdge);
        t = std::tan(mirrored);
    }
    double u = cx + t * cp * fx, v = cy + t * sp * fy;
    // Keep inside the image: pixel centres 0 .. size-1.
    u = std::clamp(u, 0.0, w - 1.0);
    v = std::clamp(v, 0.0, h - 1.0);
    return {u, v};
}

void EnvironmentFaces::configure(const cv::Matx33d& K, cv::Size imageSize, int faceSize) {
    assert(faceSize > 0 && imageSize.area() > 0);
    if (faceSize == m_faceSize && imageSize == m_imageSize && sameK(K, m_K))
        return;
    m_K = K;
    m_imageSize = imageSize;
    m_faceSize = faceSize;
    // A face spans 90 degrees over faceSize texels: its focal length is
    // faceSize / 2. Sample an image reduced to about that focal length.
    const double f = std::max(K(0, 0), K(1, 1));
    m_scale = std::min(1.0, 0.5 * faceSize / std::max(f, 1e-9));
    m_workSize = cv::Size(std::max(1, static_cast<int>(std::lround(imageSize.width * m_scale))),
                          std::max(1, static_cast<int>(std::lround(imageSize.height * m_scale))));
    const double sx = static_cast<double>(m_workSize.width) / imageSize.width;
    const double sy = static_cast<double>(m_workSize.height) / imageSize.height;
    for (int face = 0; face < kFaces; ++face) {
        cv::Mat& mx = m_mapX[static_cast<std::size_t>(face)];
        cv::Mat& my = m_mapY[static_cast<std::size_t>(face)];
        mx.create(faceSize, faceSize, CV_32F);
        my.create(faceSize, faceSize, CV_32F);
        for (int j = 0; j < faceSize; ++j)
            for (int i = 0; i < faceSize; ++i) {
                const cv::Point2d p =
                    imagePoint(texelDirection(face, i, j, faceSize), K, imageSize);
                // Pixel centres scale about pixel edges.
                mx.at<float>(j, i) = static_cast<float>((p.x + 0.5) * sx - 0.5);
                my.at<float>(j, i) = static_cast<float>((p.y + 0.5) * sy - 0.5);
            }
    }
}

void EnvironmentFaces::build(const cv::Mat& image) {
    assert(configured() && image.size() == m_imageSize);
    const cv::Mat* src = &image;
    if (m_workSize != m_imageSize) {
        cv::resize(image, m_work, m_workSize, 0, 0, cv::INTER_AREA);
        src = &m_work;
    }
    for (std::size_t f = 0; f < kFaces; ++f)
        cv::remap(*src, m_faces[f], m_mapX[f], m_mapY[f], cv::INTER_LINEAR, cv::BORDER_REPLICATE);
}

} // namespace te
