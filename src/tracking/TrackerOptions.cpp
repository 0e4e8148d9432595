#include <cmath>
#include <sstream>
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/markers/Dictionary.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>

namespace te {

namespace {

// Data bits along one side of a dictionary's markers (4 for DICT_4X4_50, ...).
int markerBits(const std::string& dictionary) {
    try {
        return arucoDictionary(dictionary)->markerSize;
    } catch (const Error& e) {
        throw Error(std::string("tracker.aruco.dictionary: ") + e.what());
    }
}

// What the reader checks and derives after the fields are read.
void finishReading(TrackerOptions& o) {
    if (!(o.farPlane > o.nearPlane))
        throw Error("tracker.far (" + std::to_string(o.farPlane) +
                    ") must be greater than tracker.near (" + std::to_string(o.nearPlane) + ")");
    ArucoOptions& a = o.aruco;
    if (a.adaptiveThreshWinSizeMin > 0 && a.adaptiveThreshWinSizeMax > 0 &&
        a.adaptiveThreshWinSizeMax < a.adaptiveThreshWinSizeMin)
        throw Error("tracker.aruco.adaptivethreshwinsizemax (" +
                    std::to_string(a.adaptiveThreshWinSizeMax) +
                    ") must be >= tracker.aruco.adaptivethreshwinsizemin (" +
                    std::to_string(a.adaptiveThreshWinSizeMin) + ")");
    // borderwidth = b / (n + 2b) for b border bits around n data bits.
    {
        const int n = markerBits(a.dictionary);
        const double bw = o.borderWidth;
        a.borderBits = std::max(1, static_cast<int>(std::lround(bw * n / (1.0 - 2.0 * bw))));
    }
    if (o.threshold >= 0)
        logWarning("tracker.threshold = " + std::to_string(o.threshold) +
                   " has no effect: ARToolKitPlus's fixed threshold has no counterpart in the " +
                   toString(o.backend) + " backend, which binarises adaptively" +
                   (o.backend == TrackerBackend::Aruco
                        ? std::string(" (tune tracker.aruco.adaptivethreshconstant)")
                        : std::string(" (tune tracker.apriltag.quadsigma)")));
    if (o.backend == TrackerBackend::AprilTag && std::abs(o.borderWidth - 0.125) > 1e-9)
        logWarning("tracker.borderwidth has no effect with the apriltag backend: each family has "
                   "its own border");
}

} // namespace

void describe(Binder& b, TrackerOptions& o) {
    auto t = b.group("tracker", "Marker tracker: detector backend, camera model, pose, board, "
                                "filter and video fast path (docs/tracking.md)");
    t.field("backend", &o.backend, "Detector: OpenCV ArUco or AprilTag 3");
    t.field("calibrationfile", &o.calibrationFile,
            "OpenCV calibration file (XML/YAML: camera_matrix, distortion_coefficients, "
            "image_width, image_height); empty: a generic camera from tracker.fov, with a "
            "warning");
    t.field("fov", &o.fov, "Horizontal field of view of the generic camera (no calibration file)")
        .range(1, 179)
        .unit("deg");
    t.field("near", &o.nearPlane, "Near plane of the projection matrix")
        .range(1e-6, 1e9)
        .unit("patternwidth units");
    t.field("far", &o.farPlane, "Far plane of the projection matrix")
        .range(1e-6, 1e9)
        .unit("patternwidth units");
    t.field("patternwidth", &o.patternWidth,
            "Side of a marker's black square; poses come out in its unit (metres by convention)")
        .range(1e-9, 1e9)
        .unit("m");
    t.field("threshold", &o.threshold,
            "Thesis key (ARToolKitPlus's fixed threshold); accepted, unused: both backends "
            "threshold adaptively (see tracker.aruco.adaptivethreshconstant)")
        .range(-1, 255);
    t.field("borderwidth", &o.borderWidth,
            "Thesis key: black border width / marker side; aruco: sets markerBorderBits "
            "(0.125 = 1 bit for every dictionary); apriltag: must match the family, unused")
        .range(0.01, 0.45);
    t.field("ids", &o.ids, "Report only these marker ids (empty: all)");

    ArucoOptions& a = o.aruco;
    auto ar = t.group("aruco", "OpenCV ArUco backend (cv::aruco::DetectorParameters)");
    ar.field("dictionary", &a.dictionary, "Marker dictionary").oneOf(arucoDictionaryNames());
    ar.field("cornerrefinement", &a.cornerRefinement,
             "Corner refinement: edges (ThirdEye: border edge lines at full resolution), subpix "
             "(cornerSubPix), contour, apriltag (OpenCV's; with fast = true only edges and "
             "subpix), none");
    ar.field("cornerrefinementwinsize", &a.cornerRefinementWinSize,
             "Half window of the corner refinement")
        .range(1, 50)
        .unit("px");
    ar.field("fast", &a.fast,
             "ArUco3 mode: search candidates in a downscaled image, refine at full resolution");
    ar.field("minsidelengthcanonical", &a.minSideLengthCanonical,
             "ArUco3: side of the smallest marker in the downscaled search image (tau_c), at "
             "most the smallest wanted marker's side")
        .range(8, 256)
        .unit("px");
    ar.field("minmarkersize", &a.minMarkerSize,
             "ArUco3: smallest marker side to find / larger image side; sets the downscaling "
             "(0.025: 48 px at 1920x1080, 16 px at 640x480)")
        .range(0, 1);
    ar.field("minmarkerlengthratio", &a.minMarkerLengthRatio,
             "ArUco3: OpenCV's minMarkerLengthRatioOriginalImg (tau_i) as is, overriding "
             "minmarkersize; -1: derived from minmarkersize")
        .range(-1, 1);
    ar.field("adaptivethreshconstant", &a.adaptiveThreshConstant,
             "Constant subtracted from the local mean when binarising")
        .range(0, 255)
        .unit("grey levels");
    ar.field("adaptivethreshwinsizemin", &a.adaptiveThreshWinSizeMin,
             "Smallest adaptive threshold window; 0 = auto (fast: one 7 px window; else 3)")
        .range(0, 255)
        .unit("px");
    ar.field("adaptivethreshwinsizemax", &a.adaptiveThreshWinSizeMax,
             "Largest adaptive threshold window; 0 = auto (fast: 7; else 23)")
        .range(0, 255)
        .unit("px");
    ar.field("adaptivethreshwinsizestep", &a.adaptiveThreshWinSizeStep,
             "Step between threshold windows (one binarisation per window); 0 = auto (10)")
        .range(0, 255)
        .unit("px");
    ar.field("minmarkerperimeterrate", &a.minMarkerPerimeterRate,
             "Smallest marker perimeter / larger image side")
        .range(0, 4);
    ar.field("errorcorrectionrate", &a.errorCorrectionRate,
             "Share of the dictionary's error-correction capability used")
        .range(0, 1);
    ar.field("detectinverted", &a.detectInverted, "Also find inverted (white on black) markers");

    AprilTagOptions& at = o.apriltag;
    auto ap = t.group("apriltag", "AprilTag 3 backend (apriltag_detector_t)");
    ap.field("family", &at.family, "Tag family").oneOf(aprilTagFamilyNames());
    ap.field("quaddecimate", &at.quadDecimate,
             "Find quads at 1/n resolution (faster, slightly less accurate); decoding stays at "
             "full resolution")
        .range(1, 8);
    ap.field("quadsigma", &at.quadSigma, "Gaussian blur before segmentation; noisy images like 0.8")
        .range(0, 10)
        .unit("px");
    ap.field("threads", &at.threads, "Worker threads").range(1, 64);
    ap.field("refineedges", &at.refineEdges,
             "Snap quad edges to strong image gradients (recommended with decimation)");
    ap.field("decodesharpening", &at.decodeSharpening,
             "Sharpening of the decoded image; helps small tags")
        .range(0, 10);
    ap.field("maxhamming", &at.maxHamming,
             "Bit errors corrected when decoding (more finds damaged tags, and more false ids)")
        .range(0, 3);

    auto pose = t.group("pose", "Pose estimation (IPPE, both solutions)");
    pose.field("ambiguityratio", &o.pose.ambiguityRatio,
               "Ambiguous when error(best)/error(second) >= this; then the solution nearest the "
               "previous frame's pose is kept")
        .range(0, 1);

    PoseFilterOptions& f = o.filter;
    auto fi = t.group("filter", "One-Euro pose filter (video); off by default");
    fi.field("enabled", &f.enabled, "Smooth poses over time");
    fi.field("translationmincutoff", &f.translationMinCutoff,
             "Translation cut-off at rest (lower: smoother, more lag)")
        .range(1e-4, 1000)
        .unit("Hz");
    fi.field("translationbeta", &f.translationBeta, "Rise of the translation cut-off with speed")
        .range(0, 1e6)
        .unit("Hz per patternwidth unit/s");
    fi.field("rotationmincutoff", &f.rotationMinCutoff, "Rotation cut-off at rest")
        .range(1e-4, 1000)
        .unit("Hz");
    fi.field("rotationbeta", &f.rotationBeta, "Rise of the rotation cut-off with speed")
        .range(0, 1e6)
        .unit("Hz per rad/s");
    fi.field("derivativecutoff", &f.derivativeCutoff, "Cut-off of the speed estimate")
        .range(1e-4, 1000)
        .unit("Hz");
    fi.field("rate", &f.rate, "Frame rate assumed when timestamps do not advance")
        .range(0.1, 10000)
        .unit("Hz");
    fi.field("resetafter", &f.resetAfter,
             "A marker unseen for more frames than this restarts its filter")
        .range(0, 1000000)
        .unit("frames");

    VideoOptions& v = o.video;
    auto vi = t.group("video", "Video fast path: search near the previous frame's markers");
    vi.field("enabled", &v.enabled,
             "Search only near the previous markers, with a full-frame search every "
             "fullsearchinterval frames");
    vi.field("fullsearchinterval", &v.fullSearchInterval,
             "Search the whole frame at least every N frames (finds new markers)")
        .range(1, 100000)
        .unit("frames");
    vi.field("roimargin", &v.roiMargin,
             "Search region: the marker's bounding box grown by this fraction of its side")
        .range(0, 10);
    vi.field("minsizefraction", &v.minSizeFraction,
             "Smallest marker searched in a region / the smallest marker seen there last frame")
        .range(0, 1);

    auto board = t.scope("board");
    describe(board, o.board);

    if (b.reading())
        finishReading(o);
}

void declareTrackerParameters(Schema& s) {
    declareOptions<TrackerOptions>(s);
}

TrackerOptions trackerOptions(const ParameterList& pl) {
    return readOptions<TrackerOptions>(pl);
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
