// MarkerTracker: the Tracker implementation — grey view of the frame, a
// MarkerDetector backend (full frame, or near the previous markers on the
// video fast path), IPPE poses with temporal disambiguation, the optional
// pose filter and the board pose. Private to src/tracking; users get it
// from makeTracker().
#pragma once

#include <memory>
#include <opencv2/aruco.hpp>
#include <opencv2/aruco/charuco.hpp>
#include <thirdeye/input/Frame.hpp>
#include <thirdeye/tracking/MarkerDetector.hpp>
#include <thirdeye/tracking/PoseFilter.hpp>
#include <thirdeye/tracking/Tracker.hpp>
#include <vector>

namespace te {

class MarkerTracker final : public Tracker {
public:
    MarkerTracker(const TrackerOptions& options, CameraModel camera,
                  std::unique_ptr<MarkerDetector> detector);

    const TrackingResult& track(const Frame& frame) override;
    const TrackingResult& lastResult() const override { return m_result; }
    const CameraModel& camera() const override { return m_camera; }
    glm::mat4 projectionMatrix() const override;
    std::string markerSet() const override { return m_detector->markerSet(); }
    void reset() override;

private:
    // What the tracker remembers about one id between frames.
    struct Track {
        int id = -1;
        std::int64_t lastSeen = -1000000; // tracker frame counter
        cv::Vec3d rvec, tvec;             // last chosen, unfiltered pose
        std::array<cv::Point2f, 4> corners{};
        OneEuroPoseFilter filter;
        // The sighting before the last: the fast path extrapolates the
        // motion from it (VideoSearch.cpp).
        std::int64_t prevSeen = -1000000;
        std::array<cv::Point2f, 4> prevCorners{};
        void seen(const std::array<cv::Point2f, 4>& c, std::int64_t frame) {
            prevSeen = lastSeen;
            prevCorners = corners;
            corners = c;
            lastSeen = frame;
        }
    };
    struct Roi {
        cv::Rect rect;
        double minSide = 0;
    };

    const cv::Mat& grayOf(const Frame& frame, cv::Size size);
    void updateCamera(cv::Size size);
    // Fills m_detections; returns whether the whole frame was searched.
    bool detect(const cv::Mat& gray, bool fullSearch);
    // Corners, centre, both IPPE solutions, ambiguity; false when no pose.
    bool solveMarker(const Detection& d, MarkerInfo& out);
    // Chooses the solution (board or previous pose as reference), filters,
    // fills the model matrix and updates the id's track.
    void finishMarker(MarkerInfo& m, double time);
    void estimateBoard(const cv::Mat& gray, double timestamp);
    Track& trackFor(int id);
    bool reported(int id) const;
    // Two pose hypotheses from solvePnPGeneric, sorted by error, for the
    // points in m_obj/m_img; returns how many.
    int solvePlanar(int flags, std::array<PoseSolution, 2>& out);
    bool isAmbiguous(const std::array<PoseSolution, 2>& s, int count) const;
    // Index of the solution to use: the best fit, or when ambiguous the one
    // whose rotation is nearest `reference` (if any).
    int choose(const std::array<PoseSolution, 2>& s, int count, bool ambiguous,
               const cv::Vec3d* reference) const;

    TrackerOptions m_options;
    CameraModel m_baseCamera; // as given
    CameraModel m_camera;     // scaled to the current frame size
    cv::Mat m_K, m_D;         // m_camera's, as Mats for OpenCV calls
    std::unique_ptr<MarkerDetector> m_detector;

    cv::Ptr<cv::aruco::Board> m_board;          // null without a board
    cv::Ptr<cv::aruco::CharucoBoard> m_charuco; // also set for a ChArUco board
    cv::Matx44d m_boardFromCv;                  // OpenCV board coordinates -> ours (Board.hpp)
    std::vector<char> m_isBoardId;              // by id
    bool m_boardSeenBefore = false;
    std::int64_t m_boardLastSeen = -1000000;
    cv::Vec3d m_boardRvec, m_boardTvec; // last unfiltered board pose
    OneEuroPoseFilter m_boardFilter;

    TrackingResult m_result;
    std::vector<Detection> m_detections;
    std::vector<Track> m_tracks;
    std::vector<Roi> m_rois;
    std::vector<cv::Point2f> m_points; // the fast path's region corners
    std::int64_t m_frameCount = 0;
    int m_sinceFull = 0;
    bool m_forceFull = true;

    // Buffers reused from frame to frame.
    cv::Mat m_grayBuffer, m_grayView;
    Frame m_grayFrame; // the WASM SIMD build's colour-to-grey conversion
    std::vector<cv::Point3f> m_obj;
    std::vector<cv::Point2f> m_img, m_projected;
    std::vector<cv::Mat> m_rvecs, m_tvecs;
    std::vector<std::vector<cv::Point2f>> m_boardCorners;
    std::vector<int> m_boardIds;
    cv::Mat m_boardObj, m_boardImg, m_charucoCorners, m_charucoIds;
};

} // namespace te
