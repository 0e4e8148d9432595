// ArucoBackend: MarkerDetector on OpenCV 4.6's cv::aruco::detectMarkers,
// configured from ArucoOptions (dictionary, corner refinement, ArUco3 mode).
#pragma once

#include "MarkerDetector.hpp"

#include <opencv2/aruco.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>

namespace te {

/// Moves the four corners of a marker (clockwise, TL first) onto the
/// intersections of lines fitted to its black border's outer edges, each
/// edge point found within `range` px of the current side. Keeps the corners
/// when the fit is not possible or implausible.
void refineByEdges(const cv::Mat& gray, std::vector<cv::Point2f>& corners, double range);

/// The DetectorParameters that `options` describe (also used by the bench).
cv::Ptr<cv::aruco::DetectorParameters> arucoParameters(const ArucoOptions& options);

class ArucoBackend final : public MarkerDetector {
public:
    explicit ArucoBackend(const ArucoOptions& options);
    void detect(const cv::Mat& gray, double minSidePx, cv::Point2f offset,
                std::vector<Detection>& out) override;
    int idCount() const override { return m_dictionary->bytesList.rows; }

private:
    ArucoOptions m_options;
    cv::Ptr<cv::aruco::Dictionary> m_dictionary;
    cv::Ptr<cv::aruco::DetectorParameters> m_params;    // full-frame search
    cv::Ptr<cv::aruco::DetectorParameters> m_roiParams; // fast path, ratio set per call
    std::vector<std::vector<cv::Point2f>> m_corners;    // reused across frames
    std::vector<int> m_ids;
    // OpenCV 4.6 skips corner refinement in ArUco3 mode: refine ourselves.
    bool m_ownSubpix = false;
    cv::TermCriteria m_subpixCriteria;
};

} // namespace te
