// MarkerInfo, BoardPose, TrackingResult: what the tracker reports for one
// frame (thesis Program 9's MarkerInfo — id, model matrix, centre — plus the
// image corners, the raw OpenCV pose, its quality and both IPPE solutions).
//
// Conventions (also in docs/tracking.md):
// - Image: OpenCV pixel coordinates, x right, y down, the centre of the
//   top-left pixel at (0, 0); corners as found in the (distorted) frame.
// - Marker coordinates: origin at the marker centre, the marker in z = 0,
//   x right, y up, z out of the marker towards the viewer, in units of
//   tracker.patternwidth (the side of the black square; metres by convention).
//   corners[0..3] are the images of (-s/2, s/2), (s/2, s/2), (s/2, -s/2),
//   (-s/2, -s/2): top-left, top-right, bottom-right, bottom-left of the marker
//   as printed, for every backend.
// - rvec/tvec: OpenCV convention, marker → OpenCV camera (x right, y down,
//   z forward): X_cam = R(rvec) X_marker + tvec.
// - modelMatrix: marker → OpenGL camera (x right, y up, looking down -z), i.e.
//   diag(1, -1, -1, 1) * [R | t]. With CameraModel::projectionMatrix() it puts
//   the marker square on the undistorted corners (same pixel convention).
//
//   for (const te::MarkerInfo& m : tracker.findMarkers(frame))
//       if (m.id == 23) drawModel(projection * m.modelMatrix);
#pragma once

#include <array>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <opencv2/core.hpp>
#include <vector>

namespace te {

/// One pose hypothesis: marker (or board) → OpenCV camera.
struct PoseSolution {
    cv::Vec3d rvec{0, 0, 0};      ///< Rodrigues rotation vector
    cv::Vec3d tvec{0, 0, 0};      ///< translation, units of the marker side (patternwidth)
    double reprojectionError = 0; ///< RMS over the corners, pixels (distorted image)
};

/// One marker found in a frame: its id, corners, both pose hypotheses and
/// the one chosen (see the top of this file for the conventions).
struct MarkerInfo {
    int id = -1; ///< the id in the tracker's marker set (Tracker::markerSet())
    std::array<cv::Point2f, 4> corners{}; ///< sub-pixel image corners, order above
    cv::Point2f center;                   ///< intersection of the diagonals, pixels
    glm::mat4 modelMatrix{1.0f};          ///< marker → OpenGL camera
    ///@{
    /// The chosen pose (marker → OpenCV camera: Rodrigues vector, translation).
    cv::Vec3d rvec{0, 0, 0}, tvec{0, 0, 0};
    ///@}
    double reprojectionError = 0; ///< RMS px of the chosen (unfiltered) pose
    /// The two IPPE solutions had close reprojection errors (ratio above
    /// tracker.pose.ambiguityratio): the pose may be the mirrored one. The
    /// tracker then picks the solution closest to this id's previous pose.
    bool ambiguous = false;
    /// Both IPPE solutions, sorted by reprojection error (solutions[0] is the
    /// better fit); solutionCount is 2 except in degenerate cases.
    std::array<PoseSolution, 2> solutions{};
    int solutionCount = 0; ///< valid entries of `solutions` (0..2)
    int chosen = 0;        ///< which solution rvec/tvec came from (before filtering)
    int hamming = -1;      ///< bits the backend corrected when decoding (-1: not reported)
    /// How surely the code read, higher is surer (-1: not reported). AprilTag 3
    /// (apriltag, detector apriltag3): its decision margin, grey levels; aruco
    /// and the apriltag backend's fast detector: the least certain
    /// cell's distance from the black/white threshold over half the
    /// contrast, 0..1 (tracker.aruco.mindecisionmargin, docs/tracking.md).
    float decisionMargin = -1;
    bool filtered = false; ///< rvec/tvec/modelMatrix went through the pose filter
};

/// The pose of the configured board (tracker.board), from every visible
/// marker of it. Board coordinates as in markers/Board.hpp but with the
/// origin moved to the centre of the printed pattern (x right, y up, z out).
struct BoardPose {
    bool found = false;  ///< the board's pose was estimated this frame (the rest is valid)
    int markersUsed = 0; ///< board markers seen this frame
    int pointsUsed = 0;  ///< 2D-3D correspondences in the fit (ChArUco: chessboard corners)
    bool fromCharucoCorners = false; ///< ChArUco corners were used (else marker corners)
    ///@{
    /// Board → OpenCV camera (Rodrigues vector, translation in patternwidth units).
    cv::Vec3d rvec{0, 0, 0}, tvec{0, 0, 0};
    ///@}
    glm::mat4 modelMatrix{1.0f};  ///< board → OpenGL camera
    double reprojectionError = 0; ///< RMS px over the points used
    bool filtered = false;        ///< the pose went through the pose filter
};

/// Everything found in one frame; the tracker owns it and reuses its buffers.
struct TrackingResult {
    std::int64_t frameIndex = 0;     ///< Frame::index of the frame tracked
    std::vector<MarkerInfo> markers; ///< markers with a pose (tracker.ids only, if set)
    BoardPose board;                 ///< the board's pose (found = false without tracker.board)
    bool fullSearch = true; ///< false when the video fast path searched only near previous markers
    double detectMs = 0;    ///< detection (candidates, decoding, corner refinement)
    double poseMs = 0;      ///< pose, disambiguation, filter, board
};

} // namespace te
