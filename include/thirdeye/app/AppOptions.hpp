// AppOptions: the application's own configuration — `screen` (window or
// headless, thesis Program 3), `app` (run loop), `output` (files written) and
// the top-level `demo` key — with their schema declaration and reader.
//
//   screen = { mode = auto; width = 1280; height = 720; isfullscreen = false; }
//   app    = { frames = 0; fpslimit = 0; }
//   output = { video = out/demo.mp4; still = out/demo.png; }
//
//   te::Schema s; te::declareAppParameters(s);  // describe() through a declaring Binder
//   te::AppOptions o = te::appOptions(pl);    // pl validated against s
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/platform/GlContext.hpp>

namespace te {

/// Where the rendered frames go (output.*).
struct OutputOptions {
    std::filesystem::path video{}; ///< .mp4/.avi/.mkv written with cv::VideoWriter; empty = none
    std::string codec = "mp4v";    ///< FOURCC for the video
    double fps = 0;                ///< video frame rate; 0 = the input's (30 when unknown)
    std::string images{};          ///< PNG sequence pattern with one %d (e.g. out/f%04d.png)
    std::filesystem::path still{}; ///< PNG of the last frame, written at the end
    std::filesystem::path screenshots = "screenshots"; ///< where the S key saves
};

/// How the app runs (app.*, screen.*, output.*).
struct AppOptions {
    ContextOptions context{};   ///< screen.* (mode, window, EGL)
    OutputOptions output{};     ///< output.*
    std::string demo = "model"; ///< the demo `thirdeye run` starts (the `demo` key)
    std::int64_t frames = 0;    ///< stop after this many frames (0 = when the input ends)
    double fpsLimit = 0;        ///< at most this many frames per second (0 = no limit)
    bool finishStages = true; ///< glFinish after GL stages so GPU time is counted where it is spent
    bool printStats = true;   ///< print the per-stage timing table at the end
    bool pipeline = false;    ///< read and track the next frame on a worker while rendering
};

class Binder;
/// Declares or reads windowtitle, demo and the screen, app and output groups.
void describe(Binder& b, AppOptions& options);
void declareAppParameters(Schema& schema);
AppOptions appOptions(const ParameterList& pl);

} // namespace te
