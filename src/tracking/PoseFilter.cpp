#include <algorithm>
#include <cmath>
#include <thirdeye/tracking/PoseFilter.hpp>

namespace te {
namespace {

// Smoothing factor of a first-order low-pass with cut-off `hz` sampled every `dt` s.
double alpha(double hz, double dt) {
    const double tau = 1.0 / (2.0 * CV_PI * std::max(hz, 1e-6));
    return 1.0 / (1.0 + tau / dt);
}

cv::Vec4d quatFromRvec(const cv::Vec3d& r) {
    const double angle = cv::norm(r);
    if (angle < 1e-12)
        return {1, 0, 0, 0};
    const double s = std::sin(angle / 2) / angle;
    return {std::cos(angle / 2), r[0] * s, r[1] * s, r[2] * s};
}

cv::Vec3d rvecFromQuat(cv::Vec4d q) {
    if (q[0] < 0)
        q = -q;
    const double v = std::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (v < 1e-12)
        return {0, 0, 0};
    const double angle = 2.0 * std::atan2(v, q[0]);
    return {q[1] / v * angle, q[2] / v * angle, q[3] / v * angle};
}

double dot(const cv::Vec4d& a, const cv::Vec4d& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}

cv::Vec4d slerp(const cv::Vec4d& a, cv::Vec4d b, double t) {
    double d = dot(a, b);
    if (d < 0) { // the shorter way round
        b = -b;
        d = -d;
    }
    cv::Vec4d out;
    if (d > 0.9995) {
        out = a + t * (b - a);
    } else {
        const double theta = std::acos(std::min(d, 1.0));
        const double s = std::sin(theta);
        out = (std::sin((1 - t) * theta) / s) * a + (std::sin(t * theta) / s) * b;
    }
    return out / cv::norm(out);
}

} // namespace

OneEuroPoseFilter::OneEuroPoseFilter(const PoseFilterOptions& options) : m_options(options) {}

void OneEuroPoseFilter::apply(double timestamp, cv::Vec3d& rvec, cv::Vec3d& tvec) {
    const cv::Vec4d q = quatFromRvec(rvec);
    if (!m_initialized) {
        m_initialized = true;
        m_lastTime = timestamp;
        m_t = tvec;
        m_dt = {0, 0, 0};
        m_q = q;
        m_angularSpeed = 0;
        return;
    }
    double dt = timestamp - m_lastTime;
    // Still images, repeated or missing timestamps: assume the nominal rate.
    if (!(dt > 1e-6))
        dt = 1.0 / std::max(m_options.rate, 1e-3);
    m_lastTime = timestamp;

    // Translation: filtered velocity, then a cut-off that grows with speed.
    const double ad = alpha(m_options.derivativeCutoff, dt);
    const cv::Vec3d velocity = (tvec - m_t) * (1.0 / dt);
    m_dt = m_dt + ad * (velocity - m_dt);
    const double ct = m_options.translationMinCutoff + m_options.translationBeta * cv::norm(m_dt);
    m_t = m_t + alpha(ct, dt) * (tvec - m_t);

    // Rotation: the same on the angular speed, slerp towards the sample.
    const double c = std::min(1.0, std::abs(dot(m_q, q)));
    const double speed = 2.0 * std::acos(c) / dt;
    m_angularSpeed = m_angularSpeed + ad * (speed - m_angularSpeed);
    const double cr = m_options.rotationMinCutoff + m_options.rotationBeta * m_angularSpeed;
    m_q = slerp(m_q, q, alpha(cr, dt));

    tvec = m_t;
    rvec = rvecFromQuat(m_q);
}

} // namespace te
