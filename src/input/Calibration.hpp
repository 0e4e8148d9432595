// Reading camera intrinsics from an OpenCV FileStorage file (private).
#pragma once

#include <string>
#include <thirdeye/core/CameraIntrinsics.hpp>

namespace te::detail {

/// Reads a camera file through te::CameraModel::fromFile (camera_matrix or K
/// or cameraMatrix, distortion, optional size); `key` names the setting in errors.
CameraIntrinsics loadIntrinsics(const std::string& path, const std::string& key);
/// The same camera for another image size (focal lengths and principal
/// point scaled, pixel centres kept at integer coordinates).
CameraIntrinsics scaleIntrinsics(const CameraIntrinsics& in, cv::Size size);

} // namespace te::detail
