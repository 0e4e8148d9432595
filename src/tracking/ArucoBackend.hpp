// ArucoBackend: MarkerDetector on OpenCV 4.6's cv::aruco::detectMarkers,
// configured from ArucoOptions (dictionary, corner refinement, ArUco3 mode).
#pragma once

#include "SearchResize.hpp"

#include <algorithm>
#include <opencv2/aruco.hpp>
#include <thirdeye/tracking/MarkerDetector.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>

namespace te {

class DictionaryProbe;

/// The camera for fitting edges where they are straight: `gray`'s pixel
/// (x, y) is the frame's (x, y) + offset.
struct EdgeCamera {
    cv::Matx33d K = cv::Matx33d::eye();
    cv::Mat D;
    bool distorted = false;
    cv::Point2f offset{0, 0};
};

/// Moves the four corners of a marker (clockwise, TL first) onto the
/// intersections of lines fitted to its black border's outer edges (in the
/// undistorted image when `camera` has distortion), each edge point found
/// within `range` px of the current side. Returns false and keeps the
/// corners when the fit is not possible or implausible. `scratch` is reused.
bool refineByEdges(const cv::Mat& gray, std::vector<cv::Point2f>& corners, double range,
                   const EdgeCamera* camera, std::vector<cv::Point2f>& scratch);

/// Whether `quad` spans `content` edge to edge (within `tolerance` px) in x
/// or in y. Inside white (the fast search's frame, the AprilTag detector's
/// pad) the adaptive threshold outlines the whole image as one dark
/// quadrilateral; read shrunk, as the second look reads a paper's outline,
/// a grey image with a white blob inside passed as a marker (DICT_4X4_50
/// id 17 on the moving sweep). Such quads are dropped: each has corners
/// within `tolerance` of two opposite edges, where OpenCV's default (3 px
/// from the border) finds no marker either. Empty `content`: false.
bool isWhiteFrameOutline(const std::vector<cv::Point2f>& quad, const cv::Rect2f& content,
                         float tolerance);

/// Border bits for tracker.borderwidth = b / (n + 2b) around `dataBits` = n
/// data bits per side (at least 1).
int arucoBorderBits(double borderWidth, int dataBits);

/// errorCorrectionRate, or the dictionary's safe default when it is -1.
double arucoErrorCorrectionRate(const ArucoOptions& options);

/// The fast search's one adaptive threshold window, px of the search image,
/// where it is downscaled (auto windows; a search that is not downscaled
/// uses OpenCV's three).
constexpr int kArucoFastWindow = 7;
/// OpenCV's default threshold windows (3, 13, 23: step 10), px.
constexpr int kOpenCvWindowMin = 3, kOpenCvWindowMax = 23;

/// The DetectorParameters that `options` describe (also used by the bench).
cv::Ptr<cv::aruco::DetectorParameters> arucoParameters(const ArucoOptions& options);

/// Sets ArUco3's minSideLengthCanonicalImg and minMarkerLengthRatioOriginalImg
/// so that markers of `minSide` px and more are found in an image whose
/// larger side is `maxDim`, the smallest searched at min(tauC, minSide) px;
/// also its minDistanceToBorder (0 when downscaled).
void aruco3Scale(cv::aruco::DetectorParameters& params, double minSide, double maxDim, int tauC);

/// The size of the image OpenCV 4.6's ArUco3 mode searches for a `size`
/// input with `params` (1:1 when useAruco3Detection is off).
cv::Size aruco3SearchSize(const cv::aruco::DetectorParameters& params, cv::Size size);

/// The width of white to put around a `size` frame, at least `minFrame` px,
/// such that the frame's pixel grid falls on whole pixels of ArUco3's search
/// image, or as close as a frame of up to minFrame + 15 px allows. The
/// search is `params`' with aruco3Scale(minSide, tauC) applied to the framed
/// size, or `params`' as they are when minSide <= 0.
int aruco3FrameWidth(int minFrame, cv::Size size, const cv::aruco::DetectorParameters& params,
                     double minSide, int tauC);

class ArucoBackend final : public MarkerDetector {
public:
    explicit ArucoBackend(const ArucoOptions& options);
    void detect(const cv::Mat& gray, double minSidePx, cv::Point2f offset,
                std::vector<Detection>& out) override;
    int idCount() const override { return m_dictionary->bytesList.rows; }
    std::string markerSet() const override { return m_options.dictionary; }
    void checkBoard(const BoardDefinition& board) const override;
    void setCamera(const cv::Matx33d& K, const cv::Mat& distortion) override {
        m_camera.K = K;
        m_camera.D = distortion.clone();
        m_camera.distorted = cv::countNonZero(distortion) > 0;
    }

private:
    ArucoOptions m_options;
    cv::Ptr<cv::aruco::Dictionary> m_dictionary;
    cv::Ptr<cv::aruco::DetectorParameters> m_params;    // full-frame search
    cv::Ptr<cv::aruco::DetectorParameters> m_roiParams; // fast path, ratio set per call
    std::vector<std::vector<cv::Point2f>> m_corners;    // reused across frames
    std::vector<int> m_ids;
    // What ThirdEye refines itself after detectMarkers: in ArUco3 mode
    // (OpenCV 4.6 refines nothing there) and for `edges`.
    CornerRefinement m_ownFast = CornerRefinement::None; // ArUco3 searches
    CornerRefinement m_ownFull = CornerRefinement::None; // full-resolution searches
    cv::TermCriteria m_subpixCriteria;
    EdgeCamera m_camera;
    std::vector<cv::Point2f> m_edgePoints;
    std::vector<std::vector<cv::Point2f>> m_rejected;
    cv::Ptr<cv::aruco::DetectorParameters> m_plainParams; // search(): ArUco3 off
    cv::Mat m_search;                                     // search(): the downscaled image
    LinearResize m_resize;                                // search(): makes m_search
    cv::Mat m_canonical, m_binary;                        // the second look's marker image
    int m_secondLookFound = 0;  // markers the second look added (last frame)
    int m_minFrame = kMinFrame; // px of white at least around the frame in fast mode
    cv::Mat m_framed;           // the frame inside them
    int m_whitePad = 0;         // px of white the caller put around its images
    // Where the caller's image lies in the searched one when it is framed or
    // padded with white (else empty): see isWhiteFrameOutline().
    cv::Rect2f m_content;
    void search(const cv::Mat& img, const cv::Ptr<cv::aruco::DetectorParameters>& params,
                bool rejected);
    void refine(const cv::Mat& gray, CornerRefinement method);
    void secondLook(const cv::Mat& gray, const cv::aruco::DetectorParameters& params,
                    double minSide);
    bool decodeAt(const cv::Mat& gray, std::vector<cv::Point2f>& c, int& id);

public:
    /// Markers the second look (ArucoOptions::secondLook) added in the last
    /// detect() call: for tests and the benchmarks.
    int secondLookFound() const { return m_secondLookFound; }
    /// The images given to detect() are already framed by px of white
    /// (AprilTagFastDetector does that): the outline of what is inside is
    /// never taken for a marker (isWhiteFrameOutline).
    void setWhitePad(int px) { m_whitePad = std::max(0, px); }
    /// Whether detect() frames `gray` with white itself (the fast mode's
    /// whole-frame search), with at least setMinFrame() px.
    bool framesWhole(const cv::Mat& gray, double minSidePx) const;
    /// The least white frame of the whole-frame search (kMinFrame by
    /// default; the AprilTag detector wants a wider quiet zone).
    void setMinFrame(int px) { m_minFrame = std::max(kMinFrame, px); }
    static constexpr int kMinFrame = 2;
};

/// tracker.aruco.dictionary = auto: probes the frames (DictionaryProbe.hpp)
/// and reports nothing until the probe decides; from then on it is the
/// ArucoBackend of the chosen dictionary. Probes every frame of the first
/// kEveryFrame, then every kThenEvery-th (the probe searches nine times).
class AutoArucoBackend final : public MarkerDetector {
public:
    static constexpr int kEveryFrame = 30, kThenEvery = 10;
    explicit AutoArucoBackend(const TrackerOptions& options);
    ~AutoArucoBackend() override;
    void detect(const cv::Mat& gray, double minSidePx, cv::Point2f offset,
                std::vector<Detection>& out) override;
    /// Before the choice: DICT_ARUCO_ORIGINAL's 1024, the most of any family.
    int idCount() const override;
    /// The chosen dictionary, "auto" before.
    std::string markerSet() const override;
    void checkBoard(const BoardDefinition& board) const override;
    void setCamera(const cv::Matx33d& K, const cv::Mat& distortion) override;

private:
    TrackerOptions m_options;
    std::unique_ptr<DictionaryProbe> m_probe;
    std::unique_ptr<ArucoBackend> m_chosen;
    int m_calls = 0;
    cv::Matx33d m_K = cv::Matx33d::eye();
    cv::Mat m_D;
};

} // namespace te
