// TrackerOptions: every setting of the tracker (the `tracker` group of the
// configuration), its declaration in the Schema and its reader.
//
//   tracker = { backend = aruco;  calibrationfile = camera.yml;  patternwidth = 0.05;
//               aruco = { dictionary = DICT_6X6_250; cornerrefinement = edges; }
//               filter = { enabled = true; }   video = { enabled = true; } }
//
//   te::Schema s; te::declareTrackerParameters(s);
//   te::TrackerOptions o = te::trackerOptions(pl);  // pl validated against s
//   auto tracker = te::makeTracker(o, te::trackerCamera(o));
//
// Defaults and units are documented per field; docs/tracking.md says what the
// thesis's keys (calibrationfile, patternwidth, threshold, borderwidth) map
// to in each backend.
#pragma once

#include <any>
#include <map>
#include <string>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/core/CameraModel.hpp>
#include <thirdeye/core/EnumNames.hpp>
#include <thirdeye/markers/Board.hpp>
#include <thirdeye/tracking/PoseFilter.hpp>
#include <vector>

namespace te {

/// Corner refinement of the aruco backend: OpenCV's four methods, and
/// ThirdEye's `Edges` (lines fitted to the black border's outer edges at
/// full resolution, intersected; the default).
enum class CornerRefinement { None, Subpix, Contour, AprilTag, Edges };

template <>
struct EnumNames<CornerRefinement> {
    static constexpr const char* kind = "corner refinement";
    static constexpr EnumName<CornerRefinement> table[] = {{CornerRefinement::Edges, "edges"},
                                                           {CornerRefinement::Subpix, "subpix"},
                                                           {CornerRefinement::Contour, "contour"},
                                                           {CornerRefinement::AprilTag, "apriltag"},
                                                           {CornerRefinement::None, "none"}};
};

/// OpenCV ArUco (cv::aruco::DetectorParameters; names in brackets).
struct ArucoOptions {
    /// A te::arucoDictionary name, or "auto" (DictionaryProbe.hpp).
    std::string dictionary = "DICT_6X6_250";
    CornerRefinement cornerRefinement =
        CornerRefinement::Edges;     ///< [cornerRefinementMethod] or ours
    int cornerRefinementWinSize = 5; ///< px, half window of the sub-pixel search
    /// ArUco3 mode [useAruco3Detection]: candidates are searched in an image
    /// downscaled so that the smallest wanted marker (minMarkerSize) is
    /// `minSideLengthCanonical` pixels wide there, with one threshold window;
    /// corners are then refined at full resolution.
    bool fast = true;
    /// px, tau_c: the smallest wanted marker's side in the search image;
    /// capped at that marker's side, so small images are not downscaled at
    /// all (OpenCV's minSideLengthCanonicalImg is set lower: te::aruco3Scale).
    int minSideLengthCanonical = 24;
    /// Smallest marker side to find in fast mode, as a fraction of the larger
    /// image side (0.025: 48 px at 1920x1080, 16 px at 640x480). Sets
    /// the search image's scale to tau_c / that side (te::aruco3Scale).
    double minMarkerSize = 0.025;
    /// [minMarkerLengthRatioOriginalImg] as is (with tau_c uncapped),
    /// overriding minMarkerSize; < 0: derived.
    double minMarkerLengthRatio = -1;
    double adaptiveThreshConstant = 7; ///< grey levels [adaptiveThreshConstant]
    ///@{
    /// Threshold windows, px [adaptiveThreshWinSizeMin/Max/Step]; 0 = auto:
    /// one 7 px window in fast mode (the image is scaled for it), OpenCV's
    /// 3..23 step 10 otherwise.
    int adaptiveThreshWinSizeMin = 0;
    int adaptiveThreshWinSizeMax = 0;
    int adaptiveThreshWinSizeStep = 0;
    ///@}
    double minMarkerPerimeterRate = 0.03; ///< of the larger image side
    /// Of the dictionary's correction capability; -1: 0 for
    /// DICT_APRILTAG_16h5 and _25h9 (too few bits between codes: corrected
    /// reads there are mostly false ids), OpenCV's 0.6 otherwise.
    double errorCorrectionRate = -1;
    /// Markers whose least certain cell (or grid vertex) is nearer the
    /// black/white threshold than this fraction of half the contrast are
    /// dropped (src/tracking/CodeMargin.hpp); 0: none. 0.25: measured by
    /// bench_tracking_margin, true markers >= 0.49, false ids <= 0.15.
    double minDecisionMargin = 0.25;
    /// The margin a read needs instead when its code is too rare to come by
    /// chance: fewer than one in a million random bit patterns lie within
    /// its corrected bits of a code of the dictionary
    /// (src/tracking/CodeMargin.hpp; 6X6 and larger dictionaries at 0-1
    /// corrected bits, 7X7_1000 at 0-3). At most minDecisionMargin.
    /// Blurred markers of 2-3 px per cell read so, below minDecisionMargin.
    double rareCodeMargin = 0.02;
    bool detectInverted = false; ///< also white-on-black markers
    /// ArUco3: the candidates detectMarkers rejects are read again at full
    /// resolution from edge-refined corners (ArucoBackend.cpp says why).
    bool secondLook = true;
    int borderBits = 1; ///< from tracker.borderwidth (see docs/tracking.md)
};

/// Which detector the apriltag backend runs (AprilTagFastDetector.hpp):
/// `Fast`, the aruco backend's ArUco3 candidate search with OpenCV's
/// DICT_APRILTAG_* codes (tag16h5, tag25h9, tag36h11 only), or
/// `AprilTag3`, AprilTag 3's own detector; `Auto`: Fast where the family
/// has it, else AprilTag3.
enum class AprilTagDetector { Auto, Fast, AprilTag3 };

template <>
struct EnumNames<AprilTagDetector> {
    static constexpr const char* kind = "AprilTag detector";
    static constexpr EnumName<AprilTagDetector> table[] = {
        {AprilTagDetector::Auto, "auto"},
        {AprilTagDetector::Fast, "fast"},
        {AprilTagDetector::AprilTag3, "apriltag3"}};
};

/// AprilTag 3 (apriltag_detector_t fields in brackets).
struct AprilTagOptions {
    std::string family = "tag36h11"; ///< tag36h11, tag25h9, tag16h5, tagStandard41h12
    AprilTagDetector detector = AprilTagDetector::Auto; ///< tracker.apriltag.detector
    double quadDecimate = 2.0;      ///< [quad_decimate] quads found at 1/n resolution
    double quadSigma = 0.0;         ///< px [quad_sigma] Gaussian blur before segmentation
    int threads = 1;                ///< [nthreads]
    bool refineEdges = true;        ///< [refine_edges] snap edges to strong gradients
    double decodeSharpening = 0.25; ///< [decode_sharpening]
    /// Bit errors corrected (apriltag_detector_add_family_bits); -1: per
    /// family, 0 for tag16h5 and tag25h9 (minimum Hamming distances 5 and 9
    /// leave too little room: corrected decodes there are mostly false ids),
    /// 1 otherwise.
    int maxHamming = -1;
    /// Detections with a lower decision margin (grey levels) are dropped;
    /// -1: per family (aprilTagMinDecisionMargin), 0: none.
    double minDecisionMargin = -1;
};

/// Pose estimation (tracker.pose.*).
struct PoseOptions {
    /// The two IPPE solutions count as ambiguous when
    /// error(best) / error(second) >= this ratio (0..1); then the one closer
    /// to the previous frame's pose of the same id is chosen.
    double ambiguityRatio = 0.4;
};

/// Video fast path: search only near the markers of the previous frame
/// (regions extended along their last motion; in ArUco3 mode, scaled from
/// their sizes) and near markers lost in the last fullSearchInterval frames;
/// search the whole frame every fullSearchInterval frames (new markers), and
/// at once when a marker of the previous frame is not found near where it was.
struct VideoOptions {
    bool enabled = false;        ///< off: every frame is searched whole
    int fullSearchInterval = 10; ///< frames: search the whole frame at least this often
    double roiMargin = 0.4;      ///< ROI = marker's bounding box grown by this fraction of its side
    /// The ArUco3 minimum marker length inside an ROI is this fraction of
    /// the smallest marker side seen there in the previous frame.
    double minSizeFraction = 0.7;
};

/// Every tracker setting (the `tracker` group); defaults are the schema's.
struct TrackerOptions {
    /// A te::detectorBackends() name: "aruco", "apriltag", or a registered one.
    std::string backend = "aruco";
    std::string calibrationFile; ///< empty: generic camera from `fov`, with a warning
    double fov = 60.0;           ///< deg, horizontal, for the generic camera
    double nearPlane = 0.01;     ///< projection near plane, patternwidth units
    double farPlane = 100.0;     ///< projection far plane
    double patternWidth = 0.05;  ///< side of a marker's black square, sets the pose units
    int threshold = -1;          ///< thesis key; neither backend uses a fixed threshold
    double borderWidth = 0.125;  ///< thesis key: black border / marker side
    std::vector<int> ids;        ///< report only these ids (empty: all)
    ArucoOptions aruco;          ///< tracker.aruco.*
    AprilTagOptions apriltag;    ///< tracker.apriltag.*
    PoseOptions pose;            ///< tracker.pose.*
    PoseFilterOptions filter;    ///< tracker.filter.*
    VideoOptions video;          ///< tracker.video.*
    BoardDefinition board;       ///< tracker.board.*
    /// The options of backends without a member above, by backend name;
    /// reach them through backendOptions<T>(options, name).
    std::map<std::string, std::any> backendExtras;
};

/// The options struct T of the registered backend `name` (DetectorRegistry.hpp):
/// created with T's defaults on first use, then the one its describe() fills.
template <class T>
T& backendOptions(TrackerOptions& options, const std::string& name) {
    std::any& slot = options.backendExtras[name];
    if (!slot.has_value())
        slot = T{};
    return std::any_cast<T&>(slot);
}
/// The same, read-only: T's defaults when describe() never ran for `name`.
template <class T>
T backendOptions(const TrackerOptions& options, const std::string& name) {
    const auto it = options.backendExtras.find(name);
    return it == options.backendExtras.end() ? T{} : std::any_cast<const T&>(it->second);
}

class Binder;
/// Declares or reads the whole `tracker` group (and tracker.board, see
/// Board.hpp); when reading, also checks settings that cannot work together.
void describe(Binder& b, TrackerOptions& options);
/// Declares the whole `tracker` group (and tracker.board, see Board.hpp).
void declareTrackerParameters(Schema& schema);
/// Reads the tracker's options from validated parameters; throws te::Error
/// for settings that cannot work together (naming the keys).
TrackerOptions trackerOptions(const ParameterList& pl);

/// The camera from tracker.calibrationfile, or — when it is empty — a
/// generic one from tracker.fov, with a te::logWarning saying so.
CameraModel trackerCamera(const TrackerOptions& options);

/// Every AprilTag family name the apriltag backend accepts.
const std::vector<std::string>& aprilTagFamilyNames();
/// The smallest decision margin the apriltag backend keeps for `options`
/// (minDecisionMargin, or the family's default when it is -1).
double aprilTagMinDecisionMargin(const AprilTagOptions& options);
/// The smallest decision margin the aruco backend keeps of a read of
/// options.dictionary with `hamming` bits corrected: minDecisionMargin, or
/// rareCodeMargin where so few bits were corrected that the code is too
/// rare to come by chance.
double arucoRequiredMargin(const ArucoOptions& options, int hamming);

} // namespace te
