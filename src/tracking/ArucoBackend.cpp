#include "ArucoBackend.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/markers/Dictionary.hpp>

namespace te {

cv::Ptr<cv::aruco::DetectorParameters> arucoParameters(const ArucoOptions& o) {
    auto p = cv::aruco::DetectorParameters::create();
    switch (o.cornerRefinement) {
    case CornerRefinement::None:
        p->cornerRefinementMethod = cv::aruco::CORNER_REFINE_NONE;
        break;
    case CornerRefinement::Subpix:
        p->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
        break;
    case CornerRefinement::Contour:
        p->cornerRefinementMethod = cv::aruco::CORNER_REFINE_CONTOUR;
        break;
    case CornerRefinement::AprilTag:
        p->cornerRefinementMethod = cv::aruco::CORNER_REFINE_APRILTAG;
        break;
    }
    p->cornerRefinementWinSize = o.cornerRefinementWinSize;
    p->adaptiveThreshConstant = o.adaptiveThreshConstant;
    // Auto windows: the ArUco3 search image is scaled so that the smallest
    // marker is tau_c px wide, so one small window finds every marker edge
    // (measured on the synthetic sweep: no loss against three windows, about
    // half the time); the full-resolution search keeps OpenCV's three.
    const int autoMin = o.fast ? 7 : 3, autoMax = o.fast ? 7 : 23;
    p->adaptiveThreshWinSizeMin =
        o.adaptiveThreshWinSizeMin > 0 ? o.adaptiveThreshWinSizeMin : autoMin;
    p->adaptiveThreshWinSizeMax =
        o.adaptiveThreshWinSizeMax > 0 ? o.adaptiveThreshWinSizeMax : autoMax;
    p->adaptiveThreshWinSizeMax =
        std::max(p->adaptiveThreshWinSizeMax, p->adaptiveThreshWinSizeMin);
    p->adaptiveThreshWinSizeStep =
        o.adaptiveThreshWinSizeStep > 0 ? o.adaptiveThreshWinSizeStep : 10;
    p->minMarkerPerimeterRate = o.minMarkerPerimeterRate;
    p->errorCorrectionRate = o.errorCorrectionRate;
    p->detectInvertedMarker = o.detectInverted;
    p->markerBorderBits = std::max(1, o.borderBits);
    // OpenCV 4.6 throws in ArUco3 mode unless both of these are set.
    p->useAruco3Detection = o.fast;
    p->minSideLengthCanonicalImg = o.minSideLengthCanonical;
    p->minMarkerLengthRatioOriginalImg =
        static_cast<float>(o.minMarkerLengthRatio >= 0 ? o.minMarkerLengthRatio : 0.0);
    return p;
}

ArucoBackend::ArucoBackend(const ArucoOptions& options)
    : m_options(options), m_dictionary(arucoDictionary(options.dictionary)),
      m_params(arucoParameters(options)) {
    // The fast path always searches its regions in ArUco3 mode.
    ArucoOptions roi = options;
    roi.fast = true;
    m_roiParams = arucoParameters(roi);
    // Measured on OpenCV 4.6: with useAruco3Detection every
    // cornerRefinementMethod gives the unrefined corners. So in fast mode
    // (and on the fast path, which uses it) the corners are refined here, at
    // full resolution, with cornerSubPix.
    if (options.cornerRefinement != CornerRefinement::None) {
        m_ownSubpix = true;
        m_subpixCriteria = cv::TermCriteria(cv::TermCriteria::MAX_ITER | cv::TermCriteria::EPS,
                                            m_params->cornerRefinementMaxIterations,
                                            m_params->cornerRefinementMinAccuracy);
        if (options.fast && options.cornerRefinement != CornerRefinement::Subpix)
            logWarning(std::string("tracker.aruco.cornerrefinement = ") +
                       toString(options.cornerRefinement) +
                       " is ignored by OpenCV 4.6 in ArUco3 mode (tracker.aruco.fast = true); "
                       "corners are refined with subpix instead");
    }
    if (options.fast)
        m_params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_NONE;
    m_roiParams->cornerRefinementMethod = cv::aruco::CORNER_REFINE_NONE;
}

void ArucoBackend::detect(const cv::Mat& gray, double minSidePx, cv::Point2f offset,
                          std::vector<Detection>& out) {
    cv::Ptr<cv::aruco::DetectorParameters> params = m_params;
    const double maxDim = std::max(gray.cols, gray.rows);
    if (m_options.fast && m_options.minMarkerLengthRatio < 0) {
        // ArUco3 finds markers down to tau_c + tau_i * max(w, h) pixels
        // (Romero-Ramirez et al. 2018, eq. 2). For the smallest wanted side
        // L = minMarkerSize * max(w, h): tau_c = min(option, L) and
        // tau_i = (L - tau_c) / max(w, h).
        const double L = m_options.minMarkerSize * maxDim;
        const double tc = std::clamp(L, 4.0, static_cast<double>(m_options.minSideLengthCanonical));
        m_params->minSideLengthCanonicalImg = static_cast<int>(tc);
        m_params->minMarkerLengthRatioOriginalImg =
            static_cast<float>(std::clamp((L - tc) / maxDim, 0.0, 0.9));
    }
    if (minSidePx > 0) {
        // The fast path's hint, the same way, inside the region.
        const double tc =
            std::clamp(minSidePx, 4.0, static_cast<double>(m_options.minSideLengthCanonical));
        m_roiParams->minSideLengthCanonicalImg = static_cast<int>(tc);
        m_roiParams->minMarkerLengthRatioOriginalImg =
            static_cast<float>(std::clamp((minSidePx - tc) / maxDim, 0.0, 0.9));
        params = m_roiParams;
    }
    m_corners.clear();
    m_ids.clear();
    cv::aruco::detectMarkers(gray, m_dictionary, m_corners, m_ids, params);
    if (m_ownSubpix && params->useAruco3Detection) {
        for (auto& c : m_corners) {
            double minEdge = 1e9;
            for (int k = 0; k < 4; ++k)
                minEdge = std::min(minEdge, cv::norm(c[k] - c[(k + 1) % 4]));
            // The window must stay inside the black border's neighbourhood
            // on small markers (a border cell is side / (bits + 2)).
            const int w = std::clamp(static_cast<int>(minEdge / 10), 2,
                                     std::max(2, m_options.cornerRefinementWinSize));
            cv::cornerSubPix(gray, c, cv::Size(w, w), cv::Size(-1, -1), m_subpixCriteria);
        }
    }
    // OpenCV 4.6's AprilTag refinement keeps AprilTag's pixel convention
    // (centres at half-integers): its corners sit about +0.5 px off
    // (measured +0.43 px mean on the synthetic sweep, where subpix and
    // contour are within 0.003 px). Move them back to OpenCV's convention.
    const float shift =
        params->cornerRefinementMethod == cv::aruco::CORNER_REFINE_APRILTAG ? -0.5f : 0.0f;
    for (std::size_t i = 0; i < m_ids.size(); ++i) {
        Detection d;
        d.id = m_ids[i];
        for (int k = 0; k < 4; ++k)
            d.corners[static_cast<std::size_t>(k)] =
                m_corners[i][static_cast<std::size_t>(k)] + offset + cv::Point2f(shift, shift);
        out.push_back(d);
    }
}

} // namespace te
