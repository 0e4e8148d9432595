// MarkerDetector: the backend interface behind the tracker — finds marker
// ids and their four image corners in a grey image, nothing else (poses,
// time, filters and boards are the tracker's business, so a new backend
// gets all of them for free). ThirdEye's backends (aruco, apriltag) and your
// own implement it; docs/writing-a-tracker.md walks through one.
//
//   class MyDetector : public te::MarkerDetector {
//       void detect(const cv::Mat& gray, double, cv::Point2f offset,
//                   std::vector<te::Detection>& out) override { ... out.push_back(d); }
//       int idCount() const override { return 250; }
//       std::string markerSet() const override { return "DICT_6X6_250"; }
//   };
//   auto tracker = te::makeTracker(options, camera, std::make_unique<MyDetector>());
//
// A detector is used by one tracker on one thread; it may keep buffers from
// frame to frame.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace te {

struct BoardDefinition;

/// One marker a MarkerDetector found: id and image corners.
struct Detection {
    int id = -1; ///< id in the detector's marker set (0 .. idCount() - 1)
    /// Top-left, top-right, bottom-right, bottom-left of the marker as
    /// printed, OpenCV pixel convention (centre of the top-left pixel at 0, 0).
    std::array<cv::Point2f, 4> corners{};
    /// Bits corrected when decoding; -1 when the backend does not say.
    int hamming = -1;
    /// How surely the code read, higher is surer (MarkerInfo::decisionMargin:
    /// AprilTag 3 in grey levels, the aruco search 0..1); -1 when none.
    float decisionMargin = -1;
};

/// The backend interface (see the top of this file).
class MarkerDetector {
public:
    virtual ~MarkerDetector() = default;
    /// Appends the markers found in `gray` (CV_8UC1, possibly a view into a
    /// larger image) to `out`, with `offset` added to every corner so that
    /// corners are in the coordinates of the full frame. `minSidePx` > 0 says
    /// that markers with sides shorter than that need not be found (the video
    /// fast path's hint; a backend may use it to work at lower resolution).
    virtual void detect(const cv::Mat& gray, double minSidePx, cv::Point2f offset,
                        std::vector<Detection>& out) = 0;
    /// Number of ids the backend can report (dictionary / family size).
    virtual int idCount() const = 0;
    /// The name of the marker set it reports ids of, for messages
    /// ("DICT_6X6_250", "tag36h11").
    virtual std::string markerSet() const = 0;
    /// The camera of the frames that follow (intrinsics and distortion at
    /// their size), for backends whose refinement uses it.
    virtual void setCamera(const cv::Matx33d& /*K*/, const cv::Mat& /*distortion*/) {}
    /// Throws te::Error, naming the keys, when `board` (tracker.board) cannot
    /// be made of the markers this detector reports. The default accepts no
    /// board: a board needs ids of a known OpenCV dictionary.
    virtual void checkBoard(const BoardDefinition& board) const;
};

} // namespace te
