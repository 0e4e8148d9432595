// The synthetic scene's camera (private): the intrinsics the options choose,
// the lens model, and every pixel's undistorted ray, solved once at start so
// that per-frame maps and poses only interpolate between them.
//
//   detail::SceneCamera cam(options);     // options already validated
//   cv::Point2d q;
//   if (cam.project({0.01, 0, 0.4}, q)) ... // image point of a camera-space point
#pragma once

#include "Distortion.hpp"

#include <algorithm>
#include <thirdeye/core/CameraIntrinsics.hpp>
#include <thirdeye/input/SyntheticScene.hpp>

namespace te::detail {

class SceneCamera {
public:
    /// Intrinsics from o.intrinsics, else o.calibrationFile, else a pinhole
    /// of o.fov, scaled to o.size; o.distortion replaces theirs when set.
    /// te::Error names the input.synthetic.camera key.
    explicit SceneCamera(const SyntheticOptions& o);

    const CameraIntrinsics& intrinsics() const { return m_cam; }
    const Distortion& distortion() const { return m_dist; }
    const cv::Matx33d& Kinv() const { return m_Kinv; }
    int width() const { return m_width; }
    int height() const { return m_height; }
    /// CV_32FC2 (W+2)x(H+2): the undistorted normalised ray of pixel
    /// (x-1, y-1); NaN where the lens model has none.
    const cv::Mat& rays() const { return m_rays; }

    /// Normalised ray through image point (u, v): exact without distortion,
    /// bilinear between the per-pixel rays with it. NaN when there is none.
    cv::Vec2f rayAt(double u, double v) const {
        if (m_dist.none) {
            const cv::Vec3d d = m_Kinv * cv::Vec3d(u, v, 1);
            return {float(d[0]), float(d[1])};
        }
        const double gx = std::clamp(u + 1, 0.0, double(m_width) + 1 - 1e-9);
        const double gy = std::clamp(v + 1, 0.0, double(m_height) + 1 - 1e-9);
        const int x0 = std::min(int(gx), m_width), y0 = std::min(int(gy), m_height);
        const float fx = float(gx - x0), fy = float(gy - y0);
        const cv::Vec2f* r0 = m_rays.ptr<cv::Vec2f>(y0) + x0;
        const cv::Vec2f* r1 = m_rays.ptr<cv::Vec2f>(y0 + 1) + x0;
        return (r0[0] * (1 - fx) + r0[1] * fx) * (1 - fy) + (r1[0] * (1 - fx) + r1[1] * fx) * fy;
    }

    /// Projects a point in camera coordinates; false when behind the camera.
    bool project(const cv::Vec3d& p, cv::Point2d& out) const {
        if (p[2] <= 1e-9)
            return false;
        double xd, yd;
        m_dist.apply(p[0] / p[2], p[1] / p[2], xd, yd);
        const cv::Vec3d q = m_cam.K * cv::Vec3d(xd, yd, 1);
        out = {q[0], q[1]};
        return true;
    }

private:
    void buildRays();

    int m_width, m_height;
    CameraIntrinsics m_cam;
    Distortion m_dist;
    cv::Matx33d m_Kinv;
    cv::Mat m_rays;
};

} // namespace te::detail
