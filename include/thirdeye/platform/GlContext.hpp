// GlContext: an OpenGL 3.3 core context made current on the calling thread —
// either a window (GlfwWindow) or headless (EglContext, no display needed).
// This is the only place that knows about windowing systems; render/ code
// takes an already current context and never asks which kind it is.
//
// Ownership: the context owns its window/display; destroying it releases
// both. One context per thread at a time; GL objects must be destroyed while
// their context is alive and current.
//
//   te::ContextOptions o;
//   o.mode = te::ContextMode::Auto;              // window when a display exists
//   auto gl = te::createGlContext(o);            // throws te::Error with the reason
//   std::cout << gl->info().renderer << '\n';    // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
//   while (!gl->shouldClose()) { ...draw...; gl->swapBuffers(); gl->pollEvents(); }
#pragma once

#include <memory>
#include <opencv2/core/types.hpp>
#include <string>
#include <thirdeye/core/EnumNames.hpp>
#include <thirdeye/platform/Events.hpp>

namespace te {

enum class ContextMode { Auto, Window, Headless };
template <>
struct EnumNames<ContextMode> {
    static constexpr const char* kind = "screen mode";
    static constexpr EnumName<ContextMode> table[] = {{ContextMode::Auto, "auto"},
                                                      {ContextMode::Window, "window"},
                                                      {ContextMode::Headless, "headless"}};
};
/// "auto", "window", "headless" (any case); throws te::Error listing them.
inline ContextMode contextModeFromString(const std::string& name) {
    return fromString<ContextMode>(name);
}

/// How a window is opened (screen.* parameters).
struct WindowOptions {
    int width = 1280;               ///< framebuffer width in pixels (ignored when fullscreen)
    int height = 720;               ///< framebuffer height in pixels (ignored when fullscreen)
    std::string title = "ThirdEye"; ///< window title (the fps is appended)
    bool fullscreen = false;        ///< on the primary monitor at its current video mode
    bool vsync = true;              ///< swap interval 1 when true, 0 when false
    bool resizable = true;          ///< the user may resize the window
    bool visible = true;            ///< false for tests that only need the window's framebuffer
};

/// Which EGL platform a headless context uses.
enum class EglPlatform {
    Auto,        // surfaceless (Mesa), else device, else the default display
    Surfaceless, // EGL_MESA_platform_surfaceless: Mesa, works without /dev/dri (llvmpipe)
    Device,      // EGL_EXT_platform_device: a GPU chosen by index (NVIDIA, Mesa)
    Default,     // eglGetDisplay(EGL_DEFAULT_DISPLAY)
};
template <>
struct EnumNames<EglPlatform> {
    static constexpr const char* kind = "EGL platform";
    static constexpr EnumName<EglPlatform> table[] = {{EglPlatform::Auto, "auto"},
                                                      {EglPlatform::Surfaceless, "surfaceless"},
                                                      {EglPlatform::Device, "device"},
                                                      {EglPlatform::Default, "default"}};
};
/// "auto", "surfaceless", "device", "default" (any case); throws te::Error listing them.
inline EglPlatform eglPlatformFromString(const std::string& name) {
    return fromString<EglPlatform>(name);
}

/// How a headless context finds its display.
struct EglOptions {
    EglPlatform platform = EglPlatform::Auto; ///< which EGL platform
    int device = 0; ///< index into eglQueryDevicesEXT's list for EglPlatform::Device
};

/// What createGlContext() makes.
struct ContextOptions {
    ContextMode mode = ContextMode::Auto; ///< window, headless, or a window when a display exists
    WindowOptions window{};               ///< for a window
    EglOptions egl{};                     ///< for a headless context
    bool debug = false; ///< ask for a debug context (KHR_debug messages to te::log)
};

/// What the driver reports once the context is current.
struct GlInfo {
    std::string vendor;   ///< GL_VENDOR
    std::string renderer; ///< GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string version;  ///< GL_VERSION
    std::string glsl;     ///< GL_SHADING_LANGUAGE_VERSION
    std::string platform; ///< "EGL 1.5 surfaceless (Mesa Project)", "GLFW 3.3.8 X11 GLX"
};

/// An OpenGL context made current on the calling thread (see the top of this file).
class GlContext {
public:
    virtual ~GlContext() = default;
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    /// Makes the context current on the calling thread.
    virtual void makeCurrent() = 0;
    /// True for a window (events, a default framebuffer to present).
    virtual bool isWindow() const = 0;
    /// Size of the default framebuffer in pixels; headless contexts have
    /// none (0 x 0) and render into framebuffer objects.
    virtual cv::Size framebufferSize() const = 0;
    /// Presents the default framebuffer (no-op headless).
    virtual void swapBuffers() {}
    /// Delivers pending window events to the callbacks (no-op headless).
    virtual void pollEvents() {}
    /// True once the user asked to close the window.
    virtual bool shouldClose() const { return false; }
    /// Sets the window title (windows only).
    virtual void setTitle(const std::string& /*title*/) {}
    /// Changes the swap interval (windows only).
    virtual void setVsync(bool /*on*/) {}
    /// Where pollEvents() delivers window events.
    void setCallbacks(EventCallbacks callbacks) { m_callbacks = std::move(callbacks); }
    /// The callbacks set last.
    const EventCallbacks& callbacks() const { return m_callbacks; }

    /// What the driver reported when the context was made.
    const GlInfo& info() const { return m_info; }

protected:
    GlContext() = default;
    /// Fills info() from glGetString; call with the context current.
    void queryInfo(std::string platform);

    EventCallbacks m_callbacks; ///< for the subclasses' event dispatch

private:
    GlInfo m_info;
};

/// True when a window system is reachable (DISPLAY or WAYLAND_DISPLAY set).
bool displayAvailable();

/// Creates the context `options.mode` asks for (Auto: a window when
/// displayAvailable(), else headless) and makes it current.
std::unique_ptr<GlContext> createGlContext(const ContextOptions& options);

} // namespace te
