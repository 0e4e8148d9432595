#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <thirdeye/app/Overlay.hpp>
#include <thirdeye/core/Error.hpp>

namespace te {

Overlay::Overlay(cv::Mat& image, const CameraModel* camera) : m_image(image), m_camera(camera) {}

namespace {

void box(cv::Mat& img, cv::Rect r, const cv::Scalar& bg) {
    r &= cv::Rect(0, 0, img.cols, img.rows);
    if (r.area() == 0 || bg[3] <= 0)
        return;
    cv::Mat roi = img(r);
    const double a = bg[3] >= 255 ? 1.0 : bg[3] / 255.0;
    cv::Mat fill(roi.size(), roi.type(), cv::Scalar(bg[0], bg[1], bg[2]));
    cv::addWeighted(fill, a, roi, 1.0 - a, 0.0, roi);
}

} // namespace

void Overlay::label(const std::string& text, cv::Point2f at, const LabelStyle& s) {
    int baseline = 0;
    const cv::Size size =
        cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, s.scale, s.thickness, &baseline);
    const cv::Point origin(cvRound(at.x - size.width / 2.0), cvRound(at.y + size.height / 2.0));
    box(m_image,
        {origin.x - 6, origin.y - size.height - 6, size.width + 12, size.height + baseline + 12},
        s.background);
    cv::putText(m_image, text, origin, cv::FONT_HERSHEY_SIMPLEX, s.scale, s.color, s.thickness,
                cv::LINE_AA);
}

void Overlay::text(const std::string& text, cv::Point2f at, const LabelStyle& s) {
    int baseline = 0;
    const cv::Size size =
        cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, s.scale, s.thickness, &baseline);
    const cv::Point origin(cvRound(at.x), cvRound(at.y) + size.height);
    box(m_image,
        {origin.x - 4, origin.y - size.height - 4, size.width + 8, size.height + baseline + 8},
        s.background);
    cv::putText(m_image, text, origin, cv::FONT_HERSHEY_SIMPLEX, s.scale, s.color, s.thickness,
                cv::LINE_AA);
}

void Overlay::line(cv::Point2f a, cv::Point2f b, cv::Scalar color, int thickness) {
    // Sub-pixel endpoints: 4 fractional bits.
    constexpr int shift = 4;
    constexpr float k = 1 << shift;
    cv::line(m_image, cv::Point(cvRound(a.x * k), cvRound(a.y * k)),
             cv::Point(cvRound(b.x * k), cvRound(b.y * k)), color, thickness, cv::LINE_AA, shift);
}

void Overlay::markerOutline(const MarkerInfo& m, cv::Scalar color, int thickness) {
    for (int i = 0; i < 4; ++i)
        line(m.corners[static_cast<std::size_t>(i)],
             m.corners[static_cast<std::size_t>((i + 1) % 4)], color, thickness);
    cv::circle(m_image, cv::Point(cvRound(m.corners[0].x), cvRound(m.corners[0].y)), thickness + 3,
               color, cv::FILLED, cv::LINE_AA);
}

void Overlay::axes(const MarkerInfo& m, double length, int thickness) {
    if (!m_camera)
        throw Error("Overlay::axes needs the camera model (te::App::overlay() passes it)");
    const auto& k = m_camera->intrinsics();
    cv::drawFrameAxes(m_image, cv::Mat(k.K), k.distortion, m.rvec, m.tvec,
                      static_cast<float>(length), thickness);
}

} // namespace te
