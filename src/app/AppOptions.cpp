#include <thirdeye/app/AppOptions.hpp>

namespace te {

void declareAppParameters(Schema& s) {
    s.add("demo", "model", "Demo that `thirdeye run` starts (`thirdeye run --list-demos`)");
    s.group("screen", "Where frames are shown: a window, or headless rendering");
    s.add("screen.mode", "auto",
          "window, headless (EGL, no display needed), or auto: a window when DISPLAY or "
          "WAYLAND_DISPLAY is set")
        .oneOf({"auto", "window", "headless"});
    s.add("screen.width", 1280, "Window width").range(64, 16384).unit("px");
    s.add("screen.height", 720, "Window height").range(64, 16384).unit("px");
    s.add("screen.isfullscreen", false, "Full screen on the primary monitor (thesis Program 3)");
    s.add("screen.vsync", true, "Wait for the display's refresh when presenting");
    s.add("screen.resizable", true, "The window can be resized (the image keeps its aspect)");
    s.group("screen.egl", "Headless OpenGL through EGL");
    s.add("screen.egl.platform", "auto",
          "surfaceless (Mesa, no GPU needed), device (a GPU by index), default, or auto: "
          "surfaceless, then device, then default")
        .oneOf({"auto", "surfaceless", "device", "default"});
    s.add("screen.egl.device", 0, "EGL device index for platform = device").range(0, 64);
    s.add("screen.gldebug", false, "Ask for a debug OpenGL context");

    s.group("app", "The run loop");
    s.add("app.frames", 0, "Stop after this many frames (0 = when the input ends)").atLeast(0);
    s.add("app.fpslimit", 0.0, "Render at most this many frames per second (0 = no limit)")
        .range(0, 1000)
        .unit("fps");
    s.add("app.finishstages", true,
          "Wait for the GPU after uploading and after rendering, so each stage's time includes "
          "its GPU work (false: more overlap, less honest timings)");
    s.add("app.printstats", true, "Print the per-stage timing table at the end of a run");
    s.add("app.pipeline", false,
          "Read and track the next frame on a worker thread while the current one renders "
          "(same frames, same order, same poses; one frame of latency; no seeking)");

    s.group("output", "Files written while running (each to a temporary name, renamed when "
                      "complete)");
    s.add("output.video", "",
          "Video file of every rendered frame (.mp4, .avi, .mkv); empty = none");
    s.add("output.codec", "mp4v", "FOURCC of the video codec (4 characters, e.g. mp4v, MJPG)")
        .validate(
            [](const Value& v) -> std::optional<std::string> {
                if (v.asString().size() != 4)
                    return "must be exactly 4 characters";
                return std::nullopt;
            },
            "exactly 4 characters");
    s.add("output.fps", 0.0, "Frame rate of the video; 0 = the input's (30 when unknown)")
        .range(0, 1000)
        .unit("fps");
    s.add("output.images", "",
          "PNG sequence: a file pattern with one integer field, e.g. out/frame_%04d.png; empty = "
          "none")
        .validate(
            [](const Value& v) -> std::optional<std::string> {
                const std::string& p = v.asString();
                if (p.empty())
                    return std::nullopt;
                const auto pos = p.find('%');
                if (pos == std::string::npos || p.find('%', pos + 1) != std::string::npos ||
                    p.find('d', pos) == std::string::npos)
                    return "must contain exactly one integer field such as %04d";
                return std::nullopt;
            },
            "a pattern with one %d field");
    s.add("output.still", "", "PNG of the last rendered frame, written at the end; empty = none");
    s.add("output.screenshots", "screenshots", "Directory the S key saves screenshots to");
}

AppOptions appOptions(const ParameterList& pl) {
    AppOptions o;
    o.demo = pl.get<std::string>("demo");
    auto& c = o.context;
    c.mode = contextModeFromString(pl.get<std::string>("screen.mode"));
    c.window.width = pl.get<int>("screen.width");
    c.window.height = pl.get<int>("screen.height");
    c.window.title = pl.get<std::string>("windowtitle", "ThirdEye");
    c.window.fullscreen = pl.get<bool>("screen.isfullscreen");
    c.window.vsync = pl.get<bool>("screen.vsync");
    c.window.resizable = pl.get<bool>("screen.resizable");
    c.egl.platform = eglPlatformFromString(pl.get<std::string>("screen.egl.platform"));
    c.egl.device = pl.get<int>("screen.egl.device");
    c.debug = pl.get<bool>("screen.gldebug");
    o.frames = pl.get<std::int64_t>("app.frames");
    o.fpsLimit = pl.get<double>("app.fpslimit");
    o.finishStages = pl.get<bool>("app.finishstages");
    o.printStats = pl.get<bool>("app.printstats");
    o.pipeline = pl.get<bool>("app.pipeline");
    o.output.video = pl.get<std::string>("output.video");
    o.output.codec = pl.get<std::string>("output.codec");
    o.output.fps = pl.get<double>("output.fps");
    o.output.images = pl.get<std::string>("output.images");
    o.output.still = pl.get<std::string>("output.still");
    o.output.screenshots = pl.get<std::string>("output.screenshots");
    return o;
}

} // namespace te
