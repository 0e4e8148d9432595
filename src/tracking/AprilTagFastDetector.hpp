// AprilTagFastDetector: the apriltag backend's fast route. AprilTag families
// that OpenCV 4.6's aruco module has (tag16h5, tag25h9, tag36h11 as
// DICT_APRILTAG_*) are found by the aruco backend's ArUco3 candidate search
// (ArucoBackend: downscaled search, second look, edge refinement) and
// reported with AprilTag's ids and the tracker's corner order — the same as
// AprilTagBackend reports for the same tag (tested in ConventionTest).
// tracker.apriltag.detector picks it (fast, or auto where the family has a
// dictionary) or AprilTag 3 itself (apriltag3).
//
//   te::TrackerOptions o;  o.backend = "apriltag";     // detector = auto
//   if (te::resolveAprilTagDetector(o.apriltag) == te::AprilTagDetector::Fast)
//       auto det = te::makeAprilTagFastDetector(o);   // ~6x faster than AprilTag 3
#pragma once

#include <memory>
#include <string>
#include <thirdeye/tracking/MarkerDetector.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>

namespace te {

/// The OpenCV dictionary of AprilTag family `family` ("DICT_APRILTAG_36h11"),
/// empty when OpenCV 4.6 has none.
std::string aprilTagFastDictionary(const std::string& family);

/// The detector `options` select: `Auto` resolved (Fast where the family has
/// an OpenCV dictionary, else AprilTag3). Throws te::Error naming
/// tracker.apriltag.detector for Fast with a family OpenCV does not have.
AprilTagDetector resolveAprilTagDetector(const AprilTagOptions& options);

/// The fast route for validated options (family with an OpenCV dictionary).
std::unique_ptr<MarkerDetector> makeAprilTagFastDetector(const TrackerOptions& options);

/// The aruco options the fast route runs with: tracker.aruco.*'s search and
/// refinement settings, the family's dictionary, one border bit and the
/// error correction of tracker.apriltag.maxhamming.
ArucoOptions aprilTagFastArucoOptions(const TrackerOptions& options);

} // namespace te
