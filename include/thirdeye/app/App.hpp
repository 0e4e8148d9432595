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
#include <functional>
#include <glm/mat4x4.hpp>
#include <memory>
#include <optional>
#include <string>
#include <thirdeye/app/AppArguments.hpp>
#include <thirdeye/app/AppOptions.hpp>
#include <thirdeye/app/Overlay.hpp>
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

struct InputOptions;

/// The frame loop of a demo: input, tracking, rendering, sinks, timings.
/// Derive from it and override render() (see the top of this file).
class App {
public:
    App();
    virtual ~App();
    App(const App&) = delete;
    App& operator=(const App&) = delete;

    /// Configuration sources; call before setup()/run().
    void setArguments(AppArguments args);
    void addConfigFile(const std::filesystem::path& file); ///< merged after earlier files
    void addOverride(const std::string& assignment);       ///< "path=value", after the files
    /// Window input goes to `handler` first (in the order added), to the
    /// app's onKey()/onMouse...() only when no handler used it. The handler
    /// must live as long as the app runs (a member of the demo).
    void addInputHandler(InputHandler& handler);
    /// Polled every step: when it becomes true the run ends cleanly (Ctrl-C).
    void setStopFlag(const std::atomic<bool>* flag);
    /// Makes the input from the input options, or returns nullptr for the usual one.
    using SourceFactory = std::function<std::unique_ptr<FrameSource>(const InputOptions&)>;
    /// Opens the input through `factory` instead of te::makeFrameSource() when
    /// it returns a source — how the browser build supplies its camera for
    /// input.mode = camera. Call before setup().
    void setSourceFactory(SourceFactory factory);
    /// Gives `background` a frame's picture itself; true when it did.
    using BackgroundSupplier = std::function<bool(const Frame&, Background&)>;
    /// For frames already on the GPU (the browser camera's texture): called
    /// by drawBackground() when render() did not draw on image(); returning
    /// true means it gave `background` the picture (Background::showTexture)
    /// and nothing is uploaded.
    void setBackgroundSupplier(BackgroundSupplier supplier);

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

    double fps() const; ///< frames per second, smoothed over the recent steps
    /// Render at most `fps` frames per second (0: no limit), e.g. the video's
    /// rate as in thesis Program 8.
    void setFpsLimit(double fps);
    void requestQuit();          ///< the next step() returns false
    void setPaused(bool paused); ///< keep showing the current frame (Space)
    bool paused() const;         ///< see setPaused()
    /// Saves the next rendered frame to output.screenshots (or `file`).
    void requestScreenshot(std::filesystem::path file = {});
    std::int64_t framesRendered() const; ///< frames rendered so far

    /// The configuration in use: validated, defaults applied (after setup()).
    const ParameterList& config() const;
    /// The schema in use (after setup()).
    const Schema& schema() const;
    /// Every key this app accepts — the framework's and its
    /// declareParameters() — without reading any configuration: what
    /// `--defaults` and `--check` (runApp) and `thirdeye config` use.
    Schema declaredSchema();
    const AppOptions& options() const; ///< the app.*, screen.* and output.* options read
    Stats& stats();                    ///< per-stage timings (add your own stages)
    /// The framework's stages in pipeline order, as benchmarks report them
    /// ("render" overlaps the last passes and is left out; "output" too).
    static const std::vector<std::string>& pipelineStages();
    /// The last rendered frame as BGR (read back from the render target).
    const cv::Mat& lastOutput();

    // ---- what render() works with (public, so that parts a demo is
    // composed of, such as te::EffectsScene, can use them too) ------------
    /// The current frame, as the source delivered it.
    const Frame& frame() const;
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
    Tracker& tracker();
    const CameraModel& camera() const; ///< the tracker's camera, scaled to the frame
    /// The camera's OpenGL projection (tracker.near/far); pair with a
    /// marker's modelMatrix, inside imageViewport().
    glm::mat4 projection() const;
    FrameSource& input();                       ///< the frame source (input.*)
    Background& background();                   ///< draws the camera image (render.*)
    GlContext& context();                       ///< the GL context (screen.*)
    const RenderOptions& renderOptions() const; ///< the render.* options read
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
    double lastUploadMs() const;
    /// Size of the render target (render.width/height, or the frame's size).
    cv::Size targetSize() const;
    /// Where the image lies in the target: draw 3D content in this viewport.
    Viewport imageViewport() const;

protected:
    /// Adds the demo's own parameters (called before the configuration is read).
    virtual void declareParameters(Schema& /*schema*/) {}
    /// Called once every component exists, before the first frame.
    virtual void initialize() {}
    /// Draws one frame; `elapsed` is the seconds since the previous frame.
    virtual void render(double elapsed) = 0;
    /// Called at the end of the run, with the GL context still current.
    virtual void shutdown() {}

    /// A key no input handler used. The default: Esc/q quit, Space pauses,
    /// n/p and the arrows step through seekable input, s takes a screenshot.
    virtual void onKey(Key key, KeyAction action, int mods);
    ///@{
    /// Mouse input no input handler used (window pixels, y down); the
    /// defaults do nothing.
    virtual void onMouseButton(MouseButton /*button*/, bool /*pressed*/, double /*x*/,
                               double /*y*/) {}
    virtual void onMouseMove(double /*x*/, double /*y*/) {}
    virtual void onScroll(double /*dx*/, double /*dy*/) {}
    ///@}

private:
    void configure();
    void openOutputs();
    void handleEnd();
    void present();
    bool readFrame();
    bool nextPipelined();
    void saveScreenshot(const cv::Mat& image);

    // Everything the app owns (configuration, components, frame state,
    // stage ids, loop state) lives in App::State (src/app/AppState.hpp), so
    // this header shows what a demo uses and nothing else.
    struct State;
    std::unique_ptr<State> d;
};

/// The usual main(): parses `[config.plf...] [--set k=v]... [--frames N]
/// [--headless] [--output file]`, runs `app` with Ctrl-C ending the run
/// cleanly, prints a te::Error as "<program>: error: ..." and returns the
/// exit code (0, 1 on errors, 2 on bad arguments). `--defaults` prints the
/// app's declaredSchema() as .plf and `--check` validates the configuration
/// and prints it merged, both without running the app.
int runApp(App& app, int argc, char** argv);
/// The same with arguments already parsed (thirdeye run).
int runApp(App& app, const AppArguments& args, const std::string& program);

} // namespace te
