// CameraModel: the camera the tracker estimates poses with (and the one
// reader of camera files: the input's synthetic camera uses it too) — intrinsics and
// lens distortion from an OpenCV calibration file, or a generic pinhole from
// a field of view — and what the renderer needs to match it: the OpenGL
// projection matrix and the undistortion map for the background image.
//
// Calibration files are OpenCV FileStorage (XML or YAML, as OpenCV's
// calibration tools write them): `camera_matrix` (or `K`, `cameraMatrix`),
// 3x3; `distortion_coefficients` (or `D`, `distCoeffs`), 4/5/8/12/14 values;
// optional `image_width`/`image_height`, the size the calibration is valid
// for. scaledTo() adapts the model to frames of another size (fx, cx scale
// with the width, fy, cy with the height, about pixel edges). A file without
// a size is assumed to be calibrated at the size of the frames it is used
// with (no scaling) — logged as a warning. A file is read as hostile input:
// a regular file of at most te::limits().calibrationBytes, nested at most
// calibrationDepth levels (InputFile.hpp), checked before OpenCV parses it.
//
// Projection: projectionMatrix(near, far) maps OpenGL camera coordinates
// (x right, y up, looking down -z) to clip space so that a point lands, after
// the viewport transform of a width x height viewport, on the pixel where the
// distortion-free pinhole camera K sees it, in OpenCV's pixel convention
// (centre of the top-left pixel at (0, 0), y down). Distortion is not
// representable in a projection matrix: render over the undistorted
// background (undistortMaps()), where marker corners sit at undistortPoints().
//
//   te::CameraModel cam = te::CameraModel::fromFile("camera.yml");
//   cam = cam.scaledTo(frame.size);
//   glm::mat4 P = cam.projectionMatrix(0.01, 100.0);
//   cv::Mat m1, m2; cam.undistortMaps(m1, m2);   // cv::remap(frame, bg, m1, m2, INTER_LINEAR)
#pragma once

#include <filesystem>
#include <glm/mat4x4.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <thirdeye/core/CameraIntrinsics.hpp>
#include <vector>

namespace te {

/// The tracker's camera: intrinsics, where they came from, scaling to the
/// frame size and the OpenGL projection (see the top of this file).
class CameraModel {
public:
    /// A 640x480 generic camera with a 60 degree horizontal field of view.
    CameraModel();
    /// Uses `intrinsics` as given (e.g. the camera of a synthetic frame).
    /// An empty imageSize means "the size of the frames it is used with".
    explicit CameraModel(CameraIntrinsics intrinsics, std::string origin = "<code>");

    /// Loads a calibration file; throws te::Error naming `key` (the option it
    /// came from), the file and the missing or malformed node.
    static CameraModel fromFile(const std::filesystem::path& file,
                                const std::string& key = "tracker.calibrationfile");
    /// A distortion-free pinhole with square pixels, the principal point at
    /// the image centre and `horizontalFovDeg` across the width.
    static CameraModel fromFieldOfView(double horizontalFovDeg, cv::Size size);

    /// K, distortion and the size they are valid for.
    const CameraIntrinsics& intrinsics() const { return m_intrinsics; }
    /// The size the intrinsics are valid for; empty when the file had none.
    cv::Size imageSize() const { return m_intrinsics.imageSize; }
    bool hasDistortion() const; ///< some distortion coefficient is not 0
    /// Made from a field of view (no calibration): poses are approximate.
    bool isGeneric() const { return m_generic; }
    /// Where the model came from: a file name, "field of view 60 deg", ...
    const std::string& origin() const { return m_origin; }

    /// The model for frames of `size` (see the top of this file); a generic
    /// model keeps its horizontal field of view. Warns when
    /// the aspect ratio differs by more than 1 % (the frame is probably
    /// cropped, not scaled) or when the file had no size.
    CameraModel scaledTo(cv::Size size) const;

    /// OpenGL projection matching this camera at imageSize() (see above).
    /// near/far are positive distances in the units of the poses.
    glm::mat4 projectionMatrix(double nearPlane, double farPlane) const;
    /// Maps for cv::remap that undistort a frame of imageSize() into the
    /// pinhole image of the same K that projectionMatrix() describes.
    void undistortMaps(cv::Mat& map1, cv::Mat& map2, int map1Type = CV_16SC2) const;
    /// Distorted pixel positions → positions in that undistorted image.
    void undistortPoints(const std::vector<cv::Point2f>& distorted,
                         std::vector<cv::Point2f>& undistorted) const;
    /// OpenCV camera point → distorted pixel (what cv::projectPoints gives).
    cv::Point2d project(const cv::Point3d& cameraPoint) const;

private:
    CameraIntrinsics m_intrinsics;
    std::string m_origin;
    bool m_generic = false;
    double m_fovDeg = 0; ///< generic models are rebuilt, not scaled, for another size
};

} // namespace te
