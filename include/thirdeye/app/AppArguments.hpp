// AppArguments: what the command line gives an app (`thirdeye run`, or a
// demo's own main through te::runApp) — configuration files, --set
// overrides and the shorthand flags, turned into overrides in one place.
//
//   te::AppArguments a{.configFiles = {"configs/shadow.plf"}, .headless = true};
//   a.output = "out/demo.mp4";
//   a.allOverrides(); // {"screen.mode=headless", "output.video=\"out/demo.mp4\""}
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace te {

/// What the command line gives an app (thirdeye run, or a demo's own main).
struct AppArguments {
    std::vector<std::filesystem::path> configFiles; ///< .plf files, merged in order
    std::vector<std::string> overrides;             ///< "--set k=v", applied after the files
    std::optional<std::int64_t> frames;             ///< --frames N   -> app.frames
    bool headless = false;                          ///< --headless   -> screen.mode = headless
    std::optional<std::filesystem::path> output;    ///< --output: .mp4/.avi/.mkv video, .png still,
                                                    ///< a pattern with %d: PNG sequence
    /// Every override in order: --set ones, then those of the flags above.
    /// Throws te::Error for an --output of unknown kind.
    std::vector<std::string> allOverrides() const;
};

} // namespace te
