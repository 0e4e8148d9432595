// Overlay: 2D drawing with OpenCV on the camera image, for demos that need
// no 3D (the thesis's OCVThirdEyeApp / ARSimpleApp): labels, lines, marker
// outlines and pose axes. Coordinates are the input image's pixels (OpenCV
// convention, y down), where the tracker reports corners and centres.
// Colours are OpenCV BGR scalars.
//
// The overlay draws into a cv::Mat it does not own (te::App::image(), the
// frame's BGR copy for this step); draw before App::drawBackground() uploads
// it.
//
//   te::Overlay o = overlay();                       // inside a demo's render()
//   for (const auto& m : markers()) o.label("id : " + std::to_string(m.id), m.center);
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <thirdeye/core/CameraModel.hpp>
#include <thirdeye/tracking/MarkerInfo.hpp>

namespace te {

/// How Overlay writes text.
struct LabelStyle {
    cv::Scalar color{255, 255, 255};     ///< text
    cv::Scalar background{0, 0, 0, 160}; ///< box behind the text; alpha 0 = no box
    double scale = 0.8;                  ///< cv::putText font scale
    int thickness = 2;                   ///< stroke width, px
};

/// 2D drawing on the frame before it is shown: labels, lines, marker
/// outlines and axes.
class Overlay {
public:
    /// Draws on `image` (CV_8UC3 BGR); `camera` (optional) projects 3D axes.
    explicit Overlay(cv::Mat& image, const CameraModel* camera = nullptr);

    /// Text centred on `at`, on a translucent box.
    void label(const std::string& text, cv::Point2f at, const LabelStyle& style = {});
    /// Text with its top-left corner at `at` (status lines, fps).
    void text(const std::string& text, cv::Point2f at, const LabelStyle& style = {});
    /// A line from `a` to `b` (pixels; `color` BGR).
    void line(cv::Point2f a, cv::Point2f b, cv::Scalar color = {255, 0, 0}, int thickness = 2);
    /// The marker's quadrilateral, with a dot on its first (top-left) corner.
    void markerOutline(const MarkerInfo& marker, cv::Scalar color = {0, 255, 0}, int thickness = 2);
    /// The marker's x (red), y (green) and z (blue) axes, `length` long in
    /// pose units (tracker.patternwidth units); needs the camera.
    void axes(const MarkerInfo& marker, double length, int thickness = 2);

    cv::Mat& image() { return m_image; } ///< the image drawn on

private:
    cv::Mat& m_image;
    const CameraModel* m_camera;
};

} // namespace te
