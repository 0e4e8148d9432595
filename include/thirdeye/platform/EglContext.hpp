// EglContext: a headless OpenGL 3.3 core context through EGL — no window,
// no X server. Rendering goes into framebuffer objects (te::Framebuffer).
//
// On Mesa it uses the surfaceless platform, which works with llvmpipe and
// without /dev/dri (CI); on GPU machines the EGL device platform picks a GPU
// by index. Construction throws te::Error naming the platform tried and the
// EGL error when no display or context can be had.
//
//   te::EglContext gl({.platform = te::EglPlatform::Surfaceless});
//   te::Framebuffer fb({640, 480});  // render/
#pragma once

#include <memory>
#include <string>
#include <thirdeye/platform/GlContext.hpp>
#include <vector>

namespace te {

/// A headless OpenGL 3.3 core context through EGL (no display, no window):
/// everything is drawn into framebuffer objects.
class EglContext final : public GlContext {
public:
    /// Opens the display `options` chooses and makes the context current;
    /// throws te::Error naming what EGL refused. `debug`: KHR_debug to te::log.
    explicit EglContext(const EglOptions& options = {}, bool debug = false);
    ~EglContext() override;

    void makeCurrent() override;
    bool isWindow() const override { return false; }
    cv::Size framebufferSize() const override { return {0, 0}; }

    /// The EGL devices eglQueryDevicesEXT reports, one line each
    /// ("0: EGL_MESA_device_software ..."); empty when unsupported.
    static std::vector<std::string> listDevices();

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace te
