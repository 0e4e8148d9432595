#include "AppState.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <opencv2/imgproc.hpp>
#include <thirdeye/app/App.hpp>
#include <thirdeye/app/Parameters.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/input/InputOptions.hpp>
#include <thirdeye/input/PixelConversion.hpp>
#include <thirdeye/render/GlState.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>
#include <thread>

namespace te {

App::App() : d(std::make_unique<State>()) {}
App::~App() = default;

void App::setArguments(AppArguments args) {
    d->args = std::move(args);
}
void App::addConfigFile(const std::filesystem::path& file) {
    d->args.configFiles.push_back(file);
}
void App::addOverride(const std::string& assignment) {
    d->args.overrides.push_back(assignment);
}

void App::addInputHandler(InputHandler& handler) {
    d->inputHandlers.push_back(&handler);
}
void App::setStopFlag(const std::atomic<bool>* flag) {
    d->stopFlag = flag;
}
void App::setSourceFactory(SourceFactory factory) {
    d->sourceFactory = std::move(factory);
}
void App::setBackgroundSupplier(BackgroundSupplier supplier) {
    d->backgroundSupplier = std::move(supplier);
}
double App::fps() const {
    return d->fps;
}
void App::setFpsLimit(double fps) {
    d->minInterval = fps > 0 ? 1.0 / fps : 0.0;
}
void App::requestQuit() {
    d->quit = true;
}
void App::setPaused(bool paused) {
    d->paused = paused;
}
bool App::paused() const {
    return d->paused;
}
std::int64_t App::framesRendered() const {
    return d->framesRendered;
}
const ParameterList& App::config() const {
    return d->config;
}
const Schema& App::schema() const {
    return d->schema;
}
const AppOptions& App::options() const {
    return d->options;
}
Stats& App::stats() {
    return d->stats;
}
const Frame& App::frame() const {
    return *d->shown;
}
Tracker& App::tracker() {
    return *d->tracker;
}
const CameraModel& App::camera() const {
    return d->tracker->camera();
}
FrameSource& App::input() {
    return *d->source;
}
Background& App::background() {
    return *d->background;
}
GlContext& App::context() {
    return *d->context;
}
const RenderOptions& App::renderOptions() const {
    return d->render;
}
double App::lastUploadMs() const {
    return d->lastUploadMs;
}
cv::Size App::targetSize() const {
    return d->target ? d->target->size() : cv::Size();
}

Schema App::declaredSchema() {
    Schema s = frameworkSchema();
    // The input and tracker groups belong in frameworkSchema() (Parameters.cpp);
    // until their modules are listed there, the app adds them itself.
    if (!s.find("input.mode"))
        declareInputParameters(s);
    if (!s.find("tracker.backend"))
        declareTrackerParameters(s);
    declareParameters(s);
    return s;
}

void App::configure() {
    d->schema = declaredSchema();
    d->config = loadConfiguration(d->schema, d->args.configFiles, d->args.allOverrides());
    d->options = appOptions(d->config);
    d->render = te::renderOptions(d->config);
    setLimits(inputOptions(d->config).limits); // the caps every loader applies from here on
}

int App::run() {
    setup();
    while (step()) {
    }
    finish();
    return 0;
}

const std::vector<std::string>& App::pipelineStages() {
    static const std::vector<std::string> names = {
        "input",     "conversion", "tracking", "upload",        "background", "shadow pass",
        "main pass", "readback",   "present",  "pipeline wait", "frame"};
    return names;
}

void App::setup() {
    if (d->setUp)
        return;
    configure();
    d->input = d->stats.stage("input");
    d->conversion = d->stats.stage("conversion");
    d->tracking = d->stats.stage("tracking");
    d->upload = d->stats.stage("upload");
    d->renderStage = d->stats.stage("render");

    d->context = createGlContext(d->options.context);
    // Input handlers (a panel) see each event first; the app's own handlers
    // get what none of them used.
    auto taken = [this](auto&& use) {
        for (InputHandler* h : d->inputHandlers)
            if (use(*h))
                return true;
        return false;
    };
    d->context->setCallbacks({
        .key =
            [this, taken](Key k, KeyAction a, int mods) {
                if (!taken([&](InputHandler& h) { return h.key(k, a, mods); }))
                    onKey(k, a, mods);
            },
        .mouseButton =
            [this, taken](MouseButton b, bool p, double x, double y) {
                if (!taken([&](InputHandler& h) { return h.mouseButton(b, p); }))
                    onMouseButton(b, p, x, y);
            },
        .mouseMove =
            [this, taken](double x, double y) {
                if (!taken([&](InputHandler& h) { return h.mouseMove(x, y); }))
                    onMouseMove(x, y);
            },
        .scroll =
            [this, taken](double dx, double dy) {
                if (!taken([&](InputHandler& h) { return h.scroll(dx, dy); }))
                    onScroll(dx, dy);
            },
        .resize = {},
    });
    logInfo("OpenGL: " + d->context->info().renderer + ", " + d->context->info().version + " (" +
            d->context->info().platform + ")");

    const InputOptions inputOpts = inputOptions(d->config);
    if (d->sourceFactory)
        d->source = d->sourceFactory(inputOpts);
    if (!d->source)
        d->source = makeFrameSource(inputOpts);
    if (!readFrame()) {
        const SourceInfo info = d->source->info();
        throw Error("input: " + info.name + " delivered no frame" +
                    (d->source->error().empty() ? std::string() : ": " + d->source->error()));
    }
    d->pendingFrame = true;

    const TrackerOptions trackerOpts = trackerOptions(d->config);
    CameraModel camera = (trackerOpts.calibrationFile.empty() && d->frame.truth)
                             ? CameraModel(d->frame.truth->camera, "the synthetic input's camera")
                             : trackerCamera(trackerOpts);
    d->tracker = makeTracker(trackerOpts, camera);

    cv::Size size = d->frame.size;
    if (d->render.width > 0 || d->render.height > 0) {
        if (d->render.width == 0 || d->render.height == 0)
            throw Error("render.width and render.height: set both (or neither, to render at the "
                        "input's size " +
                        std::to_string(size.width) + "x" + std::to_string(size.height) + ")");
        size = {d->render.width, d->render.height};
    }
    d->target = std::make_unique<Framebuffer>(FramebufferOptions{
        .size = size, .depth = DepthAttachment::Renderbuffer, .samples = d->render.samples});
    d->background = std::make_unique<Background>(d->render.background);
    if (d->render.undistort) {
        const CameraModel scaled = camera.scaledTo(d->frame.size);
        if (scaled.hasDistortion()) {
            cv::Mat m1, m2;
            scaled.undistortMaps(m1, m2, CV_32FC1);
            d->background->setUndistortion(m1, m2);
        } else {
            logInfo("render.undistort: the camera (" + scaled.origin() +
                    ") has no distortion; drawing the image as it is");
        }
    }
    openOutputs();
    // Optional stages appear in the table only when they run.
    if (!d->sinks.empty()) {
        d->readback = d->stats.stage("readback");
        d->outputStage = d->stats.stage("output");
    }
    if (d->context->isWindow())
        d->present = d->stats.stage("present");
    if (d->options.pipeline)
        d->wait = d->stats.stage("pipeline wait");
    setFpsLimit(d->options.fpsLimit);
    d->setUp = true;
    d->startTime = nowSeconds();
    initialize();
}

void App::openOutputs() {
    const OutputOptions& o = d->options.output;
    if (!o.video.empty()) {
        double fps = o.fps;
        if (fps <= 0)
            fps = d->source->info().fps;
        d->sinks.push_back(openVideoSink(o.video, fps > 0 ? fps : 30, o.codec));
    }
    if (!o.images.empty())
        d->sinks.push_back(std::make_unique<ImageSequenceSink>(o.images));
    if (!o.still.empty())
        prepareOutputFile(o.still, "output.still");
}

bool App::readFrame() {
    ScopedTimer t(d->stats, d->input);
    if (d->source->read(d->frame))
        return true;
    if (d->source->state() == SourceState::Failed)
        throw Error("input: " + d->source->info().name + ": " + d->source->error());
    return false;
}

const std::vector<MarkerInfo>& App::markers() const {
    static const std::vector<MarkerInfo> none;
    return d->markers ? *d->markers : none;
}

bool App::step() {
    if (!d->setUp)
        throw Error("App::step() called before App::setup()");
    if (d->finished)
        return false;
    if (d->stopFlag && d->stopFlag->load()) {
        logInfo("interrupted: finishing the outputs");
        return false;
    }
    if (d->context->isWindow()) {
        d->context->pollEvents();
        if (d->context->shouldClose())
            return false;
    }
    if (d->quit)
        return false;
    if (d->options.frames > 0 && d->framesRendered >= d->options.frames)
        return false;

    if (d->minInterval > 0 && d->lastStep > 0) {
        const double wait = d->lastStep + d->minInterval - nowSeconds();
        if (wait > 0)
            std::this_thread::sleep_for(std::chrono::duration<double>(wait));
    }
    const double now = nowSeconds();
    const double elapsed = d->lastStep > 0 ? now - d->lastStep : 0.0;
    if (elapsed > 0)
        d->fps = d->fps > 0 ? 0.9 * d->fps + 0.1 / elapsed : 1.0 / elapsed;
    d->lastStep = now;

    bool fresh = false;
    if (d->pendingFrame) {
        fresh = true;
        d->pendingFrame = false;
    } else if (d->seek != 0 || (!d->paused && !d->inputEnded)) {
        if (d->seek != 0 && d->options.pipeline) {
            logWarning("app.pipeline: the frames ahead are already read; cannot go to another "
                       "frame (set app.pipeline = false to browse)");
            d->seek = 0;
        } else if (d->seek != 0) {
            if (d->seek > 0)
                d->source->next();
            else
                d->source->previous();
            d->seek = 0;
            d->inputEnded = false;
        }
        if (d->options.pipeline) {
            if (!nextPipelined())
                return false;
        } else if (readFrame()) {
            fresh = true;
        } else if (!d->context->isWindow()) {
            return false;
        } else {
            handleEnd();
        }
    }
    if (fresh) {
        ScopedTimer t(d->stats, d->tracking);
        d->markers = &d->tracker->findMarkers(d->frame);
    }
    d->imageValid = false;
    d->outputValid = false;

    d->target->bind();
    gl::clear(d->render.clearColor, true);
    gl::setViewport(imageViewport());
    d->insideRender = 0;
    const double r0 = nowSeconds();
    render(elapsed);
    if (d->options.finishStages)
        gl::finish();
    d->stats.add(d->renderStage, std::max(0.0, (nowSeconds() - r0) * 1e3 - d->insideRender));
    if (!d->render.shaderDirectory.empty() && now - d->reloadTime > 0.5) {
        d->background->reloadShaders();
        d->reloadTime = now;
    }

    if (!d->sinks.empty() || d->screenshot) {
        if (d->sinks.empty()) { // a screenshot only: the stages appear now
            d->readback = d->stats.stage("readback");
            d->outputStage = d->stats.stage("output");
        }
        {
            ScopedTimer t(d->stats, d->readback);
            d->target->read(d->output);
            d->outputValid = true;
        }
        {
            ScopedTimer t(d->stats, d->outputStage);
            for (auto& s : d->sinks)
                s->write(d->output);
        }
        if (d->screenshot)
            saveScreenshot(d->output);
    }
    present();
    ++d->framesRendered;
    if (d->context->isWindow() && now - d->titleTime > 1.0) {
        char title[64];
        std::snprintf(title, sizeof title, " - %.1f fps", d->fps);
        d->context->setTitle(d->options.context.window.title + title +
                             (d->paused ? " (paused)" : ""));
        d->titleTime = now;
    }
    return true;
}

bool App::nextPipelined() {
    // The first frame was read and tracked here in setup()/step(); starting
    // the worker afterwards hands it the tracker with that state.
    if (!d->pipeline)
        d->pipeline = std::make_unique<FramePipeline>(*d->source, *d->tracker, 2);
    const double t0 = nowSeconds();
    // A live source (the browser camera, fed by this very thread) must not
    // be waited for: until the worker has the next frame tracked, the
    // current one is drawn again.
    const FramePipeline::Item* ready =
        d->source->info().live ? d->pipeline->tryNext() : &d->pipeline->next();
    d->stats.add(d->wait, (nowSeconds() - t0) * 1e3);
    if (!ready)
        return true;
    const FramePipeline::Item& it = *ready;
    if (it.end) {
        if (!it.error.empty())
            throw Error(it.error);
        if (!d->context->isWindow())
            return false;
        handleEnd();
        return true;
    }
    d->item = &it;
    d->shown = &it.frame;
    d->markers = &it.result.markers;
    d->stats.add(d->input, it.inputMs);
    d->stats.add(d->tracking, it.trackMs);
    return true;
}

const BoardPose& App::boardPose() const {
    return d->item ? d->item->result.board : d->tracker->lastBoardPose();
}

glm::mat4 App::projection() const {
    return d->item ? d->item->projection : d->tracker->projectionMatrix();
}

void App::handleEnd() {
    if (!d->inputEnded)
        logInfo("input: " + d->source->info().name +
                " ended; showing the last frame (Esc quits, Left goes back)");
    d->inputEnded = true;
}

void App::present() {
    if (!d->context->isWindow())
        return;
    ScopedTimer t(d->stats, d->present);
    Framebuffer::bindDefault();
    const cv::Size fb = d->context->framebufferSize();
    if (fb.area() > 0) {
        gl::setViewport({0, 0, fb.width, fb.height});
        gl::clear({0, 0, 0, 1}, false);
        const cv::Size s = d->target->size();
        d->target->blitTo(nullptr, {0, 0, s.width, s.height},
                          Background::fitRect(s, fb, FitMode::Fit), true);
    }
    d->context->swapBuffers();
}

cv::Mat& App::image() {
    if (!d->imageValid) {
        const double t0 = nowSeconds();
        const Frame& f = frame();
        if (f.format == PixelFormat::BGR) {
            f.pixels.copyTo(d->image);
        } else {
            Frame bgr;
            bgr.pixels = d->image;
            convertFrame(f, PixelFormat::BGR, bgr);
            d->image = bgr.pixels;
        }
        const double ms = (nowSeconds() - t0) * 1e3;
        d->stats.add(d->conversion, ms);
        d->insideRender += ms;
        d->imageValid = true;
    }
    return d->image;
}

Overlay App::overlay() {
    return Overlay(image(), &d->tracker->camera());
}

void App::drawBackground() {
    // Work queued before (the clear) belongs to the render stage, not the upload.
    if (d->options.finishStages)
        gl::finish();
    if (d->imageValid)
        d->background->upload(d->image, PixelFormat::BGR);
    else if (!d->backgroundSupplier || !d->backgroundSupplier(frame(), *d->background))
        d->background->upload(frame());
    const auto& t = d->background->lastTiming();
    double upload = t.upload;
    if (d->options.finishStages) {
        const double f0 = nowSeconds();
        gl::finish();
        upload += (nowSeconds() - f0) * 1e3;
    }
    if (t.conversion > 0)
        d->stats.add(d->conversion, t.conversion);
    d->stats.add(d->upload, upload);
    d->insideRender += t.conversion + upload;
    d->lastUploadMs = t.conversion + upload;
    d->background->draw(d->target->size(), d->target->samples());
}

Viewport App::imageViewport() const {
    if (!d->target)
        return {};
    return Background::fitRect(frame().size, d->target->size(), d->render.background.fit);
}

Shader App::loadShader(const std::string& vertex, const std::string& fragment,
                       std::vector<std::string> defines) const {
    return Shader::load(vertex, fragment,
                        {.directory = d->render.shaderDirectory, .defines = std::move(defines)});
}

void App::requestScreenshot(std::filesystem::path file) {
    d->screenshot = std::move(file);
}

void App::saveScreenshot(const cv::Mat& image) {
    std::filesystem::path file = *d->screenshot;
    d->screenshot.reset();
    if (file.empty()) {
        char name[64];
        std::snprintf(name, sizeof name, "thirdeye-%06lld-%d.png",
                      static_cast<long long>(frame().index), ++d->screenshotCount);
        file = d->options.output.screenshots / name;
    }
    writeImageFile(file, image, "output.screenshots");
    logInfo("screenshot: " + file.string());
}

const cv::Mat& App::lastOutput() {
    if (!d->outputValid && d->target) {
        d->target->read(d->output);
        d->outputValid = true;
    }
    return d->output;
}

void App::onKey(Key key, KeyAction action, int /*mods*/) {
    if (action == KeyAction::Release)
        return;
    const bool press = action == KeyAction::Press;
    if (press && (key == Key::Escape || key == keyFromChar('q'))) {
        requestQuit();
    } else if (press && key == Key::Space) {
        d->paused = !d->paused;
    } else if (key == Key::Right || key == keyFromChar('n') || key == Key::Left ||
               key == keyFromChar('p')) {
        if (!d->source->info().seekable) {
            logWarning("input: " + d->source->info().name + " cannot go to another frame");
            return;
        }
        d->seek = (key == Key::Right || key == keyFromChar('n')) ? +1 : -1;
    } else if (press && key == keyFromChar('s')) {
        requestScreenshot();
    }
}

void App::finish() {
    if (!d->setUp || d->finished)
        return;
    d->finished = true;
    shutdown();
    std::string firstError;
    for (auto& s : d->sinks) {
        try {
            s->close();
            logInfo("wrote " + s->describe());
        } catch (const Error& e) {
            if (firstError.empty())
                firstError = e.what();
        }
    }
    if (!d->options.output.still.empty() && d->framesRendered > 0) {
        writeImageFile(d->options.output.still, lastOutput(), "output.still");
        logInfo("wrote still " + d->options.output.still.string());
    }
    if (d->options.printStats) {
        const double seconds = nowSeconds() - d->startTime;
        std::cout << "frames: " << d->framesRendered << " in " << seconds << " s ("
                  << (seconds > 0 ? static_cast<double>(d->framesRendered) / seconds : 0.0)
                  << " fps), " << d->target->size().width << "x" << d->target->size().height << ", "
                  << d->context->info().renderer << "\n"
                  << d->stats.report();
    }
    if (!firstError.empty())
        throw Error(firstError);
}

} // namespace te
