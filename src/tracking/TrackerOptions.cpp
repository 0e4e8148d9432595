#include <cmath>
#include <sstream>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/markers/Dictionary.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>

namespace te {

const char* toString(TrackerBackend b) {
    return b == TrackerBackend::AprilTag ? "apriltag" : "aruco";
}

const char* toString(CornerRefinement m) {
    switch (m) {
    case CornerRefinement::None:
        return "none";
    case CornerRefinement::Subpix:
        return "subpix";
    case CornerRefinement::Contour:
        return "contour";
    case CornerRefinement::AprilTag:
        return "apriltag";
    case CornerRefinement::Edges:
        return "edges";
    }
    return "none";
}

void declareTrackerParameters(Schema& s) {
    const TrackerOptions d;
    s.group("tracker", "Marker tracker: detector backend, camera model, pose, board, filter and "
                       "video fast path (docs/tracking.md)");
    s.add("tracker.backend", "aruco", "Detector: OpenCV ArUco or AprilTag 3")
        .oneOf({"aruco", "apriltag"});
    s.add("tracker.calibrationfile", "",
          "OpenCV calibration file (XML/YAML: camera_matrix, distortion_coefficients, "
          "image_width, image_height); empty: a generic camera from tracker.fov, with a warning");
    s.add("tracker.fov", d.fov,
          "Horizontal field of view of the generic camera (no calibration file)")
        .range(1, 179)
        .unit("deg");
    s.add("tracker.near", d.nearPlane, "Near plane of the projection matrix")
        .range(1e-6, 1e9)
        .unit("patternwidth units");
    s.add("tracker.far", d.farPlane, "Far plane of the projection matrix")
        .range(1e-6, 1e9)
        .unit("patternwidth units");
    s.add("tracker.patternwidth", d.patternWidth,
          "Side of a marker's black square; poses come out in its unit (metres by convention)")
        .range(1e-9, 1e9)
        .unit("m");
    s.add("tracker.threshold", d.threshold,
          "Thesis key (ARToolKitPlus's fixed threshold); accepted, unused: both backends threshold "
          "adaptively (see tracker.aruco.adaptivethreshconstant)")
        .range(-1, 255);
    s.add("tracker.borderwidth", d.borderWidth,
          "Thesis key: black border width / marker side; aruco: sets markerBorderBits "
          "(0.125 = 1 bit for every dictionary); apriltag: must match the family, unused")
        .range(0.01, 0.45);
    s.addList("tracker.ids", ValueType::Int, {}, "Report only these marker ids (empty: all)");

    s.group("tracker.aruco", "OpenCV ArUco backend (cv::aruco::DetectorParameters)");
    s.add("tracker.aruco.dictionary", d.aruco.dictionary, "Marker dictionary")
        .oneOf(arucoDictionaryNames());
    s.add("tracker.aruco.cornerrefinement", toString(d.aruco.cornerRefinement),
          "Corner refinement: edges (ThirdEye: border edge lines at full resolution), subpix "
          "(cornerSubPix), contour, apriltag (OpenCV's; with fast = true only edges and subpix), "
          "none")
        .oneOf({"edges", "subpix", "contour", "apriltag", "none"});
    s.add("tracker.aruco.cornerrefinementwinsize", d.aruco.cornerRefinementWinSize,
          "Half window of the corner refinement")
        .range(1, 50)
        .unit("px");
    s.add("tracker.aruco.fast", d.aruco.fast,
          "ArUco3 mode: search candidates in a downscaled image, refine at full resolution");
    s.add("tracker.aruco.minsidelengthcanonical", d.aruco.minSideLengthCanonical,
          "ArUco3: side of the smallest marker in the downscaled search image (tau_c), at most "
          "the smallest wanted marker's side")
        .range(8, 256)
        .unit("px");
    s.add("tracker.aruco.minmarkersize", d.aruco.minMarkerSize,
          "ArUco3: smallest marker side to find / larger image side; sets the downscaling "
          "(0.025: 48 px at 1920x1080, 16 px at 640x480)")
        .range(0, 1);
    s.add("tracker.aruco.minmarkerlengthratio", d.aruco.minMarkerLengthRatio,
          "ArUco3: OpenCV's minMarkerLengthRatioOriginalImg (tau_i) as is, overriding "
          "minmarkersize; -1: derived from minmarkersize")
        .range(-1, 1);
    s.add("tracker.aruco.adaptivethreshconstant", d.aruco.adaptiveThreshConstant,
          "Constant subtracted from the local mean when binarising")
        .range(0, 255)
        .unit("grey levels");
    s.add("tracker.aruco.adaptivethreshwinsizemin", d.aruco.adaptiveThreshWinSizeMin,
          "Smallest adaptive threshold window; 0 = auto (fast: one 7 px window; else 3)")
        .range(0, 255)
        .unit("px");
    s.add("tracker.aruco.adaptivethreshwinsizemax", d.aruco.adaptiveThreshWinSizeMax,
          "Largest adaptive threshold window; 0 = auto (fast: 7; else 23)")
        .range(0, 255)
        .unit("px");
    s.add("tracker.aruco.adaptivethreshwinsizestep", d.aruco.adaptiveThreshWinSizeStep,
          "Step between threshold windows (one binarisation per window); 0 = auto (10)")
        .range(0, 255)
        .unit("px");
    s.add("tracker.aruco.minmarkerperimeterrate", d.aruco.minMarkerPerimeterRate,
          "Smallest marker perimeter / larger image side")
        .range(0, 4);
    s.add("tracker.aruco.errorcorrectionrate", d.aruco.errorCorrectionRate,
          "Share of the dictionary's error-correction capability used")
        .range(0, 1);
    s.add("tracker.aruco.detectinverted", d.aruco.detectInverted,
          "Also find inverted (white on black) markers");

    s.group("tracker.apriltag", "AprilTag 3 backend (apriltag_detector_t)");
    s.add("tracker.apriltag.family", d.apriltag.family, "Tag family")
        .oneOf({"tag36h11", "tag25h9", "tag16h5", "tagStandard41h12"});
    s.add("tracker.apriltag.quaddecimate", d.apriltag.quadDecimate,
          "Find quads at 1/n resolution (faster, slightly less accurate); decoding stays at full "
          "resolution")
        .range(1, 8);
    s.add("tracker.apriltag.quadsigma", d.apriltag.quadSigma,
          "Gaussian blur before segmentation; noisy images like 0.8")
        .range(0, 10)
        .unit("px");
    s.add("tracker.apriltag.threads", d.apriltag.threads, "Worker threads").range(1, 64);
    s.add("tracker.apriltag.refineedges", d.apriltag.refineEdges,
          "Snap quad edges to strong image gradients (recommended with decimation)");
    s.add("tracker.apriltag.decodesharpening", d.apriltag.decodeSharpening,
          "Sharpening of the decoded image; helps small tags")
        .range(0, 10);
    s.add("tracker.apriltag.maxhamming", d.apriltag.maxHamming,
          "Bit errors corrected when decoding (more finds damaged tags, and more false ids)")
        .range(0, 3);

    s.group("tracker.pose", "Pose estimation (IPPE, both solutions)");
    s.add("tracker.pose.ambiguityratio", d.pose.ambiguityRatio,
          "Ambiguous when error(best)/error(second) >= this; then the solution nearest the "
          "previous frame's pose is kept")
        .range(0, 1);

    s.group("tracker.filter", "One-Euro pose filter (video); off by default");
    s.add("tracker.filter.enabled", d.filter.enabled, "Smooth poses over time");
    s.add("tracker.filter.translationmincutoff", d.filter.translationMinCutoff,
          "Translation cut-off at rest (lower: smoother, more lag)")
        .range(1e-4, 1000)
        .unit("Hz");
    s.add("tracker.filter.translationbeta", d.filter.translationBeta,
          "Rise of the translation cut-off with speed")
        .range(0, 1e6)
        .unit("Hz per patternwidth unit/s");
    s.add("tracker.filter.rotationmincutoff", d.filter.rotationMinCutoff,
          "Rotation cut-off at rest")
        .range(1e-4, 1000)
        .unit("Hz");
    s.add("tracker.filter.rotationbeta", d.filter.rotationBeta,
          "Rise of the rotation cut-off with speed")
        .range(0, 1e6)
        .unit("Hz per rad/s");
    s.add("tracker.filter.derivativecutoff", d.filter.derivativeCutoff,
          "Cut-off of the speed estimate")
        .range(1e-4, 1000)
        .unit("Hz");
    s.add("tracker.filter.rate", d.filter.rate, "Frame rate assumed when timestamps do not advance")
        .range(0.1, 10000)
        .unit("Hz");
    s.add("tracker.filter.resetafter", d.filter.resetAfter,
          "A marker unseen for more frames than this restarts its filter")
        .range(0, 1000000)
        .unit("frames");

    s.group("tracker.video", "Video fast path: search near the previous frame's markers");
    s.add("tracker.video.enabled", d.video.enabled,
          "Search only near the previous markers, with a full-frame search every "
          "fullsearchinterval frames");
    s.add("tracker.video.fullsearchinterval", d.video.fullSearchInterval,
          "Search the whole frame at least every N frames (finds new markers)")
        .range(1, 100000)
        .unit("frames");
    s.add("tracker.video.roimargin", d.video.roiMargin,
          "Search region: the marker's bounding box grown by this fraction of its side")
        .range(0, 10);
    s.add("tracker.video.minsizefraction", d.video.minSizeFraction,
          "Smallest marker searched in a region / the smallest marker seen there last frame")
        .range(0, 1);

    declareBoardParameters(s, "tracker.board");
}

namespace {

CornerRefinement refinementFromString(const std::string& s) {
    if (s == "none")
        return CornerRefinement::None;
    if (s == "subpix")
        return CornerRefinement::Subpix;
    if (s == "edges")
        return CornerRefinement::Edges;
    if (s == "contour")
        return CornerRefinement::Contour;
    if (s == "apriltag")
        return CornerRefinement::AprilTag;
    throw Error("tracker.aruco.cornerrefinement: unknown method '" + s +
                "'; valid: edges, subpix, contour, apriltag, none");
}

// Data bits along one side of a dictionary's markers (4 for DICT_4X4_50, ...).
int markerBits(const std::string& dictionary) {
    try {
        return arucoDictionary(dictionary)->markerSize;
    } catch (const Error& e) {
        throw Error(std::string("tracker.aruco.dictionary: ") + e.what());
    }
}

} // namespace

TrackerOptions trackerOptions(const ParameterList& pl) {
    TrackerOptions o;
    const std::string backend = pl.get<std::string>("tracker.backend");
    if (backend == "aruco")
        o.backend = TrackerBackend::Aruco;
    else if (backend == "apriltag")
        o.backend = TrackerBackend::AprilTag;
    else
        throw Error("tracker.backend: unknown backend '" + backend + "'; valid: aruco, apriltag");
    o.calibrationFile = pl.get<std::string>("tracker.calibrationfile");
    o.fov = pl.get<double>("tracker.fov");
    o.nearPlane = pl.get<double>("tracker.near");
    o.farPlane = pl.get<double>("tracker.far");
    if (!(o.farPlane > o.nearPlane))
        throw Error("tracker.far (" + std::to_string(o.farPlane) +
                    ") must be greater than tracker.near (" + std::to_string(o.nearPlane) + ")");
    o.patternWidth = pl.get<double>("tracker.patternwidth");
    o.threshold = pl.get<int>("tracker.threshold");
    o.borderWidth = pl.get<double>("tracker.borderwidth");
    o.ids = pl.get<std::vector<int>>("tracker.ids");

    ArucoOptions& a = o.aruco;
    a.dictionary = pl.get<std::string>("tracker.aruco.dictionary");
    a.cornerRefinement =
        refinementFromString(pl.get<std::string>("tracker.aruco.cornerrefinement"));
    a.cornerRefinementWinSize = pl.get<int>("tracker.aruco.cornerrefinementwinsize");
    a.fast = pl.get<bool>("tracker.aruco.fast");
    a.minSideLengthCanonical = pl.get<int>("tracker.aruco.minsidelengthcanonical");
    a.minMarkerSize = pl.get<double>("tracker.aruco.minmarkersize");
    a.minMarkerLengthRatio = pl.get<double>("tracker.aruco.minmarkerlengthratio");
    a.adaptiveThreshConstant = pl.get<double>("tracker.aruco.adaptivethreshconstant");
    a.adaptiveThreshWinSizeMin = pl.get<int>("tracker.aruco.adaptivethreshwinsizemin");
    a.adaptiveThreshWinSizeMax = pl.get<int>("tracker.aruco.adaptivethreshwinsizemax");
    a.adaptiveThreshWinSizeStep = pl.get<int>("tracker.aruco.adaptivethreshwinsizestep");
    if (a.adaptiveThreshWinSizeMin > 0 && a.adaptiveThreshWinSizeMax > 0 &&
        a.adaptiveThreshWinSizeMax < a.adaptiveThreshWinSizeMin)
        throw Error("tracker.aruco.adaptivethreshwinsizemax (" +
                    std::to_string(a.adaptiveThreshWinSizeMax) +
                    ") must be >= tracker.aruco.adaptivethreshwinsizemin (" +
                    std::to_string(a.adaptiveThreshWinSizeMin) + ")");
    a.minMarkerPerimeterRate = pl.get<double>("tracker.aruco.minmarkerperimeterrate");
    a.errorCorrectionRate = pl.get<double>("tracker.aruco.errorcorrectionrate");
    a.detectInverted = pl.get<bool>("tracker.aruco.detectinverted");
    // borderwidth = b / (n + 2b) for b border bits around n data bits.
    {
        const int n = markerBits(a.dictionary);
        const double bw = o.borderWidth;
        a.borderBits = std::max(1, static_cast<int>(std::lround(bw * n / (1.0 - 2.0 * bw))));
    }

    AprilTagOptions& t = o.apriltag;
    t.family = pl.get<std::string>("tracker.apriltag.family");
    t.quadDecimate = pl.get<double>("tracker.apriltag.quaddecimate");
    t.quadSigma = pl.get<double>("tracker.apriltag.quadsigma");
    t.threads = pl.get<int>("tracker.apriltag.threads");
    t.refineEdges = pl.get<bool>("tracker.apriltag.refineedges");
    t.decodeSharpening = pl.get<double>("tracker.apriltag.decodesharpening");
    t.maxHamming = pl.get<int>("tracker.apriltag.maxhamming");

    o.pose.ambiguityRatio = pl.get<double>("tracker.pose.ambiguityratio");

    PoseFilterOptions& f = o.filter;
    f.enabled = pl.get<bool>("tracker.filter.enabled");
    f.translationMinCutoff = pl.get<double>("tracker.filter.translationmincutoff");
    f.translationBeta = pl.get<double>("tracker.filter.translationbeta");
    f.rotationMinCutoff = pl.get<double>("tracker.filter.rotationmincutoff");
    f.rotationBeta = pl.get<double>("tracker.filter.rotationbeta");
    f.derivativeCutoff = pl.get<double>("tracker.filter.derivativecutoff");
    f.rate = pl.get<double>("tracker.filter.rate");
    f.resetAfter = pl.get<int>("tracker.filter.resetafter");

    VideoOptions& v = o.video;
    v.enabled = pl.get<bool>("tracker.video.enabled");
    v.fullSearchInterval = pl.get<int>("tracker.video.fullsearchinterval");
    v.roiMargin = pl.get<double>("tracker.video.roimargin");
    v.minSizeFraction = pl.get<double>("tracker.video.minsizefraction");

    o.board = boardDefinition(pl, "tracker.board");

    if (o.threshold >= 0)
        logWarning("tracker.threshold = " + std::to_string(o.threshold) +
                   " has no effect: ARToolKitPlus's fixed threshold has no counterpart in the " +
                   backend + " backend, which binarises adaptively" +
                   (o.backend == TrackerBackend::Aruco
                        ? std::string(" (tune tracker.aruco.adaptivethreshconstant)")
                        : std::string(" (tune tracker.apriltag.quadsigma)")));
    if (o.backend == TrackerBackend::AprilTag && std::abs(o.borderWidth - 0.125) > 1e-9)
        logWarning("tracker.borderwidth has no effect with the apriltag backend: each family has "
                   "its own border");
    return o;
}

CameraModel trackerCamera(const TrackerOptions& o) {
    if (!o.calibrationFile.empty())
        return CameraModel::fromFile(o.calibrationFile);
    std::ostringstream os;
    os << "tracker: no tracker.calibrationfile given; using a generic camera with a " << o.fov
       << " deg horizontal field of view and no distortion: poses are only approximate "
          "(calibrate the camera and set tracker.calibrationfile)";
    logWarning(os.str());
    return CameraModel::fromFieldOfView(o.fov, {640, 480});
}

} // namespace te
