#include "Calibration.hpp"

#include <filesystem>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>

namespace te::detail {

CameraIntrinsics loadIntrinsics(const std::string& path, const std::string& key) {
    if (!std::filesystem::exists(path))
        throw Error(key + ": cannot open '" + path + "': no such file");
    cv::FileStorage fs;
    try {
        fs.open(path, cv::FileStorage::READ);
    } catch (const cv::Exception& e) {
        throw Error(key + ": cannot read '" + path + "' as an OpenCV YAML/XML file: " + e.msg);
    }
    if (!fs.isOpened())
        throw Error(key + ": cannot read '" + path + "' as an OpenCV YAML/XML file");
    CameraIntrinsics c;
    cv::Mat k, d;
    fs["camera_matrix"] >> k;
    fs["distortion_coefficients"] >> d;
    if (k.rows != 3 || k.cols != 3)
        throw Error(key + ": '" + path + "' has no 3x3 'camera_matrix'");
    k.convertTo(k, CV_64F);
    c.K = cv::Matx33d(k.ptr<double>());
    if (!d.empty()) {
        d.convertTo(d, CV_64F);
        c.distortion = d.reshape(1, 1).clone();
    }
    int w = 0, h = 0;
    if (!fs["image_width"].empty())
        fs["image_width"] >> w;
    if (!fs["image_height"].empty())
        fs["image_height"] >> h;
    c.imageSize = cv::Size(w, h);
    return c;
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
