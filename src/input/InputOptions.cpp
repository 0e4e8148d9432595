#include <thirdeye/config/Binder.hpp>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#if !defined(__EMSCRIPTEN__)
#include <thirdeye/input/CameraSource.hpp>
#endif
#include <thirdeye/input/ImageListSource.hpp>
#include <thirdeye/input/InputOptions.hpp>
#include <thirdeye/input/PrefetchSource.hpp>
#include <thirdeye/input/SyntheticSource.hpp>
#if !defined(__EMSCRIPTEN__)
#include <thirdeye/input/VideoSource.hpp>
#endif
#include <thirdeye/markers/Dictionary.hpp>

namespace te {

void describe(Binder& b, InputOptions& o) {
    SyntheticOptions& sy = o.synthetic;
    SyntheticTrajectory& tr = sy.trajectory;
    SyntheticDegradations& dg = sy.degrade;

    auto in = b.group("input", "Where frames come from (thesis §5.2.5, Program 6); docs/input.md");
    in.field("mode", &o.mode, "Frame source");
    in.field("cameraindex", &o.cameraIndex, "Camera: which one (/dev/video<index>)").range(0, 63);
    auto size = in.group("size", "Frame size: requested from the camera, rendered by the "
                                 "synthetic scene (video and image files keep their own)");
    size.field("width", &o.size.width, "Width").range(16, 16384).unit("px");
    size.field("height", &o.size.height, "Height").range(16, 16384).unit("px");
    in.field("fps", &o.fps,
             "Camera: requested frame rate; synthetic scene and image lists: the nominal rate of "
             "their media timestamps (videos report their own)")
        .range(0.1, 1000)
        .unit("frames/s");
    in.field("videofile", &o.videoFile, "Video: the file to play (any format FFmpeg reads)");
    in.field("imagelist", &o.imageList, "Image: the files to show, in order (JPEG, PNG, ...)");
    in.field("loop", &o.loop,
             "Video, image list, synthetic: start again after the last frame "
             "(else the stream ends)");
    in.field("onerror", &o.onError,
             "Bad input (corrupt image, empty frame): stop with an error, or warn and skip it");
    in.field("pixelformat", &o.pixelFormat, "Pixel format frames are delivered in");
    in.field("prefetch", &o.prefetch,
             "Video, image list, synthetic: read the next frame on a thread while this one is "
             "used");
    in.field("imagerepeat", &o.imageRepeat,
             "Image list: deliver the current image until next/previous switches it "
             "(still-image mode) instead of one image per frame");
    in.field("cameratimeout", &o.cameraTimeout,
             "Camera: seconds without a frame before the camera counts as stopped")
        .range(0.05, 600)
        .unit("s");

    auto s = in.group("synthetic", "The synthetic scene: a table with printed markers and a "
                                   "moving camera, with exact ground truth (docs/input.md)");
    s.field("seed", &sy.seed, "Seed of texture, noise and sweep poses").range(0, 2147483647.0);
    s.field("frames", &o.syntheticFrames, "Frames in the stream (0 = endless)").atLeast(0);
    s.field("dictionary", &sy.dictionary, "ArUco dictionary of the markers")
        .oneOf(arucoDictionaryNames());
    s.field("ids", &sy.ids, "Marker ids on the table").range(0, 999);
    s.field("markersize", &sy.markerSize, "Side of each marker's black square")
        .range(0.001, 10)
        .unit("m");
    s.field("quietzone", &sy.quietZone,
            "White margin around each marker, as a fraction of markersize")
        .range(0, 2);
    s.field("layout", &sy.layout,
            "grid: rows of markers centred on the table; positions: as listed in 'positions'");
    s.field("columns", &sy.columns, "Grid: markers per row (0 = about square)").range(0, 1000);
    s.field("spacing", &sy.spacing,
            "Grid: distance between marker centres (0 = 1.5 x the printed sheet)")
        .atLeast(0)
        .unit("m");
    s.field("positions", &sy.positions,
            "Positions layout: x, y (m, from the table centre) and rotation (deg) per marker");
    s.field("table.width", &sy.tableWidth, "Table size along x").range(0.01, 100).unit("m");
    s.field("table.height", &sy.tableHeight, "Table size along y").range(0.01, 100).unit("m");
    s.field("table.texture", &sy.texture, "Table surface");
    s.field("camera.fov", &sy.fov,
            "Horizontal field of view of the pinhole camera (when no calibration file)")
        .range(1, 170)
        .unit("deg");
    s.field("camera.calibrationfile", &sy.calibrationFile,
            "OpenCV YAML/XML with camera_matrix and distortion_coefficients (scaled to "
            "input.size)");
    s.field("camera.distortion", &sy.distortion,
            "Lens distortion k1 k2 p1 p2 [k3 [k4 k5 k6]] (replaces the calibration's; empty: "
            "the calibration's, or none)")
        .validate(
            [](const Value& v) -> std::optional<std::string> {
                const std::size_t n = v.isList() ? v.asList().size() : 1;
                if (n == 0 || n == 4 || n == 5 || n == 8)
                    return std::nullopt;
                return "needs 4, 5 or 8 coefficients, got " + std::to_string(n);
            },
            "0, 4, 5 or 8 coefficients");
    auto t = s.scope("trajectory");
    t.field("mode", &tr.mode,
            "static: fixed view; orbit: around the table; sweep: a random view of one marker per "
            "frame within the angle and width ranges");
    t.field("distance", &tr.distance, "Static, orbit: camera to table centre")
        .range(0.01, 100)
        .unit("m");
    t.field("elevation", &tr.elevation, "Static: angle above the table (90 = straight down)")
        .range(1, 90)
        .unit("deg");
    t.field("azimuth", &tr.azimuth,
            "Static: angle around the table normal from +x (-90 = front view)")
        .range(-360, 360)
        .unit("deg");
    t.field("roll", &tr.roll, "Static, orbit: roll about the optical axis")
        .range(-360, 360)
        .unit("deg");
    t.field("azimuthmin", &tr.azimuthMin, "Orbit: azimuth range start")
        .range(-360, 360)
        .unit("deg");
    t.field("azimuthmax", &tr.azimuthMax, "Orbit: azimuth range end").range(-360, 360).unit("deg");
    t.field("elevationmin", &tr.elevationMin, "Orbit: lowest elevation").range(1, 90).unit("deg");
    t.field("elevationmax", &tr.elevationMax, "Orbit: highest elevation").range(1, 90).unit("deg");
    t.field("period", &tr.period, "Orbit: frames for one sweep of the azimuth range and back")
        .range(2, 1e9)
        .unit("frames");
    t.field("anglemin", &tr.angleMin, "Sweep: smallest angle between marker normal and view ray")
        .range(0, 88)
        .unit("deg");
    t.field("anglemax", &tr.angleMax, "Sweep: largest viewing angle").range(0, 88).unit("deg");
    t.field("widthmin", &tr.widthMin,
            "Sweep: smallest apparent marker width (fx * markersize / distance)")
        .range(2, 100000)
        .unit("px");
    t.field("widthmax", &tr.widthMax, "Sweep: largest apparent width").range(2, 100000).unit("px");
    t.field("margin", &tr.margin,
            "Sweep: space kept between the marker's corners and the image border")
        .range(0, 10000)
        .unit("px");
    s.field("supersample", &sy.supersample,
            "Marker samples per pixel along each axis (anti-aliasing)")
        .range(1, 4);
    auto g = s.group("degrade", "Image degradations; each is off at 0");
    g.field("noise", &dg.noise, "Gaussian noise sigma").range(0, 100).unit("grey levels");
    g.field("motionblur", &dg.motionBlur, "Linear motion blur length").range(0, 500).unit("px");
    g.field("motionblurangle", &dg.motionBlurAngle, "Motion blur direction from the image x axis")
        .range(-360, 360)
        .unit("deg");
    g.field("defocus", &dg.defocus, "Defocus (disk) blur radius").range(0, 100).unit("px");
    g.field("exposure", &dg.exposure, "Exposure change (+1 = twice as bright)")
        .range(-8, 8)
        .unit("EV");
    g.field("gradient", &dg.gradient, "Lighting gradient: gain from 1-g to 1+g across the image")
        .range(0, 0.95);
    g.field("gradientangle", &dg.gradientAngle,
            "Direction the light increases, from the image x axis")
        .range(-360, 360)
        .unit("deg");
    g.field("jpegquality", &dg.jpegQuality, "JPEG compression round trip at this quality (0 = off)")
        .range(0, 100);

    // Caps on what a loader reads (te::Limits, docs/reliability.md); each
    // error that a cap causes names its key.
    Limits& l = o.limits;
    auto lim = b.group("limits", "Caps on what ThirdEye reads from a file before refusing it "
                                 "(hostile input; docs/reliability.md). A configuration file's "
                                 "own cap, 16 MiB, applies before any configuration is read: the "
                                 "environment variable THIRDEYE_MAX_CONFIG_BYTES raises it");
    lim.field("calibrationbytes", &l.calibrationBytes, "Size of a camera calibration file")
        .atLeast(1)
        .unit("bytes");
    lim.field("calibrationdepth", &l.calibrationDepth,
              "Nesting (maps, lists, XML elements) of a calibration file, checked before "
              "OpenCV's recursive parser reads it")
        .range(1, 1000);
    lim.field("modelbytes", &l.modelBytes, "Size of a model file and of each file it refers to")
        .atLeast(1)
        .unit("bytes");
    lim.field("modelvertices", &l.modelVertices,
              "Vertices of one model, glTF node instances expanded (indices: 3 times as many)")
        .atLeast(1);
    lim.field("modelinstances", &l.modelInstances,
              "glTF node instances (a node listed as a child twice counts twice)")
        .atLeast(1);
    lim.field("imagepixels", &l.imagePixels,
              "Pixels (width x height) an image declares, checked before it is decoded "
              "(OpenCV's decoders refuse more than 2^30)")
        .range(1, 1 << 30)
        .unit("px");
    lim.field("imagebytes", &l.imageBytes, "Size of an image file").atLeast(1).unit("bytes");
    lim.field("shaderbytes", &l.shaderBytes, "Size of a shader file under render.shaderdir")
        .atLeast(1)
        .unit("bytes");

    // The scene renders at the input's size, rate and format.
    if (b.reading()) {
        sy.size = o.size;
        sy.fps = o.fps;
        sy.pixelFormat = o.pixelFormat;
    }
}

void declareInputParameters(Schema& s) {
    declareOptions<InputOptions>(s);
}

InputOptions inputOptions(const ParameterList& pl) {
    return readOptions<InputOptions>(pl);
}

std::unique_ptr<FrameSource> makeFrameSource(const InputOptions& o) {
    std::unique_ptr<FrameSource> source;
    switch (o.mode) {
#if defined(__EMSCRIPTEN__)
    // The browser build has no OpenCV videoio (FFmpeg, V4L2).
    case InputOptions::Mode::Camera:
        throw Error("input.mode = camera: this build has no camera source (the browser's camera "
                    "is not available here); use input.mode = synthetic or image");
    case InputOptions::Mode::Video:
        throw Error("input.mode = video: the browser build cannot read video files ('" +
                    o.videoFile + "'); use input.mode = image or synthetic");
#else
    case InputOptions::Mode::Camera:
        source = std::make_unique<CameraSource>(
            CameraOptions{o.cameraIndex, o.size, o.fps, o.cameraTimeout, o.onError});
        break;
    case InputOptions::Mode::Video:
        source = std::make_unique<VideoSource>(VideoFileOptions{o.videoFile, o.loop, o.onError});
        break;
#endif
    case InputOptions::Mode::Image:
        source = std::make_unique<ImageListSource>(
            ImageListOptions{o.imageList, o.loop, o.imageRepeat, o.fps, o.onError});
        break;
    case InputOptions::Mode::Synthetic: {
        SyntheticOptions s = o.synthetic;
        s.size = o.size;
        s.fps = o.fps;
        s.pixelFormat = o.pixelFormat; // rendered straight into it
        source = std::make_unique<SyntheticSource>(s, o.syntheticFrames, o.loop);
        break;
    }
    }
    source->setOnError(o.onError);
    if (o.mode != InputOptions::Mode::Synthetic)
        source->setOutputFormat(o.pixelFormat);

    // A camera already captures on its own thread; a build without threads
    // (the browser's plain variant) reads on the caller's.
    bool canPrefetch = o.mode != InputOptions::Mode::Camera;
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
    if (o.prefetch)
        logWarning("input.prefetch: this build has no threads (the browser's plain variant); "
                   "frames are read on the caller's thread");
    canPrefetch = false;
#endif
    if (canPrefetch && o.prefetch)
        source = std::make_unique<PrefetchSource>(std::move(source));
    return source;
}

} // namespace te
