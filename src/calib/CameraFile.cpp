#include "OutputFolder.hpp"

#include <algorithm>
#include <cctype>
#include <opencv2/core/persistence.hpp>
#include <thirdeye/calib/CameraFile.hpp>
#include <thirdeye/core/AtomicFile.hpp>
#include <thirdeye/core/Error.hpp>

namespace te {
namespace {

std::string lowerExt(const std::filesystem::path& p) {
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return e;
}

} // namespace

void checkCameraFileName(const std::filesystem::path& path) {
    const std::string e = lowerExt(path);
    if (e != ".xml" && e != ".yml" && e != ".yaml" && e != ".json")
        throw Error("output '" + path.string() +
                    "': end the camera file name in .yml, .yaml, .xml or .json (OpenCV "
                    "FileStorage formats)");
}

std::string cameraFileText(const CalibrationResult& r, const std::filesystem::path& path) {
    checkCameraFileName(path);
    const std::string e = lowerExt(path);
    const int format = e == ".xml"    ? cv::FileStorage::FORMAT_XML
                       : e == ".json" ? cv::FileStorage::FORMAT_JSON
                                      : cv::FileStorage::FORMAT_YAML;
    cv::FileStorage fs(".", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | format);
    fs << "calibration_time" << r.calibrationTime;
    fs << "image_width" << r.camera.imageSize.width;
    fs << "image_height" << r.camera.imageSize.height;
    fs << "flags" << r.flags;
    fs << "camera_matrix" << cv::Mat(r.camera.K);
    fs << "distortion_coefficients" << r.camera.distortion;
    fs << "avg_reprojection_error" << r.rms;
    fs << "nr_of_frames" << r.usedViews;
    fs << "pattern" << r.pattern.describe();
    fs << "board_type" << toString(r.pattern.type);
    fs << "board_width" << r.pattern.size.width;
    fs << "board_height" << r.pattern.size.height;
    fs << "square_size" << r.pattern.squareSize;
    if (r.pattern.type == PatternType::Charuco) {
        fs << "marker_size" << r.pattern.markerSize;
        fs << "dictionary" << r.pattern.dictionary;
    }
    std::vector<std::string> names;
    std::vector<double> errors;
    for (const auto& v : r.views)
        if (v.used()) {
            names.push_back(v.name);
            errors.push_back(v.error);
        }
    fs << "view_names" << names;
    fs << "per_view_reprojection_errors" << cv::Mat(errors, true);
    fs << "coverage" << r.coverage.fraction();
    return fs.releaseAndGetString();
}

void writeCameraFile(const std::filesystem::path& path, const CalibrationResult& result) {
    requireOutputFolder(path, "output");
    AtomicFiles out;
    out.add(path, cameraFileText(result, path));
    out.commit();
}

} // namespace te
