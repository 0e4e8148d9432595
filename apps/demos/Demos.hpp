// The demos `thirdeye run` can start, found by name (the `demo` key).
//
// Each demo lives in apps/demos/<name>/<name>.cpp and defines
//   te::demos::DemoInfo te::demos::<name>Demo();
// The list below is generated from the folders present (see CMakeLists.txt),
// so adding a demo touches no shared file.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <thirdeye/app/App.hpp>
#include <thirdeye/config/Schema.hpp>
#include <vector>

namespace te::demos {

struct DemoInfo {
    std::string name;
    std::string description;
    std::unique_ptr<App> (*create)() = nullptr;
};

/// Every demo built into this program, sorted by name.
std::vector<DemoInfo> all();
/// The demo called `name`; throws te::Error listing the known names.
DemoInfo find(std::string_view name);

/// What `thirdeye config` prints and docs/configuration.md documents: the
/// framework's parameters and those of the feature modules the demos use
/// (the effects).
Schema documentedSchema();

/// Every key the demo `name` accepts (framework, effects it uses, its own):
/// the schema `thirdeye run` validates its configuration against. Throws
/// te::Error for an unknown name, like find().
Schema schemaOf(std::string_view name);

/// The demo a configuration runs: the `demo` key of the files merged in
/// order, then of the `path=value` overrides (later wins), read without a
/// schema; the `demo` default ("model") when none names one.
std::string demoNamedIn(const std::vector<std::filesystem::path>& files,
                        const std::vector<std::string>& overrides);

/// Where `thirdeye run NAME` finds a demo's configuration: `arg` itself when
/// it is a file, else for a bare name (`model`, `model.plf`) the file
/// NAME.plf in $THIRDEYE_CONFIGS, beside the program in
/// ../share/thirdeye/configs (an installed thirdeye), or in the source tree's
/// configs/; `arg` unchanged when none has it (the loader reports it).
std::filesystem::path findConfig(const std::string& arg);

/// docs/configuration.md (`thirdeye config --markdown`): documentedSchema()'s
/// reference, then for each demo the keys it adds, with that demo's defaults.
std::string referenceMarkdown();

} // namespace te::demos
