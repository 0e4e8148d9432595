// Calibrator: camera intrinsics and lens distortion from views of a
// chessboard or a ChArUco board (thesis §5.2.9: OpenCV's calibration with the
// 9x6 chessboard), with the checks that make a calibration trustworthy.
//
// Each view offered with addView() is accepted or rejected with its reason:
//  - pattern not found (chessboard: cv::findChessboardCorners; ChArUco:
//    markers, then cv::aruco::interpolateCornersCharuco);
//  - blurred: the edge width — pixels an edge of the board's squares takes
//    to rise from 10 % to 90 % between a black and a white square, measured by
//    cv::estimateChessboardSharpness on the found corners (ChArUco: on the
//    largest complete block of at least 3x3 corners) — above maxEdgeWidth.
//    Sharp photos measure 2–3 px; OpenCV suggests keeping views below about
//    3 px; a Gaussian blur of sigma 2 px gives about 6 px;
//  - too few corners (ChArUco, partly hidden board), or all on one line;
//  - too similar to an accepted view (video and camera input: the corners
//    moved less than minMotion of the image diagonal);
//  - part of a larger grid (chessboard): the checker pattern continues past
//    the corners found, so --size names fewer corners than the board has
//    (cv::findChessboardCorners finds such sub-grids in some views, and a
//    fit on them is wrong: see chessboardContinuation below). calibrate()
//    then stops and names the likely real size.
// A chessboard size of 0x0 means "auto": the first view in which a board is
// found (detectChessboardSize) fixes the size for all views.
// Chessboard corners are refined to sub-pixel accuracy with cv::cornerSubPix
// in a window of a third of the closest corner spacing (a fixed 11x11 window
// straddles neighbouring squares on small boards: RMS 1.2 px instead of 0.2 px
// on a sample view); ChArUco corners are refined by OpenCV's interpolation.
//
// calibrate() fits cv::calibrateCamera to the accepted views, computes each
// view's RMS reprojection error, drops views above outlierFactor x the median
// (and above outlierMinError) and fits again, until none is dropped or
// minViews remain. Nothing here writes files or parses text (see
// CalibrationJob.hpp and CameraFile.hpp).
//
//   te::CalibratorOptions o;            // chessboard 9x6 inner corners, 25 mm squares
//   te::Calibrator cal(o);
//   for (auto& f : files) cal.addView(cv::imread(f), f);
//   te::CalibrationResult r = cal.calibrate();   // te::Error if too few views
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <thirdeye/calib/CoverageReport.hpp>
#include <thirdeye/core/CameraIntrinsics.hpp>
#include <thirdeye/core/EnumNames.hpp>
#include <vector>

namespace te {

enum class PatternType { Chessboard, Charuco };
template <>
struct EnumNames<PatternType> {
    static constexpr const char* kind = "pattern type";
    static constexpr EnumName<PatternType> table[] = {{PatternType::Chessboard, "chessboard"},
                                                      {PatternType::Charuco, "charuco"}};
};

/// The printed calibration pattern.
struct CalibrationPattern {
    PatternType type = PatternType::Chessboard; ///< chessboard or ChArUco board
    /// Chessboard: inner corners (columns x rows; the thesis's 9x6 is a board
    /// of 10x7 squares; 0x0: found from the views). ChArUco: squares
    /// (columns x rows), as in Board.hpp.
    cv::Size size{9, 6};
    double squareSize = 0.025; ///< m, side of one square (sets the units of the poses only)
    double markerSize = 0.02;  ///< m, ChArUco marker side
    std::string dictionary = "DICT_6X6_250"; ///< ChArUco markers

    /// "chessboard 9x6 inner corners, square 25.0 mm".
    std::string describe() const;
    /// Corners of a complete view.
    int cornerCount() const;
};

/// How views are checked and the camera fitted (see the top of this file).
struct CalibratorOptions {
    CalibrationPattern pattern;   ///< what to look for in the views
    double maxEdgeWidth = 4.0;    ///< px; blurrier views are rejected; 0 disables the check
    int minCorners = 8;           ///< ChArUco: fewer corners and the view is rejected
    int minViews = 3;             ///< fewer accepted views is an error
    double outlierFactor = 2.0;   ///< drop views with error > factor x median; 0 disables
    double outlierMinError = 0.5; ///< px; views below this error are never dropped
    /// Fraction of the image diagonal that the corners must move (mean) from
    /// every accepted view; 0 accepts near-duplicates (right for photos,
    /// CalibrationJob uses 0.02 for video and camera frames).
    double minMotion = 0;
    /// CALIB_CB_FAST_CHECK: a quick test skips the slow full chessboard search
    /// in views without a board (7-11 s for a 640x480 frame of noise without
    /// it, 0.1 s with it); off searches every view thoroughly.
    bool fastCheck = true;
    int flags = 0;                ///< cv::CALIB_* flags for cv::calibrateCamera
    cv::Size coverageGrid{12, 9}; ///< cells (columns x rows) of the coverage measure
};

/// What became of one view offered to the Calibrator.
struct ViewReport {
    /// Accepted, or the check that rejected it (see the top of this file).
    enum class Status {
        Accepted,
        Unreadable,
        NotFound,
        Blurred,
        TooFewCorners,
        TooSimilar,
        Outlier,
        LargerGrid
    };
    std::string name;                 ///< as given to addView() (file name, "frame 12")
    Status status = Status::NotFound; ///< accepted or why not
    std::string reason;               ///< why it was rejected (empty when accepted)
    int corners = 0;                  ///< corners found
    double edgeWidth = -1;            ///< px, -1 when not measured
    double error = -1; ///< px RMS reprojection error in the final fit (or the fit that dropped it)
    cv::Size largerGrid; ///< LargerGrid: the inner corners the pattern seems to have
    /// The view is part of the fit.
    bool used() const { return status == Status::Accepted; }
};
template <>
struct EnumNames<ViewReport::Status> {
    static constexpr const char* kind = "view status";
    static constexpr EnumName<ViewReport::Status> table[] = {
        {ViewReport::Status::Accepted, "accepted"},
        {ViewReport::Status::Unreadable, "unreadable"},
        {ViewReport::Status::NotFound, "pattern not found"},
        {ViewReport::Status::Blurred, "blurred"},
        {ViewReport::Status::TooFewCorners, "too few corners"},
        {ViewReport::Status::TooSimilar, "too similar"},
        {ViewReport::Status::Outlier, "outlier"},
        {ViewReport::Status::LargerGrid, "part of a larger grid"}};
};

/// A fitted camera and how it was obtained.
struct CalibrationResult {
    CameraIntrinsics camera;       ///< K, distortion (1xN), imageSize
    double rms = 0;                ///< px, RMS over all corners of the used views
    int flags = 0;                 ///< the cv::CALIB_* flags used
    CalibrationPattern pattern;    ///< the pattern of the views (its size found for "auto")
    std::vector<ViewReport> views; ///< every view offered, in order
    int usedViews = 0;             ///< views in the final fit
    int fits = 0;                  ///< fits run (1 + refits after dropping outliers)
    CoverageReport coverage;       ///< of the used views
    std::string calibrationTime;   ///< local time, ISO 8601
};

/// How many rows/columns of squares the checker pattern continues past the
/// corners found on each side (0: the white margin or anything but the
/// continued pattern is there, or that side is outside the image).
struct GridContinuation {
    ///@{
    /// Rows or columns of squares beyond that side.
    int left = 0, right = 0, top = 0, bottom = 0;
    ///@}
    /// The pattern continues on at least one side.
    bool continues() const { return left + right + top + bottom > 0; }
    /// The inner corners of the whole pattern, for `found` inner corners.
    cv::Size size(cv::Size found) const {
        return {found.width + left + right, found.height + top + bottom};
    }
};

/// Looks past each side of the chessboard corners `corners` (row-major,
/// `size` inner corners, as cv::findChessboardCorners gives them) in the grey
/// image: each ring of squares beyond is predicted from a homography of the
/// nearest corner rows, and counts as the pattern continuing when at least
/// 80 % of its squares are dark or light as the checker's parity says and
/// its dark and light squares differ by at least 30 % of the board's contrast
/// (the outer squares of a distorted photo are sampled partly off the
/// square: 40-50 % is seen on OpenCV's 9x6 samples).
GridContinuation chessboardContinuation(const cv::Mat& grey, cv::Size size,
                                        const std::vector<cv::Point2f>& corners);

/// The inner corners (larger side first) of the chessboard in `grey`, 0x0
/// when none is found: a seed grid from cv::findChessboardCornersSB (any
/// size, CALIB_CB_LARGER), grown with chessboardContinuation, then the
/// largest size near it that cv::findChessboardCorners confirms and that
/// does not continue.
cv::Size detectChessboardSize(const cv::Mat& grey);

/// Collects views, checks each and fits the camera (see the top of this file).
class Calibrator {
public:
    /// Throws te::Error for an impossible pattern (sizes, unknown dictionary).
    explicit Calibrator(CalibratorOptions options);
    ~Calibrator();
    Calibrator(Calibrator&&) noexcept;            ///< moves the views collected
    Calibrator& operator=(Calibrator&&) noexcept; ///< moves the views collected

    /// Looks for the pattern in `image` (8-bit grey, BGR or BGRA). Throws
    /// te::Error when its size differs from the first view's.
    const ViewReport& addView(const cv::Mat& image, const std::string& name);
    /// Records a view that could not be read at all.
    const ViewReport& addUnreadable(const std::string& name, const std::string& reason);

    const std::vector<ViewReport>& views() const; ///< every view offered, in order
    int acceptedViews() const;                    ///< views accepted so far
    cv::Size imageSize() const;                   ///< the first view's size (0x0 before any)
    /// Coverage of the views accepted so far (live advice).
    CoverageReport coverage() const;
    const CalibratorOptions& options() const; ///< as given to the constructor

    /// Fits the camera (see the top of this file). Throws te::Error when the
    /// pattern was never found or fewer than minViews views were accepted,
    /// listing why views were rejected and what to change.
    CalibrationResult calibrate() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace te
