// The synthetic scene's camera poses per frame, and te::lookAtPose.
#include "Trajectory.hpp"

#include "SceneMath.hpp"

#include <cmath>

namespace te {

cv::Matx44d lookAtPose(const cv::Vec3d& target, double distance, double elevation, double azimuth,
                       double roll) {
    using namespace detail;
    const double e = rad(elevation), a = rad(azimuth);
    const cv::Vec3d dir(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    const cv::Vec3d C = target + distance * dir;
    const cv::Vec3d z = -dir;
    const cv::Vec3d x(-std::sin(a), std::cos(a), 0); // tangent: image x follows increasing azimuth
    const cv::Vec3d y = z.cross(x);
    cv::Matx33d R(x[0], x[1], x[2], y[0], y[1], y[2], z[0], z[1], z[2]);
    if (roll != 0)
        R = axisAngle({0, 0, 1}, rad(roll)) * R;
    return makePose(R, -(R * C));
}

namespace detail {

Trajectory::Trajectory(const SyntheticOptions& o, const SceneCamera& camera,
                       const std::vector<cv::Matx44d>& markerToWorld)
    : m_t(o.trajectory), m_seed(o.seed), m_markerSize(o.markerSize), m_camera(camera),
      m_markerToWorld(markerToWorld) {}

cv::Matx44d Trajectory::pose(std::int64_t index) const {
    const auto& t = m_t;
    switch (t.mode) {
    case SyntheticTrajectory::Mode::Static:
        return lookAtPose({0, 0, 0}, t.distance, t.elevation, t.azimuth, t.roll);
    case SyntheticTrajectory::Mode::Orbit: {
        const std::int64_t p = ((index % t.period) + t.period) % t.period;
        const double phase = double(p) / t.period;
        const double tri = phase < 0.5 ? 2 * phase : 2 - 2 * phase;
        const double az = t.azimuthMin + (t.azimuthMax - t.azimuthMin) * tri;
        const double el = 0.5 * (t.elevationMin + t.elevationMax) +
                          0.5 * (t.elevationMax - t.elevationMin) * std::sin(2 * kPi * phase);
        return lookAtPose({0, 0, 0}, t.distance, el, az, t.roll);
    }
    case SyntheticTrajectory::Mode::Sweep:
        return sweepPose(index);
    }
    return cv::Matx44d::eye();
}

cv::Matx44d Trajectory::sweepPose(std::int64_t index) const {
    const auto& tr = m_t;
    const SceneCamera& cam = m_camera;
    const int m = int(index % std::int64_t(m_markerToWorld.size()));
    Rng rng = frameRng(m_seed, index, 1);
    const double W = cam.width(), H = cam.height(), margin = tr.margin;
    cv::Matx44d best = cv::Matx44d::eye();
    for (int attempt = 0; attempt < 200; ++attempt) {
        const double theta = rng.uniform(tr.angleMin, tr.angleMax);
        const double phi = rng.uniform(0, 360);
        const double widthPx = rng.uniform(tr.widthMin, tr.widthMax);
        const double roll = rng.uniform(-180, 180);
        const double du = rng.uniform(margin, W - 1 - margin);
        const double dv = rng.uniform(margin, H - 1 - margin);
        const double distance = cam.intrinsics().fx() * m_markerSize / widthPx;
        // Marker centred at the principal point, seen from `theta` off its normal ...
        const cv::Matx44d centred = lookAtPose({0, 0, 0}, distance, 90 - theta, phi, roll);
        // ... then the camera turns about its centre so the marker lands at (du, dv).
        cv::Vec2f ray = cam.rayAt(du, dv);
        if (attempt == 199)
            ray = cam.rayAt(cam.intrinsics().cx(), cam.intrinsics().cy());
        if (!std::isfinite(ray[0]))
            continue;
        cv::Vec3d r(ray[0], ray[1], 1);
        r /= cv::norm(r);
        const cv::Vec3d axis = cv::Vec3d(0, 0, 1).cross(r);
        const double sn = cv::norm(axis);
        const cv::Matx33d turn =
            sn < 1e-12 ? cv::Matx33d::eye() : axisAngle(axis / sn, std::atan2(sn, r[2]));
        const cv::Matx44d cameraFromMarker =
            makePose(turn * rotationOf(centred), turn * translationOf(centred));
        best = cameraFromMarker * invertPose(m_markerToWorld[m]);
        bool inside = true;
        for (int c = 0; c < 4 && inside; ++c) {
            const cv::Vec4d p =
                cameraFromMarker * cv::Vec4d((c == 1 || c == 2 ? 0.5 : -0.5) * m_markerSize,
                                             (c < 2 ? 0.5 : -0.5) * m_markerSize, 0, 1);
            cv::Point2d q;
            inside = cam.project({p[0], p[1], p[2]}, q) && q.x >= margin && q.y >= margin &&
                     q.x <= W - 1 - margin && q.y <= H - 1 - margin;
        }
        if (inside)
            return best;
    }
    return best;
}

} // namespace detail
} // namespace te
