// thirdeye info: what this machine offers ThirdEye — the OpenGL driver
// (headless through EGL, and the window system when a display exists), EGL
// devices, cameras under /dev/video*, library versions.
#include "Command.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/core/version.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/platform/EglContext.hpp>
#include <thirdeye/platform/GlContext.hpp>
#include <thirdeye/render/EmbeddedShaders.hpp>

namespace te::cli {

namespace {

void printGl(const char* what, const GlInfo& i) {
    std::cout << what << ":\n"
              << "  vendor:   " << i.vendor << "\n"
              << "  renderer: " << i.renderer << "\n"
              << "  version:  " << i.version << "\n"
              << "  GLSL:     " << i.glsl << "\n"
              << "  via:      " << i.platform << "\n";
}

std::string readLine(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::string s;
    std::getline(in, s);
    return s;
}

} // namespace

Command addInfoCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand(
        "info", "Show the OpenGL driver (headless and windowed), EGL devices and cameras found");
    return {cmd, []() -> int {
                int rc = 0;
                std::cout << "thirdeye 0.1.0, OpenCV " << CV_VERSION << ", "
                          << embeddedShaderNames().size() << " embedded shaders\n";
                try {
                    EglContext gl;
                    printGl("OpenGL, headless (EGL)", gl.info());
                } catch (const Error& e) {
                    std::cout << "OpenGL, headless (EGL): unavailable\n  " << e.what() << "\n";
                    rc = 1;
                }
                const auto devices = EglContext::listDevices();
                std::cout << "EGL devices: " << devices.size() << "\n";
                for (const auto& d : devices)
                    std::cout << "  " << d << "\n";
                if (displayAvailable()) {
                    try {
                        auto w = createGlContext({.mode = ContextMode::Window,
                                                  .window = {.width = 64,
                                                             .height = 64,
                                                             .title = "thirdeye info",
                                                             .visible = false}});
                        printGl("OpenGL, window", w->info());
                    } catch (const Error& e) {
                        std::cout << "OpenGL, window: unavailable\n  " << e.what() << "\n";
                    }
                } else {
                    std::cout << "OpenGL, window: no display (DISPLAY/WAYLAND_DISPLAY unset)\n";
                }
                std::vector<std::string> cams;
                std::error_code ec;
                for (const auto& e : std::filesystem::directory_iterator("/dev", ec)) {
                    const std::string n = e.path().filename().string();
                    if (n.rfind("video", 0) == 0)
                        cams.push_back(n);
                }
                std::sort(cams.begin(), cams.end());
                std::cout << "cameras: " << cams.size() << (cams.empty() ? " (no /dev/video*)" : "")
                          << "\n";
                for (const auto& c : cams) {
                    const std::string name = readLine("/sys/class/video4linux/" + c + "/name");
                    std::cout << "  /dev/" << c << (name.empty() ? "" : "  " + name)
                              << "  (input.mode = camera; input.cameraindex = " << c.substr(5)
                              << ")\n";
                }
                return rc;
            }};
}

} // namespace te::cli
