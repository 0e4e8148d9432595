#include <algorithm>
#include <opencv2/calib3d.hpp>
#include <thirdeye/tracking/Pose.hpp>

namespace te {

std::array<cv::Point3f, 4> markerObjectPoints(double side) {
    const float h = static_cast<float>(side / 2);
    return {cv::Point3f(-h, h, 0), cv::Point3f(h, h, 0), cv::Point3f(h, -h, 0),
            cv::Point3f(-h, -h, 0)};
}

cv::Matx44d poseMatrix(const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
    cv::Matx33d R;
    cv::Rodrigues(rvec, R);
    return {R(0, 0), R(0, 1), R(0, 2), tvec[0], R(1, 0), R(1, 1), R(1, 2), tvec[1],
            R(2, 0), R(2, 1), R(2, 2), tvec[2], 0,       0,       0,       1};
}

glm::mat4 modelMatrixFromPose(const cv::Matx44d& T) {
    glm::mat4 M(1.0f);
    for (int r = 0; r < 3; ++r) {
        // Rows 1 and 2 change sign: OpenGL's y and z point the other way.
        const double s = r == 0 ? 1.0 : -1.0;
        for (int c = 0; c < 4; ++c)
            M[c][r] = static_cast<float>(s * T(r, c));
    }
    return M;
}

glm::mat4 modelMatrixFromPose(const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
    return modelMatrixFromPose(poseMatrix(rvec, tvec));
}

double rotationAngleDeg(const cv::Vec3d& a, const cv::Vec3d& b) {
    cv::Matx33d Ra, Rb;
    cv::Rodrigues(a, Ra);
    cv::Rodrigues(b, Rb);
    // The norm of the relative rotation vector: exact also for tiny angles,
    // where acos((trace - 1) / 2) loses precision.
    const cv::Matx33d D = Ra.t() * Rb;
    cv::Vec3d r;
    cv::Rodrigues(D, r);
    return std::min(180.0, cv::norm(r) * 180.0 / CV_PI);
}

} // namespace te
