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

namespace {

std::string lowerExtension(const std::filesystem::path& p) {
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return e;
}

} // namespace

std::vector<std::string> AppArguments::allOverrides() const {
    std::vector<std::string> out = overrides;
    if (frames)
        out.push_back("app.frames=" + std::to_string(*frames));
    if (headless)
        out.push_back("screen.mode=headless");
    if (output) {
        const std::string path = output->string();
        const std::string ext = lowerExtension(*output);
        // Quote the value: paths may hold characters .plf gives a meaning to.
        auto quoted = [&] {
            std::string q = "\"";
            for (char c : path) {
                if (c == '"' || c == '\\')
                    q += '\\';
                q += c;
            }
            return q + "\"";
        };
        if (ext == ".mp4" || ext == ".avi" || ext == ".mkv" || ext == ".mov")
            out.push_back("output.video=" + quoted());
        else if ((ext == ".png" || ext == ".jpg") && path.find('%') != std::string::npos)
            out.push_back("output.images=" + quoted());
        else if (ext == ".png" || ext == ".jpg")
            out.push_back("output.still=" + quoted());
        else
            throw Error("--output '" + path +
                        "': unknown kind of file; use .mp4, .avi, .mkv or .mov for a video, .png "
                        "for a still of the last frame, or a pattern with %d (frame_%04d.png) for "
                        "a PNG sequence");
    }
    return out;
}

App::App() = default;
App::~App() = default;

void App::setArguments(AppArguments args) {
    m_args = std::move(args);
}
void App::addConfigFile(const std::filesystem::path& file) {
    m_args.configFiles.push_back(file);
}
void App::addOverride(const std::string& assignment) {
    m_args.overrides.push_back(assignment);
}

void App::configure() {
    m_schema = frameworkSchema();
    // The input and tracker groups belong in frameworkSchema() (Parameters.cpp);
    // until their modules are listed there, the app adds them itself.
    if (!m_schema.find("input.mode"))
        declareInputParameters(m_schema);
    if (!m_schema.find("tracker.backend"))
        declareTrackerParameters(m_schema);
    declareParameters(m_schema);
    m_config = loadConfiguration(m_schema, m_args.configFiles, m_args.allOverrides());
    m_options = appOptions(m_config);
    m_render = te::renderOptions(m_config);
}

int App::run() {
    setup();
    while (step()) {
    }
    finish();
    return 0;
}

void App::setup() {
    if (m_setUp)
        return;
    configure();
    m_input = m_stats.stage("input");
    m_conversion = m_stats.stage("conversion");
    m_tracking = m_stats.stage("tracking");
    m_upload = m_stats.stage("upload");
    m_renderStage = m_stats.stage("render");

    m_context = createGlContext(m_options.context);
    m_context->setCallbacks({
        .key = [this](Key k, KeyAction a, int mods) { onKey(k, a, mods); },
        .mouseButton = [this](MouseButton b, bool p, double x,
                              double y) { onMouseButton(b, p, x, y); },
        .mouseMove = [this](double x, double y) { onMouseMove(x, y); },
        .scroll = [this](double dx, double dy) { onScroll(dx, dy); },
        .resize = {},
    });
    logInfo("OpenGL: " + m_context->info().renderer + ", " + m_context->info().version + " (" +
            m_context->info().platform + ")");

    const InputOptions inputOpts = inputOptions(m_config);
    m_source = makeFrameSource(inputOpts);
    if (!readFrame()) {
        const SourceInfo info = m_source->info();
        throw Error("input: " + info.name + " delivered no frame" +
                    (m_source->error().empty() ? std::string() : ": " + m_source->error()));
    }
    m_pendingFrame = true;

    const TrackerOptions trackerOpts = trackerOptions(m_config);
    CameraModel camera = (trackerOpts.calibrationFile.empty() && m_frame.truth)
                             ? CameraModel(m_frame.truth->camera, "the synthetic input's camera")
                             : trackerCamera(trackerOpts);
    m_tracker = makeTracker(trackerOpts, camera);

    cv::Size size = m_frame.size;
    if (m_render.width > 0 || m_render.height > 0) {
        if (m_render.width == 0 || m_render.height == 0)
            throw Error("render.width and render.height: set both (or neither, to render at the "
                        "input's size " +
                        std::to_string(size.width) + "x" + std::to_string(size.height) + ")");
        size = {m_render.width, m_render.height};
    }
    m_target = std::make_unique<Framebuffer>(FramebufferOptions{
        .size = size, .depth = DepthAttachment::Renderbuffer, .samples = m_render.samples});
    m_background = std::make_unique<Background>(m_render.background);
    if (m_render.undistort) {
        const CameraModel scaled = camera.scaledTo(m_frame.size);
        if (scaled.hasDistortion()) {
            cv::Mat m1, m2;
            scaled.undistortMaps(m1, m2, CV_32FC1);
            m_background->setUndistortion(m1, m2);
        } else {
            logInfo("render.undistort: the camera (" + scaled.origin() +
                    ") has no distortion; drawing the image as it is");
        }
    }
    openOutputs();
    // Optional stages appear in the table only when they run.
    if (!m_sinks.empty()) {
        m_readback = m_stats.stage("readback");
        m_outputStage = m_stats.stage("output");
    }
    if (m_context->isWindow())
        m_present = m_stats.stage("present");
    if (m_options.pipeline)
        m_wait = m_stats.stage("pipeline wait");
    setFpsLimit(m_options.fpsLimit);
    m_setUp = true;
    m_startTime = nowSeconds();
    initialize();
}

void App::openOutputs() {
    const OutputOptions& o = m_options.output;
    if (!o.video.empty()) {
        double fps = o.fps;
        if (fps <= 0)
            fps = m_source->info().fps;
        m_sinks.push_back(std::make_unique<VideoSink>(o.video, fps > 0 ? fps : 30, o.codec));
    }
    if (!o.images.empty())
        m_sinks.push_back(std::make_unique<ImageSequenceSink>(o.images));
    if (!o.still.empty())
        prepareOutputFile(o.still, "output.still");
}

bool App::readFrame() {
    ScopedTimer t(m_stats, m_input);
    if (m_source->read(m_frame))
        return true;
    if (m_source->state() == SourceState::Failed)
        throw Error("input: " + m_source->info().name + ": " + m_source->error());
    return false;
}

const std::vector<MarkerInfo>& App::markers() const {
    static const std::vector<MarkerInfo> none;
    return m_markers ? *m_markers : none;
}

bool App::step() {
    if (!m_setUp)
        throw Error("App::step() called before App::setup()");
    if (m_finished)
        return false;
    if (m_stopFlag && m_stopFlag->load()) {
        logInfo("interrupted: finishing the outputs");
        return false;
    }
    if (m_context->isWindow()) {
        m_context->pollEvents();
        if (m_context->shouldClose())
            return false;
    }
    if (m_quit)
        return false;
    if (m_options.frames > 0 && m_framesRendered >= m_options.frames)
        return false;

    if (m_minInterval > 0 && m_lastStep > 0) {
        const double wait = m_lastStep + m_minInterval - nowSeconds();
        if (wait > 0)
            std::this_thread::sleep_for(std::chrono::duration<double>(wait));
    }
    const double now = nowSeconds();
    const double elapsed = m_lastStep > 0 ? now - m_lastStep : 0.0;
    if (elapsed > 0)
        m_fps = m_fps > 0 ? 0.9 * m_fps + 0.1 / elapsed : 1.0 / elapsed;
    m_lastStep = now;

    bool fresh = false;
    if (m_pendingFrame) {
        fresh = true;
        m_pendingFrame = false;
    } else if (m_seek != 0 || (!m_paused && !m_inputEnded)) {
        if (m_seek != 0 && m_options.pipeline) {
            logWarning("app.pipeline: the frames ahead are already read; cannot go to another "
                       "frame (set app.pipeline = false to browse)");
            m_seek = 0;
        } else if (m_seek != 0) {
            if (m_seek > 0)
                m_source->next();
            else
                m_source->previous();
            m_seek = 0;
            m_inputEnded = false;
        }
        if (m_options.pipeline) {
            if (!nextPipelined())
                return false;
        } else if (readFrame()) {
            fresh = true;
        } else if (!m_context->isWindow()) {
            return false;
        } else {
            handleEnd();
        }
    }
    if (fresh) {
        ScopedTimer t(m_stats, m_tracking);
        m_markers = &m_tracker->findMarkers(m_frame);
    }
    m_imageValid = false;
    m_outputValid = false;

    m_target->bind();
    gl::clear(m_render.clearColor, true);
    gl::setViewport(imageViewport());
    m_insideRender = 0;
    const double r0 = nowSeconds();
    render(elapsed);
    if (m_options.finishStages)
        gl::finish();
    m_stats.add(m_renderStage, std::max(0.0, (nowSeconds() - r0) * 1e3 - m_insideRender));
    if (!m_render.shaderDirectory.empty() && now - m_reloadTime > 0.5) {
        m_background->reloadShaders();
        m_reloadTime = now;
    }

    if (!m_sinks.empty() || m_screenshot) {
        if (m_sinks.empty()) { // a screenshot only: the stages appear now
            m_readback = m_stats.stage("readback");
            m_outputStage = m_stats.stage("output");
        }
        {
            ScopedTimer t(m_stats, m_readback);
            m_target->read(m_output);
            m_outputValid = true;
        }
        {
            ScopedTimer t(m_stats, m_outputStage);
            for (auto& s : m_sinks)
                s->write(m_output);
        }
        if (m_screenshot)
            saveScreenshot(m_output);
    }
    present();
    ++m_framesRendered;
    if (m_context->isWindow() && now - m_titleTime > 1.0) {
        char title[64];
        std::snprintf(title, sizeof title, " - %.1f fps", m_fps);
        m_context->setTitle(m_options.context.window.title + title + (m_paused ? " (paused)" : ""));
        m_titleTime = now;
    }
    return true;
}

bool App::nextPipelined() {
    // The first frame was read and tracked here in setup()/step(); starting
    // the worker afterwards hands it the tracker with that state.
    if (!m_pipeline)
        m_pipeline = std::make_unique<FramePipeline>(*m_source, *m_tracker, 2);
    const double t0 = nowSeconds();
    const FramePipeline::Item& it = m_pipeline->next();
    m_stats.add(m_wait, (nowSeconds() - t0) * 1e3);
    if (it.end) {
        if (!it.error.empty())
            throw Error(it.error);
        if (!m_context->isWindow())
            return false;
        handleEnd();
        return true;
    }
    m_item = &it;
    m_shown = &it.frame;
    m_markers = &it.result.markers;
    m_stats.add(m_input, it.inputMs);
    m_stats.add(m_tracking, it.trackMs);
    return true;
}

const BoardPose& App::boardPose() const {
    return m_item ? m_item->result.board : m_tracker->lastBoardPose();
}

glm::mat4 App::projection() const {
    return m_item ? m_item->projection : m_tracker->projectionMatrix();
}

void App::handleEnd() {
    if (!m_inputEnded)
        logInfo("input: " + m_source->info().name +
                " ended; showing the last frame (Esc quits, Left goes back)");
    m_inputEnded = true;
}

void App::present() {
    if (!m_context->isWindow())
        return;
    ScopedTimer t(m_stats, m_present);
    Framebuffer::bindDefault();
    const cv::Size fb = m_context->framebufferSize();
    if (fb.area() > 0) {
        gl::setViewport({0, 0, fb.width, fb.height});
        gl::clear({0, 0, 0, 1}, false);
        const cv::Size s = m_target->size();
        m_target->blitTo(nullptr, {0, 0, s.width, s.height},
                         Background::fitRect(s, fb, FitMode::Fit), true);
    }
    m_context->swapBuffers();
}

cv::Mat& App::image() {
    if (!m_imageValid) {
        const double t0 = nowSeconds();
        const Frame& f = frame();
        if (f.format == PixelFormat::BGR) {
            f.pixels.copyTo(m_image);
        } else {
            Frame bgr;
            bgr.pixels = m_image;
            convertFrame(f, PixelFormat::BGR, bgr);
            m_image = bgr.pixels;
        }
        const double ms = (nowSeconds() - t0) * 1e3;
        m_stats.add(m_conversion, ms);
        m_insideRender += ms;
        m_imageValid = true;
    }
    return m_image;
}

Overlay App::overlay() {
    return Overlay(image(), &m_tracker->camera());
}

void App::drawBackground() {
    // Work queued before (the clear) belongs to the render stage, not the upload.
    if (m_options.finishStages)
        gl::finish();
    if (m_imageValid)
        m_background->upload(m_image, PixelFormat::BGR);
    else
        m_background->upload(frame());
    const auto& t = m_background->lastTiming();
    double upload = t.upload;
    if (m_options.finishStages) {
        const double f0 = nowSeconds();
        gl::finish();
        upload += (nowSeconds() - f0) * 1e3;
    }
    if (t.conversion > 0)
        m_stats.add(m_conversion, t.conversion);
    m_stats.add(m_upload, upload);
    m_insideRender += t.conversion + upload;
    m_lastUploadMs = t.conversion + upload;
    m_background->draw(m_target->size(), m_target->samples());
}

Viewport App::imageViewport() const {
    if (!m_target)
        return {};
    return Background::fitRect(frame().size, m_target->size(), m_render.background.fit);
}

Shader App::loadShader(const std::string& vertex, const std::string& fragment,
                       std::vector<std::string> defines) const {
    return Shader::load(vertex, fragment,
                        {.directory = m_render.shaderDirectory, .defines = std::move(defines)});
}

void App::requestScreenshot(std::filesystem::path file) {
    m_screenshot = std::move(file);
}

void App::saveScreenshot(const cv::Mat& image) {
    std::filesystem::path file = *m_screenshot;
    m_screenshot.reset();
    if (file.empty()) {
        char name[64];
        std::snprintf(name, sizeof name, "thirdeye-%06lld-%d.png",
                      static_cast<long long>(frame().index), ++m_screenshotCount);
        file = m_options.output.screenshots / name;
    }
    writeImageFile(file, image, "output.screenshots");
    logInfo("screenshot: " + file.string());
}

const cv::Mat& App::lastOutput() {
    if (!m_outputValid && m_target) {
        m_target->read(m_output);
        m_outputValid = true;
    }
    return m_output;
}

void App::onKey(Key key, KeyAction action, int /*mods*/) {
    if (action == KeyAction::Release)
        return;
    const bool press = action == KeyAction::Press;
    if (press && (key == Key::Escape || key == keyFromChar('q'))) {
        requestQuit();
    } else if (press && key == Key::Space) {
        m_paused = !m_paused;
    } else if (key == Key::Right || key == keyFromChar('n') || key == Key::Left ||
               key == keyFromChar('p')) {
        if (!m_source->info().seekable) {
            logWarning("input: " + m_source->info().name + " cannot go to another frame");
            return;
        }
        m_seek = (key == Key::Right || key == keyFromChar('n')) ? +1 : -1;
    } else if (press && key == keyFromChar('s')) {
        requestScreenshot();
    }
}

void App::finish() {
    if (!m_setUp || m_finished)
        return;
    m_finished = true;
    shutdown();
    std::string firstError;
    for (auto& s : m_sinks) {
        try {
            s->close();
            logInfo("wrote " + s->describe());
        } catch (const Error& e) {
            if (firstError.empty())
                firstError = e.what();
        }
    }
    if (!m_options.output.still.empty() && m_framesRendered > 0) {
        writeImageFile(m_options.output.still, lastOutput(), "output.still");
        logInfo("wrote still " + m_options.output.still.string());
    }
    if (m_options.printStats) {
        const double seconds = nowSeconds() - m_startTime;
        std::cout << "frames: " << m_framesRendered << " in " << seconds << " s ("
                  << (seconds > 0 ? static_cast<double>(m_framesRendered) / seconds : 0.0)
                  << " fps), " << m_target->size().width << "x" << m_target->size().height << ", "
                  << m_context->info().renderer << "\n"
                  << m_stats.report();
    }
    if (!firstError.empty())
        throw Error(firstError);
}

} // namespace te
