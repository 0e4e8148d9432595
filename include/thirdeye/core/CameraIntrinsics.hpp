// CameraIntrinsics: a pinhole camera with OpenCV's distortion model, in the
// OpenCV camera convention (x right, y down, z forward, pixel centres at
// integer coordinates). Plain data shared by the input module (synthetic
// frames carry the camera that made them) and the tracker (CameraModel loads
// and scales it, and turns it into an OpenGL projection).
#pragma once

#include <opencv2/core.hpp>

namespace te {

/// A pinhole camera with lens distortion, as OpenCV describes it.
struct CameraIntrinsics {
    cv::Matx33d K = cv::Matx33d::eye();                ///< fx 0 cx / 0 fy cy / 0 0 1, pixels
    cv::Mat distortion = cv::Mat::zeros(1, 5, CV_64F); ///< k1 k2 p1 p2 [k3 [k4 k5 k6]], CV_64F row
    cv::Size imageSize;                                ///< the size K is valid for

    double fx() const { return K(0, 0); } ///< focal length along x, px
    double fy() const { return K(1, 1); } ///< focal length along y, px
    double cx() const { return K(0, 2); } ///< principal point x, px
    double cy() const { return K(1, 2); } ///< principal point y, px
};

} // namespace te
