// Reading camera intrinsics from an OpenCV FileStorage file (private).
#pragma once

#include <string>
#include <thirdeye/core/CameraIntrinsics.hpp>

namespace te::detail {

/// Reads camera_matrix, distortion_coefficients and (if present)
/// image_width/image_height from `path`; `key` names the setting in errors.
CameraIntrinsics loadIntrinsics(const std::string& path, const std::string& key);
/// The same camera for another image size (focal lengths and principal
/// point scaled, pixel centres kept at integer coordinates).
CameraIntrinsics scaleIntrinsics(const CameraIntrinsics& in, cv::Size size);

} // namespace te::detail
