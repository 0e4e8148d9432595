// GlfwWindow: a window with an OpenGL 3.3 core context, keyboard and mouse
// events and resizing, through GLFW (X11 or Wayland).
//
// GLFW is initialised by the first window and terminated with the last one.
// GLFW requires windows to be created and their events polled on the main
// thread. Construction throws te::Error (with GLFW's description) when there
// is no display or the context cannot be created.
//
//   te::GlfwWindow w({.width = 1280, .height = 720, .title = "demo"});
//   while (!w.shouldClose()) { draw(); w.swapBuffers(); w.pollEvents(); }
#pragma once

#include <memory>
#include <thirdeye/platform/GlContext.hpp>

namespace te {

/// A window with an OpenGL 3.3 core context through GLFW (X11 or Wayland).
class GlfwWindow final : public GlContext {
public:
    /// Opens the window and makes its context current; throws te::Error when
    /// there is no display or GLFW fails. `debug`: KHR_debug to te::log.
    explicit GlfwWindow(const WindowOptions& options = {}, bool debug = false);
    ~GlfwWindow() override;

    void makeCurrent() override;
    bool isWindow() const override { return true; }
    cv::Size framebufferSize() const override;
    void swapBuffers() override;
    void pollEvents() override;
    bool shouldClose() const override;
    void setTitle(const std::string& title) override;
    void setVsync(bool on) override;
    /// Asks the window to close (shouldClose() becomes true).
    void requestClose();

    /// Dispatch from GLFW's C callbacks; not for users.
    struct Dispatch;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace te
