// CameraFile: writes a calibration as an OpenCV FileStorage file — XML, YAML
// or JSON by the extension — in the layout of OpenCV's calibration sample,
// which the tracker's CameraModel reads (tracker.calibrationfile):
//
//   calibration_time: "2024-05-01T12:00:00+0200"
//   image_width: 640              image_height: 480
//   flags: 0
//   camera_matrix: !!opencv-matrix 3x3 (fx 0 cx / 0 fy cy / 0 0 1)
//   distortion_coefficients: !!opencv-matrix 1xN (k1 k2 p1 p2 k3 ...)
//   avg_reprojection_error: 0.17  (px, RMS over all corners used)
// plus what the calibration was made from: pattern (text), board_type,
// board_width/board_height, square_size/marker_size (m), dictionary
// (ChArUco), nr_of_frames, view_names, per_view_reprojection_errors and
// coverage (fraction of the image grid with corners).
//
// The file is written to a temporary name and renamed when complete.
//
//   te::writeCameraFile("camera.yml", result);
#pragma once

#include <filesystem>
#include <string>
#include <thirdeye/calib/Calibrator.hpp>

namespace te {

/// Throws te::Error unless `path` ends in .xml, .yml, .yaml or .json (any case).
void checkCameraFileName(const std::filesystem::path& path);
/// The file's text in the format its extension names.
std::string cameraFileText(const CalibrationResult& result, const std::filesystem::path& path);
/// Writes cameraFileText() atomically; te::Error naming the path on failure.
void writeCameraFile(const std::filesystem::path& path, const CalibrationResult& result);

} // namespace te
