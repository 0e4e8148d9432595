// Frames and where they come from (thirdeye.Frame, GroundTruth, the
// sources as Python iterators), calibration and printable marker sheets.
// Frame.image shares the frame's pixels; the source's next read() then
// renders or decodes into a new buffer (FrameSource never overwrites pixels
// still referenced), so frames kept by Python stay intact.
#include "Common.hpp"

#include <opencv2/imgcodecs.hpp>
#include <thirdeye/calib/CalibrationJob.hpp>
#include <thirdeye/calib/Calibrator.hpp>
#include <thirdeye/calib/ImageList.hpp>
#include <thirdeye/calib/SheetLayout.hpp>
#include <thirdeye/calib/SheetWriter.hpp>
#include <thirdeye/input/InputOptions.hpp>
#include <thirdeye/input/SyntheticSource.hpp>

namespace tepy {

namespace {

py::array_t<float> cornersToArray(const std::array<cv::Point2f, 4>& c) {
    py::array_t<float> a({4, 2});
    auto v = a.mutable_unchecked<2>();
    for (int i = 0; i < 4; ++i) {
        v(i, 0) = c[static_cast<std::size_t>(i)].x;
        v(i, 1) = c[static_cast<std::size_t>(i)].y;
    }
    return a;
}

struct PySource {
    std::unique_ptr<te::FrameSource> source;
    te::SyntheticSource* synthetic = nullptr; // the same object, for synthetic sources
    te::Frame frame;

    py::object read() {
        bool ok = false;
        {
            py::gil_scoped_release released;
            ok = source->read(frame);
        }
        if (!ok) {
            if (source->state() == te::SourceState::Failed)
                throw te::Error(source->info().name + ": " + source->error());
            return py::none();
        }
        return py::cast(frame); // shares the pixels
    }
};

te::InputOptions inputOf(const te::ParameterList& pl) {
    try {
        return te::inputOptions(pl);
    } catch (const te::Error& e) {
        throw ConfigError(e.what());
    }
}

struct PySynthetic : PySource {};

template <class T = PySource>
std::unique_ptr<T> openSource(const te::InputOptions& o) {
    auto s = std::make_unique<T>();
    if (o.mode == te::InputOptions::Mode::Synthetic) {
        // As makeFrameSource() builds it, kept typed for camera and random access.
        te::SyntheticOptions so = o.synthetic;
        so.size = o.size;
        so.fps = o.fps;
        so.pixelFormat = o.pixelFormat;
        auto synthetic = std::make_unique<te::SyntheticSource>(so, o.syntheticFrames, o.loop);
        s->synthetic = synthetic.get();
        s->source = std::move(synthetic);
        s->source->setOnError(o.onError);
    } else {
        s->source = te::makeFrameSource(o);
    }
    return s;
}

py::dict infoDict(const te::SourceInfo& i) {
    py::dict d;
    d["mode"] = i.mode;
    d["name"] = i.name;
    d["size"] = py::make_tuple(i.size.width, i.size.height);
    d["fps"] = i.fps;
    d["frame_count"] = i.frameCount;
    d["live"] = i.live;
    d["seekable"] = i.seekable;
    return d;
}

te::OnError onErrorOf(const std::string& s) {
    if (s == "error")
        return te::OnError::Error;
    if (s == "skip")
        return te::OnError::Skip;
    throw py::value_error("on_error must be 'error' or 'skip', not '" + s + "'");
}

te::PixelFormat formatOf(const std::string& s) {
    try {
        return te::pixelFormatFromString(s);
    } catch (const te::Error& e) {
        throw py::value_error(std::string("format=") + e.what());
    }
}

std::vector<std::string> pathList(const py::object& files) {
    std::vector<std::string> out;
    if (py::isinstance<py::str>(files) || py::hasattr(files, "__fspath__")) {
        out.push_back(toValue(files).asString());
        return out;
    }
    for (py::handle f : files)
        out.push_back(toValue(f).asString());
    return out;
}

const std::vector<std::pair<std::string, std::string>> kSyntheticKeywords = {
    {"width", "input.size.width"},   {"height", "input.size.height"},      {"fps", "input.fps"},
    {"format", "input.pixelformat"}, {"pixelformat", "input.pixelformat"}, {"loop", "input.loop"},
    {"onerror", "input.onerror"},
};

const char* const kSyntheticDoc = R"doc(
ThirdEye's synthetic scene as an iterator of Frames, each with its exact
ground truth (camera, every marker's pose and image corners): a table with
printed ArUco markers seen by a moving camera (docs/input.md).

    src = thirdeye.SyntheticSource(frames=100, width=1280, height=720,
                                   trajectory_mode="sweep", degrade_noise=0)
    for frame in src:
        frame.image                       # HxWx3 uint8 BGR (shared, not copied)
        frame.truth.markers[0].corners    # 4x2 float32, the exact answer
    src[7]                                # frame 7 (any order; same bytes every run)

Keyword overrides name keys of input.synthetic, `_` for `.`
(trajectory_mode is input.synthetic.trajectory.mode); also width, height,
size=(w, h), fps, format ("bgr", "gray", "nv21", ...), loop, frames.
`config` supplies the input group of a configuration (mode is forced to
synthetic).
)doc";

} // namespace

void bindSources(py::module_& m) {
    py::class_<te::MarkerTruth>(m, "MarkerTruth", "One marker of a synthetic scene, exactly.")
        .def_readonly("id", &te::MarkerTruth::id)
        .def_readonly("size", &te::MarkerTruth::size, "Side of the black square, m.")
        .def_property_readonly(
            "marker_to_camera",
            [](const te::MarkerTruth& t) { return matxToArray(t.markerToCamera); },
            "4x4 float64, marker -> OpenCV camera.")
        .def_property_readonly("rvec", [](const te::MarkerTruth& t) { return vecToArray(t.rvec); })
        .def_property_readonly("tvec", [](const te::MarkerTruth& t) { return vecToArray(t.tvec); })
        .def_property_readonly(
            "corners", [](const te::MarkerTruth& t) { return cornersToArray(t.corners); },
            "4x2 float32 image corners (distorted as in the image), the tracker's order.")
        .def_readonly("fully_visible", &te::MarkerTruth::fullyVisible)
        .def_readonly("view_angle", &te::MarkerTruth::viewAngle, "Degrees, 0 = head-on.")
        .def_readonly("apparent_width", &te::MarkerTruth::apparentWidth,
                      "fx * size / distance, px.")
        .def("__repr__", [](const te::MarkerTruth& t) {
            return "<thirdeye.MarkerTruth id=" + std::to_string(t.id) +
                   (t.fullyVisible ? " visible" : " not fully visible") + ">";
        });

    py::class_<te::GroundTruth>(m, "GroundTruth", "What a synthetic frame was rendered from.")
        .def_readonly("camera", &te::GroundTruth::camera)
        .def_property_readonly(
            "world_to_camera",
            [](const te::GroundTruth& g) { return matxToArray(g.worldToCamera); },
            "4x4 float64, table/world -> OpenCV camera.")
        .def_readonly("markers", &te::GroundTruth::markers, "Every marker, visible or not.")
        .def(
            "marker",
            [](const te::GroundTruth& g, int id) -> py::object {
                for (const te::MarkerTruth& t : g.markers)
                    if (t.id == id)
                        return py::cast(t);
                return py::none();
            },
            py::arg("id"));

    py::class_<te::Frame>(m, "Frame",
                          "One image with its timestamps (and, if synthetic, its truth).")
        .def_property_readonly(
            "image", [](const te::Frame& f) { return matToArray(f.pixels); },
            "The pixels as a uint8 array sharing the frame's buffer (HxW, HxWxC, or "
            "(H*3/2)xW for NV21/NV12/I420).")
        .def_property_readonly(
            "format", [](const te::Frame& f) { return std::string(te::toString(f.format)); })
        .def_property_readonly(
            "size", [](const te::Frame& f) { return py::make_tuple(f.size.width, f.size.height); },
            "(width, height) of the image.")
        .def_readonly("timestamp", &te::Frame::timestamp, "Seconds, monotonic clock.")
        .def_readonly("media_time", &te::Frame::mediaTime,
                      "Seconds from the start of the stream (index / fps for files and synthetic).")
        .def_readonly("index", &te::Frame::index)
        .def_readonly("origin", &te::Frame::origin)
        .def_readonly("truth", &te::Frame::truth, "GroundTruth for synthetic frames, else None.")
        .def("__repr__", [](const te::Frame& f) {
            return "<thirdeye.Frame " + std::to_string(f.index) + " " + te::toString(f.format) +
                   " " + std::to_string(f.size.width) + "x" + std::to_string(f.size.height) +
                   " from " + f.origin + ">";
        });

    py::class_<PySource>(m, "FrameSource", "A source of frames; iterate it, or read() one.")
        .def("__iter__", [](py::object self) { return self; })
        .def("__next__",
             [](PySource& s) {
                 py::object f = s.read();
                 if (f.is_none())
                     throw py::stop_iteration();
                 return f;
             })
        .def("read", &PySource::read, "The next Frame, or None at the end.")
        .def_property_readonly(
            "info", [](const PySource& s) { return infoDict(s.source->info()); },
            "mode, name, size, fps, frame_count (-1: unknown or endless), live, seekable.")
        .def_property_readonly("position", [](const PySource& s) { return s.source->position(); })
        .def(
            "seek", [](PySource& s, std::int64_t i) { s.source->seek(i); }, py::arg("index"),
            "Makes frame `index` the next one read.")
        .def("__len__", [](const PySource& s) {
            const auto n = s.source->info().frameCount;
            if (n < 0)
                throw py::type_error("this source has no known length (endless or live)");
            return n;
        });

    py::class_<PySynthetic, PySource>(m, "SyntheticSource", kSyntheticDoc)
        .def(py::init([](const te::ParameterList* config, std::optional<std::pair<int, int>> size,
                         std::optional<std::int64_t> frames, py::kwargs overrides) {
                 te::ParameterList base = config ? *config : te::ParameterList();
                 base.set("input.mode", te::Value("synthetic"), {"SyntheticSource", 0, 0});
                 if (size) {
                     overrides["width"] = size->first;
                     overrides["height"] = size->second;
                 }
                 if (frames)
                     overrides["frames"] = *frames;
                 const te::ParameterList pl =
                     resolveConfig(&base, "input.synthetic.", overrides, kSyntheticKeywords);
                 const te::InputOptions o = inputOf(pl);
                 try {
                     return openSource<PySynthetic>(o);
                 } catch (const te::Error& e) {
                     throw ConfigError(e.what());
                 }
             }),
             py::arg("config") = py::none(), py::kw_only(), py::arg("size") = py::none(),
             py::arg("frames") = py::none())
        .def_property_readonly(
            "camera", [](PySynthetic& s) { return s.synthetic->scene().camera(); },
            "The exact Camera the frames are rendered with.")
        .def(
            "__getitem__",
            [](PySynthetic& s, std::int64_t i) {
                if (i < 0)
                    throw py::index_error("SyntheticSource: negative frame index");
                te::Frame f;
                {
                    py::gil_scoped_release released;
                    s.synthetic->scene().render(i, f);
                }
                return f;
            },
            py::arg("index"), "Frame `index` of the trajectory, rendered now (any order).")
        .def(
            "ground_truth",
            [](PySynthetic& s, std::int64_t i) {
                te::SyntheticScene& scene = s.synthetic->scene();
                return scene.groundTruth(scene.cameraPose(i));
            },
            py::arg("index"), "The ground truth of frame `index`, without rendering it.");

    m.def(
        "open_source",
        [](const te::ParameterList* config, py::kwargs overrides) {
            const te::ParameterList pl = resolveConfig(config, "input.", overrides, {});
            const te::InputOptions o = inputOf(pl);
            return openSource(o);
        },
        py::arg("config") = py::none(),
        R"doc(The source a configuration's input group names (camera, video, image,
synthetic); keyword overrides name keys of `input`, `_` for `.`.)doc");

    m.def(
        "ImageListSource",
        [](const py::object& files, bool loop, bool repeat, double fps, const std::string& format,
           const std::string& onError) {
            te::InputOptions o;
            o.mode = te::InputOptions::Mode::Image;
            o.imageList = pathList(files);
            o.loop = loop;
            o.imageRepeat = repeat;
            o.fps = fps;
            o.pixelFormat = formatOf(format);
            o.onError = onErrorOf(onError);
            return openSource(o);
        },
        py::arg("files"), py::kw_only(), py::arg("loop") = false, py::arg("repeat") = false,
        py::arg("fps") = 30.0, py::arg("format") = "bgr", py::arg("on_error") = "error",
        R"doc(Image files as a FrameSource (media_time = index / fps). thirdeye.Error
for a missing or unreadable file (on_error="skip": a warning, the next image).)doc");

    m.def(
        "VideoSource",
        [](const py::object& file, bool loop, const std::string& format,
           const std::string& onError) {
            te::InputOptions o;
            o.mode = te::InputOptions::Mode::Video;
            o.videoFile = toValue(file).asString();
            o.loop = loop;
            o.pixelFormat = formatOf(format);
            o.onError = onErrorOf(onError);
            return openSource(o);
        },
        py::arg("file"), py::kw_only(), py::arg("loop") = false, py::arg("format") = "bgr",
        py::arg("on_error") = "error", "A video file as a FrameSource (seekable).");

    m.def(
        "CameraSource",
        [](int index, std::pair<int, int> size, double fps, const std::string& format,
           double timeout) {
            te::InputOptions o;
            o.mode = te::InputOptions::Mode::Camera;
            o.cameraIndex = index;
            o.size = cv::Size(size.first, size.second);
            o.fps = fps;
            o.pixelFormat = formatOf(format);
            o.cameraTimeout = timeout;
            return openSource(o);
        },
        py::arg("index") = 0, py::kw_only(), py::arg("size") = std::pair<int, int>(1920, 1080),
        py::arg("fps") = 30.0, py::arg("format") = "bgr", py::arg("timeout") = 2.0,
        "A live camera (V4L2 through OpenCV) as a FrameSource; the newest frame wins.");

    // Calibration.
    py::class_<te::ViewReport>(m, "CalibrationView", "What became of one calibration view.")
        .def_readonly("name", &te::ViewReport::name)
        .def_property_readonly(
            "status", [](const te::ViewReport& v) { return std::string(te::toString(v.status)); })
        .def_readonly("reason", &te::ViewReport::reason)
        .def_readonly("corners", &te::ViewReport::corners)
        .def_readonly("edge_width", &te::ViewReport::edgeWidth)
        .def_readonly("error", &te::ViewReport::error, "RMS px in the final fit, -1 if unused.")
        .def_property_readonly("used", &te::ViewReport::used);

    py::class_<te::CalibrationResult>(m, "CalibrationResult", "A fitted camera and its report.")
        .def_readonly("camera", &te::CalibrationResult::camera)
        .def_readonly("rms", &te::CalibrationResult::rms, "px over all corners of the used views.")
        .def_readonly("views", &te::CalibrationResult::views)
        .def_readonly("used_views", &te::CalibrationResult::usedViews)
        .def_readonly("fits", &te::CalibrationResult::fits)
        .def_readonly("calibration_time", &te::CalibrationResult::calibrationTime);

    m.def(
        "calibrate",
        [](const py::object& images, const std::string& pattern, std::pair<int, int> size,
           double squareSize, double markerSize, const std::string& dictionary,
           std::optional<std::string> output, double maxEdgeWidth, int minViews) {
            te::CalibratorOptions co;
            if (pattern == "chessboard")
                co.pattern.type = te::PatternType::Chessboard;
            else if (pattern == "charuco")
                co.pattern.type = te::PatternType::Charuco;
            else
                throw py::value_error(
                    "calibrate: pattern must be 'chessboard' or 'charuco', not '" + pattern + "'");
            co.pattern.size = cv::Size(size.first, size.second);
            co.pattern.squareSize = squareSize;
            co.pattern.markerSize = markerSize;
            co.pattern.dictionary = dictionary;
            co.maxEdgeWidth = maxEdgeWidth;
            co.minViews = minViews;
            if (output) {
                te::CalibrationJob job;
                job.input.images = pathList(images);
                job.calibrator = co;
                job.output = *output;
                py::gil_scoped_release released;
                return te::runCalibration(job);
            }
            // Paths (files, globs, folders) and arrays, in order.
            std::vector<std::pair<std::string, cv::Mat>> views;
            std::vector<std::string> specs;
            auto flush = [&] {
                if (specs.empty())
                    return;
                for (const auto& p : te::listImages(specs))
                    views.emplace_back(p.string(), cv::Mat());
                specs.clear();
            };
            int arrays = 0;
            for (py::handle h : (py::isinstance<py::str>(images) ? py::list(py::make_tuple(images))
                                                                 : py::list(images))) {
                if (py::isinstance<py::array>(h)) {
                    flush();
                    views.emplace_back(
                        "array " + std::to_string(arrays++),
                        arrayToMat(py::reinterpret_borrow<py::array>(h), "calibrate"));
                } else {
                    specs.push_back(toValue(h).asString());
                }
            }
            flush();
            py::gil_scoped_release released;
            te::Calibrator cal(co);
            for (auto& [name, mat] : views) {
                if (mat.empty()) {
                    cv::Mat img = cv::imread(name, cv::IMREAD_COLOR);
                    if (img.empty())
                        cal.addUnreadable(name, "cannot be decoded as an image");
                    else
                        cal.addView(img, name);
                } else {
                    cal.addView(mat, name);
                }
            }
            return cal.calibrate();
        },
        py::arg("images"), py::kw_only(), py::arg("pattern") = "chessboard",
        py::arg("size") = std::pair<int, int>(9, 6), py::arg("square_size") = 0.025,
        py::arg("marker_size") = 0.02, py::arg("dictionary") = "DICT_6X6_250",
        py::arg("output") = py::none(), py::arg("max_edge_width") = 4.0, py::arg("min_views") = 3,
        R"doc(Calibrates a camera from views of a chessboard (size = inner corners) or a
ChArUco board (size = squares). `images`: files, globs, folders and uint8
arrays (grey or BGR). With `output` (.yml/.xml/.json) the camera file and its
coverage picture are written, as `thirdeye calibrate` does. thirdeye.Error
when too few views are usable (the message says why views were rejected).)doc");

    // Printable sheets (thirdeye.markers re-exports these).
    m.def(
        "_write_marker_sheet",
        [](const std::string& path, const std::string& ids, const std::string& family, double side,
           const std::string& paper, bool landscape, const std::string& quietZone, bool labels,
           double dpi) {
            te::SheetOptions o;
            o.family = family;
            o.ids = te::parseIdList(ids);
            o.markerSide = side;
            o.paper = te::paperSize(paper);
            o.landscape = landscape;
            o.quietZone = te::parseQuietZone(quietZone);
            o.labels = labels;
            const te::SheetLayout layout = te::layoutMarkerSheet(o);
            std::vector<std::string> out;
            for (const auto& f : te::writeSheet(layout, path, dpi))
                out.push_back(f.string());
            return out;
        },
        py::arg("path"), py::arg("ids"), py::arg("family"), py::arg("marker_side"),
        py::arg("paper"), py::arg("landscape"), py::arg("quiet_zone"), py::arg("labels"),
        py::arg("dpi"));
    m.def(
        "_write_board_sheet",
        [](const std::string& path, const std::string& kind, const std::string& dictionary,
           std::pair<int, int> size, double markerSide, double separation, double squareSide,
           int firstId, const std::string& paper, double dpi) {
            te::BoardSheetOptions o;
            if (kind == "grid")
                o.kind = te::SheetBoardKind::Grid;
            else if (kind == "charuco")
                o.kind = te::SheetBoardKind::Charuco;
            else if (kind == "chessboard")
                o.kind = te::SheetBoardKind::Chessboard;
            else
                throw py::value_error(
                    "write_board: kind must be grid, charuco or chessboard, not '" + kind + "'");
            o.dictionary = dictionary;
            o.columns = size.first;
            o.rows = size.second;
            o.markerSide = markerSide;
            o.separation = separation;
            o.squareSide = squareSide;
            o.firstId = firstId;
            o.paper = te::paperSize(paper);
            const te::SheetLayout layout = te::layoutBoardSheet(o);
            std::vector<std::string> out;
            for (const auto& f : te::writeSheet(layout, path, dpi))
                out.push_back(f.string());
            return out;
        },
        py::arg("path"), py::arg("kind"), py::arg("dictionary"), py::arg("size"),
        py::arg("marker_side"), py::arg("separation"), py::arg("square_side"), py::arg("first_id"),
        py::arg("paper"), py::arg("dpi"));
}

} // namespace tepy
