// Pose: small conversions between the tracker's pose representations — the
// OpenCV pair (rvec, tvec), 4x4 matrices, the OpenGL model matrix — and the
// marker's object points. Pure functions, no state.
//
//   glm::mat4 model = te::modelMatrixFromPose(m.rvec, m.tvec);  // == m.modelMatrix
//   double deg = te::rotationAngleDeg(m.rvec, truth.rvec);      // pose error
#pragma once

#include <array>
#include <glm/mat4x4.hpp>
#include <opencv2/core.hpp>

namespace te {

/// The four corners of a marker of side `side` in marker coordinates, in the
/// order the detectors report them and SOLVEPNP_IPPE_SQUARE expects:
/// (-s/2, s/2, 0), (s/2, s/2, 0), (s/2, -s/2, 0), (-s/2, -s/2, 0).
std::array<cv::Point3f, 4> markerObjectPoints(double side);

/// Marker → OpenCV camera as a 4x4 matrix [R(rvec) | tvec].
cv::Matx44d poseMatrix(const cv::Vec3d& rvec, const cv::Vec3d& tvec);
/// Marker → OpenGL camera: diag(1, -1, -1, 1) * [R(rvec) | tvec], as glm
/// (column-major) matrix.
glm::mat4 modelMatrixFromPose(const cv::Vec3d& rvec, const cv::Vec3d& tvec);
/// The same from a 4x4 marker → OpenCV camera matrix.
glm::mat4 modelMatrixFromPose(const cv::Matx44d& markerToCvCamera);

/// Angle of the rotation R(a)^T R(b), degrees in [0, 180].
double rotationAngleDeg(const cv::Vec3d& a, const cv::Vec3d& b);

} // namespace te
