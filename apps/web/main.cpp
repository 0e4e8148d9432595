// thirdeye-web: the demos of apps/demos in the browser. The page
// (apps/web/site/thirdeye.js) starts it with arguments made from its URL:
//
//   --demo shadow [--config /configs/shadow.plf]... [--set key=value]...
//   [--calibration /calibration/file.yml --calibration-url URL] [--camera]
//   [--variant simd-mt]
//
// The configuration is read as on the desktop (the demo's schema, the .plf
// files, then the overrides, with the same validation and error text as
// `--set`); then App::setup(), and App::step() from the animation loop.
// A te::Error goes to the page's error element (te::webReportError).
// window.thirdeye reads markers and timings through the exports below.
#include "Demos.hpp"
#include "TrackingThreads.hpp"
#include "WebBench.hpp"

#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <thirdeye/app/App.hpp>
#include <thirdeye/config/Value.hpp>
#include <thirdeye/core/CameraModel.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/core/Stats.hpp>
#include <thirdeye/input/InputOptions.hpp>
#include <thirdeye/platform/WebCamera.hpp>
#include <thirdeye/platform/WebPage.hpp>
#include <vector>

namespace {

struct WebArguments {
    std::string demo = "shadow";
    std::vector<std::string> configs, overrides;
    std::string calibration, calibrationUrl, variant, bench;
};

WebArguments parse(int argc, char** argv) {
    WebArguments a;
    bool demoGiven = false;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc)
                throw te::Error("thirdeye-web: " + arg + " needs a value");
            return argv[++i];
        };
        if (arg == "--demo")
            a.demo = value(), demoGiven = true;
        else if (arg == "--config")
            a.configs.push_back(value());
        else if (arg == "--set")
            a.overrides.push_back(value());
        else if (arg == "--calibration")
            a.calibration = value();
        else if (arg == "--calibration-url")
            a.calibrationUrl = value();
        else if (arg == "--variant")
            a.variant = value();
        else if (arg == "--bench")
            a.bench = value();
        else
            throw te::Error("thirdeye-web: unknown argument '" + arg + "'");
    }
    if (a.configs.empty() && a.bench.empty())
        a.configs.push_back("/configs/" + a.demo + ".plf");
    (void)demoGiven;
    return a;
}

// What window.thirdeye reads (one page, one program: the app lives until the
// page goes).
te::App* g_app = nullptr;
te::WebCameraSource* g_camera = nullptr;
std::string g_json;

// A JSON string (stage names are plain words; this only keeps the JSON
// valid). .plf values go through te::plfQuote instead.
std::string jsonString(const std::string& s) {
    std::string q = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\')
            q += '\\';
        q += c;
    }
    return q + "\"";
}

void runDemo(const WebArguments& a) {
    const te::demos::DemoInfo info = te::demos::find(a.demo);
    te::App* app = info.create().release(); // lives as long as the page
    for (const auto& c : a.configs)
        app->addConfigFile(c);
#if defined(__EMSCRIPTEN_PTHREADS__)
    // Cross-origin isolated (this variant): tracking on the pipeline's
    // pthread. Before the page's overrides, so ?set=app.pipeline=false wins.
    app->addOverride("app.pipeline=true");
#endif
    if (!a.calibration.empty()) {
        // A bad file must not stop the demo: say so, and keep tracker.fov's camera.
        const std::string name = a.calibrationUrl.empty() ? a.calibration : a.calibrationUrl;
        try {
            (void)te::CameraModel::fromFile(a.calibration);
            app->addOverride("tracker.calibrationfile=" + te::plfQuote(a.calibration));
        } catch (const te::Error& e) {
            te::webReportError("calibration '" + name + "': " + e.what() +
                                   "; using the generic camera from tracker.fov",
                               false);
        }
    }
    bool pipelineAsked = false;
    for (const auto& o : a.overrides) {
        app->addOverride(o);
        pipelineAsked = pipelineAsked || o.rfind("app.pipeline", 0) == 0;
    }
#if !defined(__EMSCRIPTEN_PTHREADS__)
    // No threads without cross-origin isolation: the tracker runs here.
    if (pipelineAsked)
        te::logWarning("app.pipeline: this page is not cross-origin isolated (no threads): "
                       "tracking runs on the page's thread");
    app->addOverride("app.pipeline=false");
#endif

    app->setSourceFactory([](const te::InputOptions& o) -> std::unique_ptr<te::FrameSource> {
        if (o.mode != te::InputOptions::Mode::Camera)
            return nullptr;
        auto cam = std::make_unique<te::WebCameraSource>(te::WebCameraOptions{"camera", o.fps});
        g_camera = cam.get();
        return cam;
    });
    app->setBackgroundSupplier([](const te::Frame& frame, te::Background& bg) {
        if (!g_camera)
            return false;
        cv::Size size;
        const unsigned texture = g_camera->textureFor(frame.index, size);
        if (!texture)
            return false;
        bg.showTexture(texture, size);
        return true;
    });
    te::web::setTrackingThreads(false); // setup() tracks the first frame here
    app->setup();
    te::web::setTrackingThreads(app->options().pipeline);
    g_app = app;
    te::webReportStatus("demo " + a.demo + (a.variant.empty() ? "" : " (" + a.variant + ")") +
                        ", input " + app->input().info().name);
    te::webReportReady();
    te::webRunMainLoop([app, lastStep = 0.0]() mutable {
        try {
            if (g_camera) {
                // A camera that ended keeps its last frame: paused (nothing
                // read or tracked), still drawn for the panel and resizes.
                if (g_camera->ended())
                    app->setPaused(true);
                if (app->paused()) {
                    // No capture while paused: the shown frame's texture
                    // stays. Redrawn at about the camera's rate.
                    const double now = te::nowSeconds();
                    if (now - lastStep < 1.0 / 30)
                        return true;
                    lastStep = now;
                } else if (!g_camera->capture()) {
                    // A camera frame drives a step: each frame is tracked
                    // once, and nothing waits for the camera (a hidden tab
                    // simply pauses).
                    return true;
                }
            }
            if (app->step())
                return true;
            app->finish();
            te::webReportStatus("stopped; reload the page to run again");
        } catch (const te::Error& e) {
            te::webReportError(e.what());
        }
        return false;
    });
}

} // namespace

extern "C" {

/// [{"id":7,"corners":[[x,y],[x,y],[x,y],[x,y]]},...] of the frame shown.
const char* te_web_markers_json() {
    std::ostringstream os;
    os.precision(9);
    os << '[';
    if (g_app) {
        bool first = true;
        for (const te::MarkerInfo& m : g_app->markers()) {
            os << (first ? "" : ",") << "{\"id\":" << m.id << ",\"corners\":[";
            for (int i = 0; i < 4; ++i)
                os << (i ? "," : "") << '[' << m.corners[i].x << ',' << m.corners[i].y << ']';
            os << "]}";
            first = false;
        }
    }
    os << ']';
    g_json = os.str();
    return g_json.c_str();
}

/// {"frames":N,"fps":F,"stages":{"tracking":{"median":..,"p95":..,"mean":..,"count":..},..},
///  "camera":{"jsMs":..,"captureMs":..}}
const char* te_web_stats_json() {
    std::ostringstream os;
    os.precision(6);
    os << '{';
    if (g_app) {
        os << "\"frames\":" << g_app->framesRendered() << ",\"fps\":" << g_app->fps()
           << ",\"stages\":{";
        bool first = true;
        for (const auto& s : g_app->stats().summary()) {
            os << (first ? "" : ",") << jsonString(s.name) << ":{\"median\":" << s.median
               << ",\"p95\":" << s.p95 << ",\"mean\":" << s.mean << ",\"count\":" << s.count << '}';
            first = false;
        }
        os << '}';
        if (g_camera)
            os << ",\"camera\":{\"jsMs\":" << g_camera->lastJsMs()
               << ",\"captureMs\":" << g_camera->lastCaptureMs() << '}';
    }
    os << '}';
    g_json = os.str();
    return g_json.c_str();
}

} // extern "C"

int main(int argc, char** argv) {
    try {
        const WebArguments a = parse(argc, argv);
        if (!a.bench.empty())
            te::web::runBench(a.bench);
        else
            runDemo(a);
    } catch (const te::Error& e) {
        te::webReportError(e.what());
        return 1;
    }
    return 0;
}
