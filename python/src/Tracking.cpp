// thirdeye.Tracker and what it returns (Marker, BoardPose, TrackingResult).
// track() wraps the caller's NumPy array in a cv::Mat header (no copy),
// releases the GIL while the C++ tracker runs and copies the small result.
#include "Common.hpp"

#include <chrono>
#include <mutex>
#include <thirdeye/core/CameraModel.hpp>
#include <thirdeye/input/Frame.hpp>
#include <thirdeye/tracking/Tracker.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>

namespace tepy {

namespace {

py::array_t<float> pointToArray(const cv::Point2f& p) {
    py::array_t<float> a(2);
    auto v = a.mutable_unchecked<1>();
    v(0) = p.x;
    v(1) = p.y;
    return a;
}

py::array_t<float> cornersToArray(const std::array<cv::Point2f, 4>& c) {
    py::array_t<float> a({4, 2});
    auto v = a.mutable_unchecked<2>();
    for (int i = 0; i < 4; ++i) {
        v(i, 0) = c[static_cast<std::size_t>(i)].x;
        v(i, 1) = c[static_cast<std::size_t>(i)].y;
    }
    return a;
}

struct PyTracker {
    te::ParameterList config; // resolved: validated, defaults filled
    te::TrackerOptions options;
    std::unique_ptr<te::Tracker> tracker;
    std::mutex mutex; // one track() at a time: the C++ tracker is not thread-safe
    std::int64_t frames = 0;
    std::uintptr_t lastPixels = 0;
    double lastSeconds = 0;
};

// The frame for a NumPy array: its buffer as the pixels.
te::Frame frameFromArray(const py::array& array, const std::optional<std::string>& format,
                         const std::optional<std::pair<int, int>>& size) {
    const std::string what = "Tracker.track";
    te::Frame f;
    f.origin = "numpy array";
    const auto nd = array.ndim();
    if (nd < 1 || nd > 3)
        throw py::value_error(what + ": the array must have 1, 2 or 3 dimensions, not " +
                              std::to_string(nd));
    std::string name;
    if (format) {
        name = *format;
    } else if (nd == 2) {
        name = "gray";
    } else if (nd == 3 && array.shape(2) == 3) {
        name = "bgr";
    } else if (nd == 3 && array.shape(2) == 4) {
        name = "bgra";
    } else {
        std::string shape;
        for (py::ssize_t i = 0; i < nd; ++i)
            shape += (i ? ", " : "") + std::to_string(array.shape(i));
        throw py::value_error(what + ": cannot tell the pixel format of an array of shape (" +
                              shape +
                              "); give format= (gray: HxW, bgr/rgb: HxWx3, bgra/rgba: HxWx4, "
                              "nv21/nv12/i420: (H*3/2)xW or a flat buffer with size=(w, h))");
    }
    try {
        f.format = te::pixelFormatFromString(name);
    } catch (const te::Error& e) {
        throw py::value_error(what + ": format=" + e.what());
    }
    cv::Mat m = arrayToMat(array, what);
    const bool planar = te::isYuv(f.format) && f.format != te::PixelFormat::YUYV;
    cv::Size imageSize;
    if (planar && nd == 1) {
        if (!size)
            throw py::value_error(what + ": a flat " + name +
                                  " buffer needs its image size: size=(width, height)");
        imageSize = cv::Size(size->first, size->second);
        const std::size_t want = static_cast<std::size_t>(imageSize.width) *
                                 static_cast<std::size_t>(imageSize.height) * 3 / 2;
        if (imageSize.width <= 0 || imageSize.height <= 0 || imageSize.height % 2 ||
            imageSize.width % 2 || static_cast<std::size_t>(array.shape(0)) != want)
            throw py::value_error(
                what + ": a " + name + " buffer of " + std::to_string(imageSize.width) + "x" +
                std::to_string(imageSize.height) + " has " + std::to_string(want) + " bytes, not " +
                std::to_string(array.shape(0)));
        m = m.reshape(1, imageSize.height * 3 / 2);
    } else if (nd == 1) {
        throw py::value_error(what + ": a 1-D array is only accepted for nv21, nv12 and i420 "
                                     "(with size=(width, height)); give an HxW or HxWxC image");
    } else if (planar) {
        imageSize = cv::Size(m.cols, m.rows * 2 / 3);
    } else {
        imageSize = m.size();
    }
    if (size && (size->first != imageSize.width || size->second != imageSize.height))
        throw py::value_error(what + ": size=(" + std::to_string(size->first) + ", " +
                              std::to_string(size->second) + ") does not match the array (" +
                              std::to_string(imageSize.width) + "x" +
                              std::to_string(imageSize.height) + ")");
    if (m.empty())
        return f; // the tracker's empty result
    const cv::Size storage = te::storageSize(f.format, imageSize);
    const int type = te::storageType(f.format);
    if (m.type() != type || m.cols != storage.width || m.rows != storage.height) {
        const int cn = CV_MAT_CN(type);
        std::string want = std::to_string(storage.height) + "x" + std::to_string(storage.width);
        if (cn > 1)
            want += "x" + std::to_string(cn);
        std::string got;
        for (py::ssize_t i = 0; i < nd; ++i)
            got += (i ? "x" : "") + std::to_string(array.shape(i));
        throw py::value_error(what + ": format " + name + " needs a uint8 array of shape " +
                              (planar ? "(H*3/2)xW, here " : "") + want + ", not " + got);
    }
    f.pixels = m;
    f.size = imageSize;
    return f;
}

const char* const kTrackerDoc = R"doc(
The marker tracker (ArUco or AprilTag backend, IPPE poses, optional board,
filter and video fast path), configured like ThirdEye's `tracker` group.

    tracker = thirdeye.Tracker()                                # defaults
    tracker = thirdeye.Tracker(cfg, fov=55, aruco_dictionary="DICT_4X4_50")
    tracker = thirdeye.Tracker(camera=source.camera)            # exact camera
    result = tracker.track(image)                               # HxW uint8 grey
    result = tracker.track(rgb, format="rgb")                   # HxWx3
    result = tracker.track(buf, format="nv21", size=(w, h))     # flat NV21 buffer
    for m in result.markers: m.id, m.corners, m.rvec, m.tvec, m.model_matrix

Keyword overrides name keys of the `tracker` group, `_` for `.`
(aruco_dictionary is tracker.aruco.dictionary); a dict sets a group.
`camera` (a thirdeye.Camera) replaces tracker.calibrationfile / tracker.fov.
Arrays are read in place, never copied (pixels must be contiguous within a
row; strided rows, as in a crop, are fine). The GIL is released while
tracking; one Tracker serves one call at a time (use one per thread).
)doc";

} // namespace

void bindTracking(py::module_& m) {
    py::class_<te::PoseSolution>(m, "PoseSolution", "One IPPE pose hypothesis (OpenCV convention).")
        .def_property_readonly("rvec", [](const te::PoseSolution& s) { return vecToArray(s.rvec); })
        .def_property_readonly("tvec", [](const te::PoseSolution& s) { return vecToArray(s.tvec); })
        .def_readonly("reprojection_error", &te::PoseSolution::reprojectionError,
                      "RMS over the corners, px.");

    py::class_<te::MarkerInfo>(m, "Marker", R"doc(
One marker found in a frame (docs/tracking.md has the conventions): corners in
OpenCV pixel coordinates (top-left, top-right, bottom-right, bottom-left of
the marker as printed), rvec/tvec marker -> OpenCV camera, model_matrix
marker -> OpenGL camera (use with Tracker.projection_matrix()).
)doc")
        .def_readonly("id", &te::MarkerInfo::id)
        .def_property_readonly(
            "corners", [](const te::MarkerInfo& mi) { return cornersToArray(mi.corners); },
            "4x2 float32 sub-pixel image corners.")
        .def_property_readonly(
            "center", [](const te::MarkerInfo& mi) { return pointToArray(mi.center); },
            "(2,) float32: the intersection of the diagonals, px.")
        .def_property_readonly(
            "rvec", [](const te::MarkerInfo& mi) { return vecToArray(mi.rvec); },
            "(3,) float64 Rodrigues rotation, marker -> OpenCV camera.")
        .def_property_readonly(
            "tvec", [](const te::MarkerInfo& mi) { return vecToArray(mi.tvec); },
            "(3,) float64 translation in tracker.patternwidth units.")
        .def_property_readonly(
            "model_matrix", [](const te::MarkerInfo& mi) { return glmToArray(mi.modelMatrix); },
            "4x4 float32 marker -> OpenGL camera, a[row, col].")
        .def_readonly("reprojection_error", &te::MarkerInfo::reprojectionError,
                      "RMS px of the chosen (unfiltered) pose.")
        .def_readonly("ambiguous", &te::MarkerInfo::ambiguous,
                      "The two IPPE solutions fit almost equally well.")
        .def_property_readonly(
            "solutions",
            [](const te::MarkerInfo& mi) {
                return std::vector<te::PoseSolution>(mi.solutions.begin(),
                                                     mi.solutions.begin() +
                                                         std::clamp(mi.solutionCount, 0, 2));
            },
            "Both IPPE solutions, best fit first.")
        .def_readonly("chosen", &te::MarkerInfo::chosen, "Which solution rvec/tvec came from.")
        .def_readonly("filtered", &te::MarkerInfo::filtered,
                      "The pose went through the pose filter.")
        .def("__repr__", [](const te::MarkerInfo& mi) {
            return "<thirdeye.Marker id=" + std::to_string(mi.id) + " center=(" +
                   std::to_string(mi.center.x) + ", " + std::to_string(mi.center.y) +
                   ") error=" + std::to_string(mi.reprojectionError) + ">";
        });

    py::class_<te::BoardPose>(m, "BoardPose", "The pose of the configured board (tracker.board).")
        .def_readonly("found", &te::BoardPose::found)
        .def_readonly("markers_used", &te::BoardPose::markersUsed)
        .def_readonly("points_used", &te::BoardPose::pointsUsed)
        .def_readonly("from_charuco_corners", &te::BoardPose::fromCharucoCorners)
        .def_property_readonly("rvec", [](const te::BoardPose& b) { return vecToArray(b.rvec); })
        .def_property_readonly("tvec", [](const te::BoardPose& b) { return vecToArray(b.tvec); })
        .def_property_readonly("model_matrix",
                               [](const te::BoardPose& b) { return glmToArray(b.modelMatrix); })
        .def_readonly("reprojection_error", &te::BoardPose::reprojectionError)
        .def_readonly("filtered", &te::BoardPose::filtered)
        .def("__bool__", [](const te::BoardPose& b) { return b.found; });

    py::class_<te::TrackingResult>(m, "TrackingResult", "Everything found in one frame.")
        .def_readonly("frame_index", &te::TrackingResult::frameIndex)
        .def_readonly("markers", &te::TrackingResult::markers,
                      "list of Marker (a new list each time).")
        .def_readonly("board", &te::TrackingResult::board)
        .def_readonly("full_search", &te::TrackingResult::fullSearch)
        .def_readonly("detect_ms", &te::TrackingResult::detectMs)
        .def_readonly("pose_ms", &te::TrackingResult::poseMs)
        .def("__len__", [](const te::TrackingResult& r) { return r.markers.size(); })
        .def(
            "marker",
            [](const te::TrackingResult& r, int id) -> py::object {
                for (const te::MarkerInfo& mi : r.markers)
                    if (mi.id == id)
                        return py::cast(mi);
                return py::none();
            },
            py::arg("id"), "The marker with this id, or None.")
        .def("__repr__", [](const te::TrackingResult& r) {
            std::string ids;
            for (const te::MarkerInfo& mi : r.markers)
                ids += (ids.empty() ? "" : ", ") + std::to_string(mi.id);
            return "<thirdeye.TrackingResult frame " + std::to_string(r.frameIndex) + ": ids [" +
                   ids + "]" + (r.board.found ? ", board" : "") + ">";
        });

    py::class_<PyTracker>(m, "Tracker", kTrackerDoc)
        .def(py::init([](const te::ParameterList* config,
                         std::optional<te::CameraIntrinsics> camera, const py::kwargs& overrides) {
                 auto t = std::make_unique<PyTracker>();
                 t->config = resolveConfig(config, "tracker.", overrides, {});
                 try {
                     t->options = te::trackerOptions(t->config);
                     t->tracker = te::makeTracker(
                         t->options, camera ? te::CameraModel(*camera, "thirdeye.Camera")
                                            : te::trackerCamera(t->options));
                 } catch (const te::Error& e) {
                     throw ConfigError(e.what());
                 }
                 return t;
             }),
             py::arg("config") = py::none(), py::kw_only(), py::arg("camera") = py::none())
        .def(
            "track",
            [](PyTracker& t, const py::object& image, std::optional<std::string> format,
               std::optional<std::pair<int, int>> size, std::optional<double> time) {
                te::Frame f;
                if (py::isinstance<te::Frame>(image)) {
                    if (format || size)
                        throw py::value_error("Tracker.track: a thirdeye.Frame carries its format "
                                              "and size; give format=/size= for arrays only");
                    f = image.cast<const te::Frame&>();
                } else if (py::isinstance<py::array>(image)) {
                    f = frameFromArray(py::reinterpret_borrow<py::array>(image), format, size);
                } else {
                    throw py::type_error(
                        "Tracker.track: image must be a numpy.ndarray or a thirdeye.Frame, not " +
                        py::str(py::type::of(image).attr("__name__")).cast<std::string>());
                }
                if (time)
                    f.mediaTime = *time;
                const bool isArray = !py::isinstance<te::Frame>(image);
                te::TrackingResult result;
                {
                    py::gil_scoped_release released;
                    std::lock_guard<std::mutex> lock(t.mutex);
                    if (isArray)
                        f.index = t.frames;
                    ++t.frames;
                    t.lastPixels = reinterpret_cast<std::uintptr_t>(f.pixels.data);
                    const auto t0 = std::chrono::steady_clock::now();
                    const te::TrackingResult& r = t.tracker->track(f);
                    t.lastSeconds =
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
                            .count();
                    result = r;
                }
                return result;
            },
            py::arg("image"), py::arg("format") = py::none(), py::arg("size") = py::none(),
            py::kw_only(), py::arg("time") = py::none(),
            R"doc(Finds the markers in `image` and returns a TrackingResult.

`image`: a uint8 NumPy array (HxW grey; HxWx3 BGR, or RGB with format="rgb";
HxWx4 BGRA/RGBA; NV21/NV12/I420 as (H*3/2)xW, or flat with size=(w, h)) or a
thirdeye.Frame. The array is read in place: TypeError for another dtype,
ValueError for a shape that does not fit the format or pixels that are not
contiguous within a row. `time`: the frame's time in the stream, seconds
(the pose filter's clock; a Frame's media_time; for arrays without it the
filter assumes tracker.filter.rate frames per second).)doc")
        .def(
            "projection_matrix",
            [](const PyTracker& t) { return glmToArray(t.tracker->projectionMatrix()); },
            "4x4 float32 OpenGL projection of the camera (tracker.near, tracker.far) that "
            "matches Marker.model_matrix.")
        .def_property_readonly(
            "camera", [](const PyTracker& t) { return t.tracker->camera().intrinsics(); },
            "The Camera as used for the last frame (scaled to its size).")
        .def(
            "reset", [](PyTracker& t) { t.tracker->reset(); },
            "Forgets previous poses, filters and fast-path regions (a new sequence).")
        .def_property_readonly(
            "last_result", [](const PyTracker& t) { return t.tracker->lastResult(); },
            "The result of the last track() call.")
        .def_property_readonly(
            "config", [](const PyTracker& t) { return t.config; },
            "The configuration in use: input and tracker groups, defaults filled (a copy).")
        .def_property_readonly("backend", [](const PyTracker& t) { return t.options.backend; })
        .def_property_readonly(
            "last_track_seconds", [](const PyTracker& t) { return t.lastSeconds; },
            "Seconds the C++ tracker took in the last track() call, measured inside it "
            "(the Python call's overhead is the rest).")
        .def_property_readonly(
            "last_pixels_address", [](const PyTracker& t) { return t.lastPixels; },
            "Address of the pixel buffer the last track() read: the array's own "
            "(numpy's arr.ctypes.data) since nothing is copied.");
}

} // namespace tepy
