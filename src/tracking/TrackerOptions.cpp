#include <cmath>
#include <sstream>
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/markers/Dictionary.hpp>
#include <thirdeye/tracking/DetectorRegistry.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>

namespace te {

namespace {

// What the reader checks after the fields are read (the backends check
// their own keys in their describe()).
void finishReading(const TrackerOptions& o) {
    if (!(o.farPlane > o.nearPlane))
        throw Error("tracker.far (" + std::to_string(o.farPlane) +
                    ") must be greater than tracker.near (" + std::to_string(o.nearPlane) + ")");
}

} // namespace

void describe(Binder& b, TrackerOptions& o) {
    auto t = b.group("tracker", "Marker tracker: detector backend, camera model, pose, board, "
                                "filter and video fast path (docs/tracking.md)");
    t.field("backend", &o.backend, "Detector: OpenCV ArUco or AprilTag 3")
        .oneOf(detectorBackendNames());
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

    // Each backend's own group (tracker.aruco, tracker.apriltag, ...), in
    // the registry's order.
    for (const DetectorBackend& backend : detectorBackends())
        if (backend.describe)
            backend.describe(t, o);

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
