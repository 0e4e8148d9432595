#include <thirdeye/app/AppOptions.hpp>
#include <thirdeye/config/Binder.hpp>

namespace te {

void describe(Binder& b, AppOptions& o) {
    auto& c = o.context;
    b.field("windowtitle", &c.window.title, "Title of the window (thesis Program 3)");
    b.field("demo", &o.demo, "Demo that `thirdeye run` starts (`thirdeye run --list-demos`)");
    auto sc = b.group("screen", "Where frames are shown: a window, or headless rendering");
    sc.field("mode", &c.mode,
             "window, headless (EGL, no display needed), or auto: a window when DISPLAY or "
             "WAYLAND_DISPLAY is set");
    sc.field("width", &c.window.width, "Window width").range(64, 16384).unit("px");
    sc.field("height", &c.window.height, "Window height").range(64, 16384).unit("px");
    sc.field("isfullscreen", &c.window.fullscreen,
             "Full screen on the primary monitor (thesis Program 3)");
    sc.field("vsync", &c.window.vsync, "Wait for the display's refresh when presenting");
    sc.field("resizable", &c.window.resizable,
             "The window can be resized (the image keeps its aspect)");
    auto egl = sc.group("egl", "Headless OpenGL through EGL");
    egl.field("platform", &c.egl.platform,
              "surfaceless (Mesa, no GPU needed), device (a GPU by index), default, or auto: "
              "surfaceless, then device, then default");
    egl.field("device", &c.egl.device, "EGL device index for platform = device").range(0, 64);
    sc.field("gldebug", &c.debug, "Ask for a debug OpenGL context");

    auto app = b.group("app", "The run loop");
    app.field("frames", &o.frames, "Stop after this many frames (0 = when the input ends)")
        .atLeast(0);
    app.field("fpslimit", &o.fpsLimit, "Render at most this many frames per second (0 = no limit)")
        .range(0, 1000)
        .unit("fps");
    app.field("finishstages", &o.finishStages,
              "Wait for the GPU after uploading and after rendering, so each stage's time "
              "includes its GPU work (false: more overlap, less honest timings)");
    app.field("printstats", &o.printStats, "Print the per-stage timing table at the end of a run");
    app.field("pipeline", &o.pipeline,
              "Read and track the next frame on a worker thread while the current one renders "
              "(same frames, same order, same poses; one frame of latency; no seeking)");

    auto out = b.group("output", "Files written while running (each to a temporary name, "
                                 "renamed when complete)");
    out.field("video", &o.output.video,
              "Video file of every rendered frame (.mp4, .avi, .mkv; .y4m: uncompressed "
              "YUV4MPEG2, output.codec unused); empty = none");
    out.field("codec", &o.output.codec, "FOURCC of the video codec (4 characters, e.g. mp4v, MJPG)")
        .validate(
            [](const Value& v) -> std::optional<std::string> {
                if (v.asString().size() != 4)
                    return "must be exactly 4 characters";
                return std::nullopt;
            },
            "exactly 4 characters");
    out.field("fps", &o.output.fps, "Frame rate of the video; 0 = the input's (30 when unknown)")
        .range(0, 1000)
        .unit("fps");
    out.field("images", &o.output.images,
              "PNG sequence: a file pattern with one integer field, e.g. out/frame_%04d.png; "
              "empty = none")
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
    out.field("still", &o.output.still,
              "PNG of the last rendered frame, written at the end; empty = none");
    out.field("screenshots", &o.output.screenshots, "Directory the S key saves screenshots to");
}

void declareAppParameters(Schema& s) {
    declareOptions<AppOptions>(s);
}

AppOptions appOptions(const ParameterList& pl) {
    return readOptions<AppOptions>(pl);
}

} // namespace te
