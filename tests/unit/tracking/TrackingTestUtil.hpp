// Helpers for the tracking tests: default tracker options through the real
// schema, and a tiny exact renderer of one marker at a known pose (pinhole,
// no distortion, 4x supersampled) for tests of corner conventions that must
// not depend on another module. Accuracy tests use the input module's
// synthetic source instead.
#pragma once

#include <array>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/input/Frame.hpp>
#include <thirdeye/markers/Dictionary.hpp>
#include <thirdeye/tracking/Pose.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>
#include <utility>
#include <vector>

namespace te::test {

/// Tracker options from the schema's defaults with `overrides` ("k=v") applied.
inline TrackerOptions optionsWith(const std::vector<std::string>& overrides = {}) {
    Schema s;
    declareTrackerParameters(s);
    ParameterList pl;
    for (const auto& o : overrides)
        pl.applyOverride(o);
    s.validate(pl);
    s.applyDefaults(pl);
    return trackerOptions(pl);
}

inline cv::Matx33d pinhole(double f, cv::Size size) {
    return {f, 0, 0.5 * (size.width - 1), 0, f, 0.5 * (size.height - 1), 0, 0, 1};
}

/// The rotation of a marker facing the camera (its z towards the camera,
/// its y up in the image), then turned by `extra` (camera axes): the
/// marker-to-camera rotation R(extra) * diag(1, -1, -1).
inline cv::Vec3d facing(const cv::Vec3d& extra) {
    cv::Matx33d R;
    cv::Rodrigues(extra, R);
    const cv::Matx33d F(1, 0, 0, 0, -1, 0, 0, 0, -1);
    cv::Vec3d r;
    cv::Rodrigues(R * F, r);
    return r;
}

/// The image corners of a marker of `side` at pose (rvec, tvec), pinhole K.
inline std::array<cv::Point2f, 4> projectCorners(const cv::Matx33d& K, double side,
                                                 const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
    const auto obj = markerObjectPoints(side);
    std::vector<cv::Point3f> o(obj.begin(), obj.end());
    std::vector<cv::Point2f> p;
    cv::projectPoints(o, rvec, tvec, K, cv::noArray(), p);
    return {p[0], p[1], p[2], p[3]};
}

/// Draws marker `id` of `dictionary` (black square of `side`, a white quiet
/// zone of two cells around it: with one cell, OpenCV 4.6 may merge the
/// marker with the quiet zone's outline and drop it as "too close") at pose (rvec, tvec) into
/// `image` (CV_8UC1).
inline void renderMarker(cv::Mat& image, const cv::Matx33d& K, const std::string& dictionary,
                         int id, double side, const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
    const int ss = 4; // supersampling factor
    const auto dict = arucoDictionary(dictionary);
    const int cells = dict->markerSize + 2; // bits + black border
    const int cellPx = 16;
    cv::Mat marker;
    cv::aruco::drawMarker(dict, id, cells * cellPx, marker, 1);
    const int quiet = 2 * cellPx;
    cv::Mat tile(marker.rows + 2 * quiet, marker.cols + 2 * quiet, CV_8UC1, cv::Scalar(255));
    marker.copyTo(tile(cv::Rect(quiet, quiet, marker.cols, marker.rows)));
    const double n = marker.cols, m = tile.cols;
    // Tile pixel (u, v) centre -> marker plane (X, Y): the black square spans
    // the pixel edges [quiet, quiet + n].
    const cv::Matx33d A(side / n, 0, side / n * (0.5 - m / 2), 0, -side / n,
                        -side / n * (0.5 - m / 2), 0, 0, 1);
    cv::Matx33d R;
    cv::Rodrigues(rvec, R);
    const cv::Matx33d Rt(R(0, 0), R(0, 1), tvec[0], R(1, 0), R(1, 1), tvec[1], R(2, 0), R(2, 1),
                         tvec[2]);
    // Supersampled pixel x_s = (x + 0.5) * ss - 0.5.
    const cv::Matx33d S(ss, 0, 0.5 * ss - 0.5, 0, ss, 0.5 * ss - 0.5, 0, 0, 1);
    const cv::Matx33d H = S * K * Rt * A;
    cv::Mat big;
    cv::resize(image, big, cv::Size(), ss, ss, cv::INTER_NEAREST);
    cv::warpPerspective(tile, big, cv::Mat(H), big.size(), cv::INTER_LINEAR,
                        cv::BORDER_TRANSPARENT);
    cv::resize(big, image, image.size(), 0, 0, cv::INTER_AREA);
}

inline Frame grayFrame(const cv::Mat& gray, std::int64_t index = 0) {
    Frame f;
    f.pixels = gray;
    f.format = PixelFormat::GRAY;
    f.size = gray.size();
    f.index = index;
    f.origin = "test";
    return f;
}

} // namespace te::test
