// thirdeye info: what this machine offers ThirdEye — the OpenGL driver
// (headless through EGL, and the window system when a display exists), EGL
// devices, cameras under /dev/video*, library versions.
//   thirdeye info          as text
//   thirdeye info --json   one JSON object, field names stable (docs/tracking.md, "Scripting"):
//     {"thirdeye", "opencv", "embeddedShaders",
//      "headless": {"available", "error", "vendor", "renderer", "version", "glsl", "via"},
//      "window": {... as headless, "reason" when there is no display},
//      "eglDevices": [string], "cameras": [{"device", "name", "cameraIndex"}]}
#include "Command.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/core/version.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Version.hpp>
#include <thirdeye/platform/EglContext.hpp>
#include <thirdeye/platform/GlContext.hpp>
#include <thirdeye/render/EmbeddedShaders.hpp>

namespace te::cli {

namespace {

using nlohmann::json;

json glJson(const GlInfo& i) {
    return {{"available", true},    {"vendor", i.vendor}, {"renderer", i.renderer},
            {"version", i.version}, {"glsl", i.glsl},     {"via", i.platform}};
}

json unavailable(const std::string& error) {
    return {{"available", false}, {"error", error}};
}

std::string readLine(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::string s;
    std::getline(in, s);
    return s;
}

// Everything `info` reports, gathered once and printed as text or JSON.
json gather() {
    json j = {{"thirdeye", te::versionString},
              {"opencv", CV_VERSION},
              {"embeddedShaders", embeddedShaderNames().size()}};
    try {
        EglContext gl;
        j["headless"] = glJson(gl.info());
    } catch (const Error& e) {
        j["headless"] = unavailable(e.what());
    }
    j["eglDevices"] = EglContext::listDevices();
    if (displayAvailable()) {
        try {
            auto w = createGlContext(
                {.mode = ContextMode::Window,
                 .window = {
                     .width = 64, .height = 64, .title = "thirdeye info", .visible = false}});
            j["window"] = glJson(w->info());
        } catch (const Error& e) {
            j["window"] = unavailable(e.what());
        }
    } else {
        j["window"] = {{"available", false},
                       {"reason", "no display (DISPLAY/WAYLAND_DISPLAY unset)"}};
    }
    std::vector<std::string> cams;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator("/dev", ec)) {
        const std::string n = e.path().filename().string();
        if (n.rfind("video", 0) == 0)
            cams.push_back(n);
    }
    std::sort(cams.begin(), cams.end());
    j["cameras"] = json::array();
    for (const auto& c : cams)
        j["cameras"].push_back({{"device", "/dev/" + c},
                                {"name", readLine("/sys/class/video4linux/" + c + "/name")},
                                {"cameraIndex", c.substr(5)}});
    return j;
}

void printGl(const char* what, const json& i) {
    if (!i["available"].get<bool>()) {
        std::cout << what << ": "
                  << (i.contains("reason") ? i["reason"].get<std::string>()
                                           : "unavailable\n  " + i["error"].get<std::string>())
                  << "\n";
        return;
    }
    std::cout << what << ":\n"
              << "  vendor:   " << i["vendor"].get<std::string>() << "\n"
              << "  renderer: " << i["renderer"].get<std::string>() << "\n"
              << "  version:  " << i["version"].get<std::string>() << "\n"
              << "  GLSL:     " << i["glsl"].get<std::string>() << "\n"
              << "  via:      " << i["via"].get<std::string>() << "\n";
}

} // namespace

Command addInfoCommand(CLI::App& app) {
    auto asJson = std::make_shared<bool>(false);
    CLI::App* cmd = app.add_subcommand(
        "info", "Show the OpenGL driver (headless and windowed), EGL devices and cameras found");
    cmd->add_flag("--json", *asJson, "Print one JSON object (stable field names) instead of text");
    return {cmd, [asJson]() -> int {
                const json j = gather();
                const int rc = j["headless"]["available"].get<bool>() ? 0 : 1;
                if (*asJson) {
                    std::cout << j.dump(2) << "\n";
                    return rc;
                }
                std::cout << "thirdeye " << j["thirdeye"].get<std::string>() << ", OpenCV "
                          << j["opencv"].get<std::string>() << ", " << j["embeddedShaders"]
                          << " embedded shaders\n";
                printGl("OpenGL, headless (EGL)", j["headless"]);
                std::cout << "EGL devices: " << j["eglDevices"].size() << "\n";
                for (const auto& d : j["eglDevices"])
                    std::cout << "  " << d.get<std::string>() << "\n";
                printGl("OpenGL, window", j["window"]);
                std::cout << "cameras: " << j["cameras"].size()
                          << (j["cameras"].empty() ? " (no /dev/video*)" : "") << "\n";
                for (const auto& c : j["cameras"]) {
                    const std::string name = c["name"].get<std::string>();
                    std::cout << "  " << c["device"].get<std::string>()
                              << (name.empty() ? "" : "  " + name)
                              << "  (input.mode = camera; input.cameraindex = "
                              << c["cameraIndex"].get<std::string>() << ")\n";
                }
                return rc;
            }};
}

} // namespace te::cli
