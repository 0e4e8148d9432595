#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/input/CameraSource.hpp>
#include <thirdeye/input/ImageListSource.hpp>
#include <thirdeye/input/InputOptions.hpp>
#include <thirdeye/input/PrefetchSource.hpp>
#include <thirdeye/input/SyntheticSource.hpp>
#include <thirdeye/input/VideoSource.hpp>
#include <thirdeye/markers/Dictionary.hpp>

namespace te {

const char* toString(InputOptions::Mode mode) {
    switch (mode) {
    case InputOptions::Mode::Camera:
        return "camera";
    case InputOptions::Mode::Video:
        return "video";
    case InputOptions::Mode::Image:
        return "image";
    case InputOptions::Mode::Synthetic:
        return "synthetic";
    }
    return "?";
}

void declareInputParameters(Schema& s) {
    const InputOptions d;
    const SyntheticOptions& sy = d.synthetic;
    const SyntheticTrajectory& tr = sy.trajectory;
    const SyntheticDegradations& dg = sy.degrade;

    s.group("input", "Where frames come from (thesis §5.2.5, Program 6); docs/input.md");
    s.add("input.mode", toString(d.mode), "Frame source")
        .oneOf({"camera", "video", "image", "synthetic"});
    s.add("input.cameraindex", d.cameraIndex, "Camera: which one (/dev/video<index>)").range(0, 63);
    s.group("input.size", "Frame size: requested from the camera, rendered by the synthetic scene "
                          "(video and image files keep their own)");
    s.add("input.size.width", d.size.width, "Width").range(16, 16384).unit("px");
    s.add("input.size.height", d.size.height, "Height").range(16, 16384).unit("px");
    s.add("input.fps", d.fps,
          "Camera: requested frame rate; synthetic scene and image lists: the nominal rate of "
          "their media timestamps (videos report their own)")
        .range(0.1, 1000)
        .unit("frames/s");
    s.add("input.videofile", d.videoFile, "Video: the file to play (any format FFmpeg reads)");
    s.addList("input.imagelist", ValueType::String, {},
              "Image: the files to show, in order (JPEG, PNG, ...)");
    s.add("input.loop", d.loop,
          "Video, image list, synthetic: start again after the last frame "
          "(else the stream ends)");
    s.add("input.onerror", "error",
          "Bad input (corrupt image, empty frame): stop with an error, or warn and skip it")
        .oneOf({"error", "skip"});
    s.add("input.pixelformat", toString(d.pixelFormat), "Pixel format frames are delivered in")
        .oneOf({"bgr", "rgb", "bgra", "rgba", "gray", "nv21", "nv12", "i420", "yuyv"});
    s.add("input.prefetch", d.prefetch,
          "Video, image list, synthetic: read the next frame on a thread while this one is used");
    s.add("input.imagerepeat", d.imageRepeat,
          "Image list: deliver the current image until next/previous switches it (still-image "
          "mode) instead of one image per frame");
    s.add("input.cameratimeout", d.cameraTimeout,
          "Camera: seconds without a frame before the camera counts as stopped")
        .range(0.05, 600)
        .unit("s");

    s.group("input.synthetic", "The synthetic scene: a table with printed markers and a moving "
                               "camera, with exact ground truth (docs/input.md)");
    s.add("input.synthetic.seed", std::int64_t(sy.seed), "Seed of texture, noise and sweep poses")
        .range(0, 2147483647.0);
    s.add("input.synthetic.frames", d.syntheticFrames, "Frames in the stream (0 = endless)")
        .atLeast(0);
    s.add("input.synthetic.dictionary", sy.dictionary, "ArUco dictionary of the markers")
        .oneOf(arucoDictionaryNames());
    s.addList("input.synthetic.ids", ValueType::Int, {Value(0), Value(1)},
              "Marker ids on the table")
        .range(0, 999);
    s.add("input.synthetic.markersize", sy.markerSize, "Side of each marker's black square")
        .range(0.001, 10)
        .unit("m");
    s.add("input.synthetic.quietzone", sy.quietZone,
          "White margin around each marker, as a fraction of markersize")
        .range(0, 2);
    s.add("input.synthetic.layout", "grid",
          "grid: rows of markers centred on the table; positions: as listed in 'positions'")
        .oneOf({"grid", "positions"});
    s.add("input.synthetic.columns", sy.columns, "Grid: markers per row (0 = about square)")
        .range(0, 1000);
    s.add("input.synthetic.spacing", sy.spacing,
          "Grid: distance between marker centres (0 = 1.5 x the printed sheet)")
        .atLeast(0)
        .unit("m");
    s.addList("input.synthetic.positions", ValueType::Float, {},
              "Positions layout: x, y (m, from the table centre) and rotation (deg) per marker");
    s.add("input.synthetic.table.width", sy.tableWidth, "Table size along x")
        .range(0.01, 100)
        .unit("m");
    s.add("input.synthetic.table.height", sy.tableHeight, "Table size along y")
        .range(0.01, 100)
        .unit("m");
    s.add("input.synthetic.table.texture", "wood", "Table surface").oneOf({"wood", "plain"});
    s.add("input.synthetic.camera.fov", sy.fov,
          "Horizontal field of view of the pinhole camera (when no calibration file)")
        .range(1, 170)
        .unit("deg");
    s.add("input.synthetic.camera.calibrationfile", sy.calibrationFile,
          "OpenCV YAML/XML with camera_matrix and distortion_coefficients (scaled to input.size)");
    s.addList("input.synthetic.camera.distortion", ValueType::Float, {},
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
    s.add("input.synthetic.trajectory.mode", "orbit",
          "static: fixed view; orbit: around the table; sweep: a random view of one marker per "
          "frame within the angle and width ranges")
        .oneOf({"static", "orbit", "sweep"});
    s.add("input.synthetic.trajectory.distance", tr.distance,
          "Static, orbit: camera to table centre")
        .range(0.01, 100)
        .unit("m");
    s.add("input.synthetic.trajectory.elevation", tr.elevation,
          "Static: angle above the table (90 = straight down)")
        .range(1, 90)
        .unit("deg");
    s.add("input.synthetic.trajectory.azimuth", tr.azimuth,
          "Static: angle around the table normal from +x (-90 = front view)")
        .range(-360, 360)
        .unit("deg");
    s.add("input.synthetic.trajectory.roll", tr.roll, "Static, orbit: roll about the optical axis")
        .range(-360, 360)
        .unit("deg");
    s.add("input.synthetic.trajectory.azimuthmin", tr.azimuthMin, "Orbit: azimuth range start")
        .range(-360, 360)
        .unit("deg");
    s.add("input.synthetic.trajectory.azimuthmax", tr.azimuthMax, "Orbit: azimuth range end")
        .range(-360, 360)
        .unit("deg");
    s.add("input.synthetic.trajectory.elevationmin", tr.elevationMin, "Orbit: lowest elevation")
        .range(1, 90)
        .unit("deg");
    s.add("input.synthetic.trajectory.elevationmax", tr.elevationMax, "Orbit: highest elevation")
        .range(1, 90)
        .unit("deg");
    s.add("input.synthetic.trajectory.period", tr.period,
          "Orbit: frames for one sweep of the azimuth range and back")
        .range(2, 1e9)
        .unit("frames");
    s.add("input.synthetic.trajectory.anglemin", tr.angleMin,
          "Sweep: smallest angle between marker normal and view ray")
        .range(0, 88)
        .unit("deg");
    s.add("input.synthetic.trajectory.anglemax", tr.angleMax, "Sweep: largest viewing angle")
        .range(0, 88)
        .unit("deg");
    s.add("input.synthetic.trajectory.widthmin", tr.widthMin,
          "Sweep: smallest apparent marker width (fx * markersize / distance)")
        .range(2, 100000)
        .unit("px");
    s.add("input.synthetic.trajectory.widthmax", tr.widthMax, "Sweep: largest apparent width")
        .range(2, 100000)
        .unit("px");
    s.add("input.synthetic.trajectory.margin", tr.margin,
          "Sweep: space kept between the marker's corners and the image border")
        .range(0, 10000)
        .unit("px");
    s.add("input.synthetic.supersample", sy.supersample,
          "Marker samples per pixel along each axis (anti-aliasing)")
        .range(1, 4);
    s.group("input.synthetic.degrade", "Image degradations; each is off at 0");
    s.add("input.synthetic.degrade.noise", dg.noise, "Gaussian noise sigma")
        .range(0, 100)
        .unit("grey levels");
    s.add("input.synthetic.degrade.motionblur", dg.motionBlur, "Linear motion blur length")
        .range(0, 500)
        .unit("px");
    s.add("input.synthetic.degrade.motionblurangle", dg.motionBlurAngle,
          "Motion blur direction from the image x axis")
        .range(-360, 360)
        .unit("deg");
    s.add("input.synthetic.degrade.defocus", dg.defocus, "Defocus (disk) blur radius")
        .range(0, 100)
        .unit("px");
    s.add("input.synthetic.degrade.exposure", dg.exposure, "Exposure change (+1 = twice as bright)")
        .range(-8, 8)
        .unit("EV");
    s.add("input.synthetic.degrade.gradient", dg.gradient,
          "Lighting gradient: gain from 1-g to 1+g across the image")
        .range(0, 0.95);
    s.add("input.synthetic.degrade.gradientangle", dg.gradientAngle,
          "Direction the light increases, from the image x axis")
        .range(-360, 360)
        .unit("deg");
    s.add("input.synthetic.degrade.jpegquality", dg.jpegQuality,
          "JPEG compression round trip at this quality (0 = off)")
        .range(0, 100);
}

InputOptions inputOptions(const ParameterList& pl) {
    InputOptions o;
    const std::string mode = pl.get<std::string>("input.mode");
    if (mode == "camera")
        o.mode = InputOptions::Mode::Camera;
    else if (mode == "video")
        o.mode = InputOptions::Mode::Video;
    else if (mode == "image")
        o.mode = InputOptions::Mode::Image;
    else if (mode == "synthetic")
        o.mode = InputOptions::Mode::Synthetic;
    else
        throw Error(pl.locationOf("input.mode").str() + ": input.mode: unknown mode '" + mode +
                    "'; valid: camera, video, image, synthetic");
    o.cameraIndex = pl.get<int>("input.cameraindex");
    o.size = {pl.get<int>("input.size.width"), pl.get<int>("input.size.height")};
    o.fps = pl.get<double>("input.fps");
    o.videoFile = pl.get<std::string>("input.videofile");
    o.imageList = pl.get<std::vector<std::string>>("input.imagelist");
    o.loop = pl.get<bool>("input.loop");
    o.onError = pl.get<std::string>("input.onerror") == "skip" ? OnError::Skip : OnError::Error;
    o.pixelFormat = pixelFormatFromString(pl.get<std::string>("input.pixelformat"));
    o.prefetch = pl.get<bool>("input.prefetch");
    o.imageRepeat = pl.get<bool>("input.imagerepeat");
    o.cameraTimeout = pl.get<double>("input.cameratimeout");

    SyntheticOptions& s = o.synthetic;
    const std::string k = "input.synthetic.";
    s.size = o.size;
    s.fps = o.fps;
    s.pixelFormat = o.pixelFormat;
    s.seed = std::uint64_t(pl.get<std::int64_t>(k + "seed"));
    o.syntheticFrames = pl.get<std::int64_t>(k + "frames");
    s.dictionary = pl.get<std::string>(k + "dictionary");
    s.ids = pl.get<std::vector<int>>(k + "ids");
    s.markerSize = pl.get<double>(k + "markersize");
    s.quietZone = pl.get<double>(k + "quietzone");
    s.layout = pl.get<std::string>(k + "layout") == "positions"
                   ? SyntheticOptions::Layout::Positions
                   : SyntheticOptions::Layout::Grid;
    s.columns = pl.get<int>(k + "columns");
    s.spacing = pl.get<double>(k + "spacing");
    s.positions = pl.get<std::vector<double>>(k + "positions");
    s.tableWidth = pl.get<double>(k + "table.width");
    s.tableHeight = pl.get<double>(k + "table.height");
    s.texture = pl.get<std::string>(k + "table.texture") == "plain"
                    ? SyntheticOptions::Texture::Plain
                    : SyntheticOptions::Texture::Wood;
    s.fov = pl.get<double>(k + "camera.fov");
    s.calibrationFile = pl.get<std::string>(k + "camera.calibrationfile");
    s.distortion = pl.get<std::vector<double>>(k + "camera.distortion");

    SyntheticTrajectory& t = s.trajectory;
    const std::string tm = pl.get<std::string>(k + "trajectory.mode");
    t.mode = tm == "static"  ? SyntheticTrajectory::Mode::Static
             : tm == "sweep" ? SyntheticTrajectory::Mode::Sweep
                             : SyntheticTrajectory::Mode::Orbit;
    t.distance = pl.get<double>(k + "trajectory.distance");
    t.elevation = pl.get<double>(k + "trajectory.elevation");
    t.azimuth = pl.get<double>(k + "trajectory.azimuth");
    t.roll = pl.get<double>(k + "trajectory.roll");
    t.azimuthMin = pl.get<double>(k + "trajectory.azimuthmin");
    t.azimuthMax = pl.get<double>(k + "trajectory.azimuthmax");
    t.elevationMin = pl.get<double>(k + "trajectory.elevationmin");
    t.elevationMax = pl.get<double>(k + "trajectory.elevationmax");
    t.period = pl.get<int>(k + "trajectory.period");
    t.angleMin = pl.get<double>(k + "trajectory.anglemin");
    t.angleMax = pl.get<double>(k + "trajectory.anglemax");
    t.widthMin = pl.get<double>(k + "trajectory.widthmin");
    t.widthMax = pl.get<double>(k + "trajectory.widthmax");
    t.margin = pl.get<double>(k + "trajectory.margin");
    s.supersample = pl.get<int>(k + "supersample");

    SyntheticDegradations& g = s.degrade;
    g.noise = pl.get<double>(k + "degrade.noise");
    g.motionBlur = pl.get<double>(k + "degrade.motionblur");
    g.motionBlurAngle = pl.get<double>(k + "degrade.motionblurangle");
    g.defocus = pl.get<double>(k + "degrade.defocus");
    g.exposure = pl.get<double>(k + "degrade.exposure");
    g.gradient = pl.get<double>(k + "degrade.gradient");
    g.gradientAngle = pl.get<double>(k + "degrade.gradientangle");
    g.jpegQuality = pl.get<int>(k + "degrade.jpegquality");
    return o;
}

std::unique_ptr<FrameSource> makeFrameSource(const InputOptions& o) {
    std::unique_ptr<FrameSource> source;
    switch (o.mode) {
    case InputOptions::Mode::Camera:
        source = std::make_unique<CameraSource>(
            CameraOptions{o.cameraIndex, o.size, o.fps, o.cameraTimeout, o.onError});
        break;
    case InputOptions::Mode::Video:
        source = std::make_unique<VideoSource>(VideoOptions{o.videoFile, o.loop, o.onError});
        break;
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
    // A camera already captures on its own thread.
    if (o.prefetch && o.mode != InputOptions::Mode::Camera)
        source = std::make_unique<PrefetchSource>(std::move(source));
    return source;
}

} // namespace te
