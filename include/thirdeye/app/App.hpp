// App: the AR application — the thesis's ThirdEyeApp/GLThirdEyeApp, built
// by composition. It owns the configuration (every component's schema
// defaults, then .plf files, then --set overrides), the input source, the
// tracker, the GL context (window or headless), the render target, the
// camera background and the output sinks, and runs the frame loop with
// per-stage timings.
//
// A demo derives from App and overrides render(double elapsed) and, when it
// needs them, initialize() (after every component exists), declareParameters()
// (its own keys) and the event handlers:
//
//   class Hello : public te::App {
//       void render(double) override {
//           for (const auto& m : markers()) overlay().label("id : " + std::to_string(m.id),
//           m.center); drawBackground();
//       }
//   };
//   int main(int argc, char** argv) { Hello app; return te::runApp(app, argc, argv); }
//
// Each step(): input (read a frame) → tracking → render() (in it,
// drawBackground() converts and uploads the frame, then draws it; 3D content
// follows with projection() and a marker's modelMatrix) → read-back for the
// sinks → present (window). Stages: input, conversion, tracking, upload,
// render, readback, output, present — medians and 95th percentiles printed at
// the end (stats()). run() is setup(), then step() until it returns false,
// then finish(); a browser build calls step() from its animation callback.
//
// Keys (window): Esc/Q quit, Space pause, Right/N next image, Left/P
// previous, S screenshot (output.screenshots). Override onKey() and call
// App::onKey() for the rest.
//
// Errors a user can cause (bad configuration, missing files, no GL) are
// te::Error thrown from setup()/step(); runApp() prints them and returns 1.
#pragma once

#include <atomic>
#include <filesystem>
#include <glm/mat4x4.hpp>
#include <memory>
#include <optional>
#include <string>
#include <thirdeye/app/AppOptions.hpp>
#include <thirdeye/app/FramePipeline.hpp>
#include <thirdeye/app/Overlay.hpp>
#include <thirdeye/app/Sink.hpp>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/core/Stats.hpp>
#include <thirdeye/input/Frame.hpp>
#include <thirdeye/input/FrameSource.hpp>
#include <thirdeye/platform/GlContext.hpp>
#include <thirdeye/render/Background.hpp>
#include <thirdeye/render/Framebuffer.hpp>
#include <thirdeye/render/RenderOptions.hpp>
#include <thirdeye/render/Shader.hpp>
#include <thirdeye/tracking/MarkerInfo.hpp>
#include <thirdeye/tracking/Tracker.hpp>
#include <vector>

namespace te {

/// What the command line gives an app (thirdeye run, or a demo's own main).
struct AppArguments {
    std::vector<std::filesystem::path> configFiles;
    std::vector<std::string> overrides;          // "--set k=v", applied after the files
    std::optional<std::int64_t> frames;          // --frames N   -> app.frames
    bool headless = false;                       // --headless   -> screen.mode = headless
    std::optional<std::filesystem::path> output; // --output: .mp4/.avi/.mkv video, .png still,
                                                 // a pattern with %d: PNG sequence
    /// Every override in order: --set ones, then those of the flags above.
    /// Throws te::Error for an --output of unknown kind.
    std::vector<std::string> allOverrides() const;
};

class App {
public:
    App();
    virtual ~App();
    App(const App&) = delete;
    App& operator=(const App&) = delete;

    /// Configuration sources; call before setup()/run().
    void setArguments(AppArguments args);
    void addConfigFile(const std::filesystem::path& file);
    void addOverride(const std::string& assignment);
    /// Polled every step: when it becomes true the run ends cleanly (Ctrl-C).
    void setStopFlag(const std::atomic<bool>* flag) { m_stopFlag = flag; }

    /// setup(), step() until false, finish(); returns 0. Throws te::Error.
    int run();
    /// Builds everything from the configuration and calls initialize().
    void setup();
    /// One frame; false when the run is over (input ended headless, frame
    /// limit, quit, window closed).
    bool step();
    /// Closes the sinks (files renamed into place), writes output.still,
    /// prints the timings.
    void finish();

    double fps() const { return m_fps; }
    /// Render at most `fps` frames per second (0: no limit), e.g. the video's
    /// rate as in thesis Program 8.
    void setFpsLimit(double fps) { m_minInterval = fps > 0 ? 1.0 / fps : 0.0; }
    void requestQuit() { m_quit = true; }
    void setPaused(bool paused) { m_paused = paused; }
    bool paused() const { return m_paused; }
    /// Saves the next rendered frame to output.screenshots (or `file`).
    void requestScreenshot(std::filesystem::path file = {});
    std::int64_t framesRendered() const { return m_framesRendered; }

    const ParameterList& config() const { return m_config; }
    const Schema& schema() const { return m_schema; }
    const AppOptions& options() const { return m_options; }
    Stats& stats() { return m_stats; }
    /// The last rendered frame as BGR (read back from the render target).
    const cv::Mat& lastOutput();

protected:
    /// Adds the demo's own parameters (called before the configuration is read).
    virtual void declareParameters(Schema& /*schema*/) {}
    /// Called once every component exists, before the first frame.
    virtual void initialize() {}
    /// Draws one frame; `elapsed` is the seconds since the previous frame.
    virtual void render(double elapsed) = 0;
    /// Called at the end of the run, with the GL context still current.
    virtual void shutdown() {}

    virtual void onKey(Key key, KeyAction action, int mods);
    virtual void onMouseButton(MouseButton /*button*/, bool /*pressed*/, double /*x*/,
                               double /*y*/) {}
    virtual void onMouseMove(double /*x*/, double /*y*/) {}
    virtual void onScroll(double /*dx*/, double /*dy*/) {}

    // ---- what render() works with -----------------------------------------------------------
    /// The current frame, as the source delivered it.
    const Frame& frame() const { return *m_shown; }
    /// The current frame as BGR, to draw on (converted and copied on first
    /// use in a step; drawBackground() then shows it instead of frame()).
    cv::Mat& image();
    /// 2D drawing on image() (labels, lines, outlines, axes).
    Overlay overlay();
    /// Markers the tracker found in the current frame.
    const std::vector<MarkerInfo>& markers() const;
    /// The board pose of the current frame (tracker.board; found = false
    /// without a board), safe with app.pipeline like markers().
    const BoardPose& boardPose() const;
    /// The tracker. With app.pipeline it runs on the pipeline's worker
    /// thread: use markers(), boardPose() and projection(), not the tracker's own state
    /// (camera() is safe while the frame size stays the same: the tracker
    /// rescales it only when the size changes).
    Tracker& tracker() { return *m_tracker; }
    const CameraModel& camera() const { return m_tracker->camera(); }
    /// The camera's OpenGL projection (tracker.near/far); pair with a
    /// marker's modelMatrix, inside imageViewport().
    glm::mat4 projection() const;
    FrameSource& input() { return *m_source; }
    Background& background() { return *m_background; }
    GlContext& context() { return *m_context; }
    const RenderOptions& renderOptions() const { return m_render; }
    /// Loads a shader honouring render.shaderdir (reloaded when it changes
    /// if you call reloadIfChanged(); the app does so for its own shaders).
    Shader loadShader(const std::string& vertex, const std::string& fragment,
                      std::vector<std::string> defines = {}) const;

    /// Converts and uploads the frame (image() if it was used) and draws it
    /// behind the scene; leaves the viewport at imageViewport().
    void drawBackground();
    /// Milliseconds the last drawBackground() spent converting and uploading
    /// (what it added to the conversion and upload stages; the rest of its
    /// time is the draw).
    double lastUploadMs() const { return m_lastUploadMs; }
    /// Size of the render target (render.width/height, or the frame's size).
    cv::Size targetSize() const { return m_target ? m_target->size() : cv::Size(); }
    /// Where the image lies in the target: draw 3D content in this viewport.
    Viewport imageViewport() const;

private:
    void configure();
    void openOutputs();
    void handleEnd();
    void present();
    bool readFrame();
    bool nextPipelined();
    void saveScreenshot(const cv::Mat& image);

    AppArguments m_args;
    const std::atomic<bool>* m_stopFlag = nullptr;
    Schema m_schema;
    ParameterList m_config;
    AppOptions m_options;
    RenderOptions m_render;

    std::unique_ptr<GlContext> m_context;
    std::unique_ptr<FrameSource> m_source;
    std::unique_ptr<Tracker> m_tracker;
    std::unique_ptr<Framebuffer> m_target;
    std::unique_ptr<Background> m_background;
    std::vector<std::unique_ptr<Sink>> m_sinks;
    // After the source and the tracker: destroyed (worker joined) before them.
    std::unique_ptr<FramePipeline> m_pipeline;
    const FramePipeline::Item* m_item = nullptr; // the pipelined frame shown, if any

    Frame m_frame;
    const Frame* m_shown = &m_frame; // m_frame, or the pipeline item's frame
    const std::vector<MarkerInfo>* m_markers = nullptr;
    cv::Mat m_image; // BGR copy for drawing, valid while m_imageValid
    bool m_imageValid = false;
    cv::Mat m_output; // read-back of the render target
    bool m_outputValid = false;

    Stats m_stats;
    Stats::StageId m_input{}, m_conversion{}, m_tracking{}, m_upload{}, m_renderStage{},
        m_readback{}, m_outputStage{}, m_present{}, m_wait{};
    double m_insideRender = 0; // conversion + upload ms spent inside render()
    double m_lastUploadMs = 0; // of the last drawBackground()

    bool m_setUp = false, m_finished = false, m_pendingFrame = false, m_inputEnded = false;
    bool m_quit = false, m_paused = false;
    int m_seek = 0; // +1 next, -1 previous, requested by keys
    std::optional<std::filesystem::path> m_screenshot;
    int m_screenshotCount = 0;
    std::int64_t m_framesRendered = 0;
    double m_lastStep = 0, m_fps = 0, m_minInterval = 0, m_titleTime = 0, m_startTime = 0,
           m_reloadTime = 0;
};

/// The usual main(): parses `[config.plf...] [--set k=v]... [--frames N]
/// [--headless] [--output file]`, runs `app` with Ctrl-C ending the run
/// cleanly, prints a te::Error as "<program>: error: ..." and returns the
/// exit code (0, 1 on errors, 2 on bad arguments).
int runApp(App& app, int argc, char** argv);
/// The same with arguments already parsed (thirdeye run).
int runApp(App& app, const AppArguments& args, const std::string& program);

} // namespace te
