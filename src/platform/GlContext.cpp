#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/platform/GlContext.hpp>
#if defined(__EMSCRIPTEN__)
#include <GLES3/gl3.h>
#include <thirdeye/platform/WebGlContext.hpp>
#else
#include <epoxy/gl.h>
#include <thirdeye/platform/EglContext.hpp>
#include <thirdeye/platform/GlfwWindow.hpp>
#endif

namespace te {

namespace {

std::string glString(GLenum name) {
    const auto* s = glGetString(name);
    return s ? reinterpret_cast<const char*>(s) : "";
}

} // namespace

void GlContext::queryInfo(std::string platform) {
    m_info.vendor = glString(GL_VENDOR);
    m_info.renderer = glString(GL_RENDERER);
    m_info.version = glString(GL_VERSION);
    m_info.glsl = glString(GL_SHADING_LANGUAGE_VERSION);
    m_info.platform = std::move(platform);
#if !defined(__EMSCRIPTEN__) // a WebGL2 context is ES 3.0 by construction
    if (epoxy_gl_version() < 33)
        throw Error("OpenGL context: got version " + m_info.version + " (" + m_info.renderer +
                    "), ThirdEye needs OpenGL 3.3 core; update the graphics driver or use "
                    "Mesa (llvmpipe)");
#endif
}

bool displayAvailable() {
#if defined(__EMSCRIPTEN__)
    return true; // the page's canvas
#else
    const char* x = std::getenv("DISPLAY");
    const char* w = std::getenv("WAYLAND_DISPLAY");
    return (x && *x) || (w && *w);
#endif
}

std::unique_ptr<GlContext> createGlContext(const ContextOptions& options) {
#if defined(__EMSCRIPTEN__)
    // The page has one canvas; screen.mode (window or headless) does not
    // apply: a page always shows what it renders.
    return std::make_unique<WebGlContext>(options.window);
#else
    ContextMode mode = options.mode;
    if (mode == ContextMode::Auto)
        mode = displayAvailable() ? ContextMode::Window : ContextMode::Headless;
    if (mode == ContextMode::Window) {
        if (!displayAvailable())
            throw Error("screen.mode = window: no display (neither DISPLAY nor WAYLAND_DISPLAY is "
                        "set); use screen.mode = headless (or --headless), or run under xvfb-run");
        return std::make_unique<GlfwWindow>(options.window, options.debug);
    }
    return std::make_unique<EglContext>(options.egl, options.debug);
#endif
}

} // namespace te
