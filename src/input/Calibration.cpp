#include "Calibration.hpp"

#include <thirdeye/core/CameraModel.hpp>

namespace te::detail {

// One reader for camera files (te::CameraModel): the same node names, checks
// and bounds as the tracker's tracker.calibrationfile.
CameraIntrinsics loadIntrinsics(const std::string& path, const std::string& key) {
    return CameraModel::fromFile(path, key).intrinsics();
}

CameraIntrinsics scaleIntrinsics(const CameraIntrinsics& in, cv::Size size) {
    CameraIntrinsics c = in;
    c.distortion = in.distortion.clone();
    if (in.imageSize.width <= 0 || in.imageSize.height <= 0 || in.imageSize == size) {
        c.imageSize = size;
        return c;
    }
    const double sx = double(size.width) / in.imageSize.width;
    const double sy = double(size.height) / in.imageSize.height;
    c.K(0, 0) *= sx;
    c.K(0, 1) *= sx;
    c.K(1, 1) *= sy;
    c.K(0, 2) = (in.K(0, 2) + 0.5) * sx - 0.5;
    c.K(1, 2) = (in.K(1, 2) + 0.5) * sy - 0.5;
    c.imageSize = size;
    return c;
}

} // namespace te::detail
