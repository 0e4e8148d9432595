// WebGlContext: the browser's GlContext — a WebGL2 context on the page's
// <canvas id="canvas"> (emscripten's html5 API), with keyboard, mouse, wheel
// and resize events delivered to the EventCallbacks from pollEvents().
//
// WebGL2 is OpenGL ES 3.0, so render/ code written for GL 3.3 core ∩ ES 3.0
// runs unchanged. The canvas's drawing buffer follows its CSS size times
// devicePixelRatio, so framebufferSize() is in device pixels, and so are the
// mouse positions. The page owns the page: the context never closes
// (shouldClose() stays false) and swapBuffers() is a no-op, the browser
// presenting the canvas when the animation callback returns.
// Construction throws te::Error when the browser has no WebGL2.
//
//   auto gl = te::createGlContext({});   // under Emscripten: a WebGlContext
//   gl->setCallbacks({.key = [](te::Key k, te::KeyAction, int) { ... }});
//   // each animation frame: gl->pollEvents(); draw(); (no swap)
#pragma once

#include <memory>
#include <string>
#include <thirdeye/platform/GlContext.hpp>

namespace te {

/// A WebGL2 context on a page's canvas (the browser build's GlContext).
class WebGlContext final : public GlContext {
public:
    /// `selector` names the canvas (CSS selector). `options.width/height`
    /// size the drawing buffer only while the canvas has no layout size.
    explicit WebGlContext(const WindowOptions& options = {},
                          const std::string& selector = "#canvas");
    ~WebGlContext() override;

    void makeCurrent() override;
    bool isWindow() const override { return true; }
    cv::Size framebufferSize() const override;
    void pollEvents() override;
    /// Sets document.title.
    void setTitle(const std::string& title) override;

    /// Dispatch from the html5 C callbacks; not for users.
    struct Dispatch;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace te
