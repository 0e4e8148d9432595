// Tracker: finds fiducial markers in a frame and estimates their 6-DoF poses
// (thesis §5.1.3, ARTPTracker's successor). One interface, detector
// backends chosen by tracker.backend (OpenCV ArUco, AprilTag 3, or one of
// your own: DetectorRegistry.hpp, MarkerDetector.hpp); poses by
// IPPE with both solutions kept and disambiguated over time; an optional
// board pose; an optional pose filter and video fast path.
//
// Ownership: the tracker owns its result and reuses its buffers from frame
// to frame; what findMarkers()/track() return stays valid until the next
// call. Frames are only read, never kept. Not thread-safe: one tracker per
// thread. Frames of any PixelFormat are accepted (YUV: the Y plane is used
// as is); an empty frame gives an empty result.
//
//   te::TrackerOptions o = te::trackerOptions(pl);
//   std::unique_ptr<te::Tracker> tracker = te::makeTracker(o, te::trackerCamera(o));
//   for (const te::MarkerInfo& m : tracker->findMarkers(frame)) { ... m.modelMatrix ... }
//   if (tracker->lastBoardPose().found) { ... }
//   glm::mat4 P = tracker->projectionMatrix();   // matches modelMatrix
#pragma once

#include <glm/mat4x4.hpp>
#include <memory>
#include <string>
#include <thirdeye/core/CameraModel.hpp>
#include <thirdeye/input/Frame.hpp>
#include <thirdeye/tracking/MarkerDetector.hpp>
#include <thirdeye/tracking/MarkerInfo.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>
#include <vector>

namespace te {

/// Finds markers and their poses frame by frame (see the top of this file).
class Tracker {
public:
    virtual ~Tracker() = default;

    /// Markers found in `frame` (the thesis's findMarkers); valid until the next call.
    const std::vector<MarkerInfo>& findMarkers(const Frame& frame) { return track(frame).markers; }
    /// Everything found in `frame`: markers, board pose, timings.
    virtual const TrackingResult& track(const Frame& frame) = 0;
    /// The result of the last track()/findMarkers() call.
    virtual const TrackingResult& lastResult() const = 0;
    /// lastResult().board: the board pose of the last frame.
    const BoardPose& lastBoardPose() const { return lastResult().board; }

    /// The camera as used for the last frame (scaled to its size).
    virtual const CameraModel& camera() const = 0;
    /// The marker set ids are reported in (MarkerDetector::markerSet():
    /// "DICT_6X6_250", "tag36h11"); with tracker.aruco.dictionary = auto,
    /// "auto" until a dictionary is chosen, then the chosen one.
    virtual std::string markerSet() const { return {}; }
    /// camera().projectionMatrix(tracker.near, tracker.far).
    virtual glm::mat4 projectionMatrix() const = 0;
    /// Forgets all temporal state (previous poses, filters, fast-path ROIs),
    /// e.g. when the source jumps to another sequence.
    virtual void reset() = 0;
};

/// The tracker for `options` (backend, board, filter, fast path) with
/// `camera`; throws te::Error for options that cannot work (unknown
/// dictionary or family, a board that does not fit the dictionary, ...).
std::unique_ptr<Tracker> makeTracker(const TrackerOptions& options, CameraModel camera);
/// The same around a detector of your own (options.backend is not used):
/// poses, boards, the filter and the fast path as for the built-in ones.
std::unique_ptr<Tracker> makeTracker(const TrackerOptions& options, CameraModel camera,
                                     std::unique_ptr<MarkerDetector> detector);

} // namespace te
