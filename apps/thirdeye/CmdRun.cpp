// thirdeye run: runs a demo (the `demo` key of the configuration) on the
// configured input, in a window or headless, optionally writing files.
//   thirdeye run configs/model.plf      (or `thirdeye run model`: demos::findConfig)
//   thirdeye run configs/model.plf --headless --frames 90 --output out/demo.mp4
//   thirdeye run --list-demos
#include "Command.hpp"

#include <Demos.hpp>
#include <iostream>
#include <memory>
#include <thirdeye/app/App.hpp>
#include <thirdeye/app/AppOptions.hpp>
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/core/Error.hpp>

namespace te::cli {

namespace {

struct RunArgs {
    std::vector<std::string> files;
    std::vector<std::string> overrides;
    std::int64_t frames = 0;
    bool headless = false;
    std::string output;
    std::string demo;
    bool list = false;
};

} // namespace

Command addRunCommand(CLI::App& app) {
    auto a = std::make_shared<RunArgs>();
    CLI::App* cmd = app.add_subcommand(
        "run", "Run a demo: frames in, markers tracked, virtual content drawn, shown or written");
    cmd->add_option("config", a->files,
                    "Configuration files (.plf), merged in order; the `demo` key picks the demo");
    cmd->add_option("--set", a->overrides,
                    "Override a parameter after the files: path=value, e.g. --set "
                    "input.mode=video (repeatable)")
        ->type_name("PATH=VALUE")
        ->allow_extra_args(false);
    auto* frames = cmd->add_option("--frames", a->frames, "Stop after N frames (app.frames)")
                       ->check(CLI::PositiveNumber);
    cmd->add_flag("--headless", a->headless,
                  "Render off-screen through EGL, without a window (screen.mode = headless)");
    auto* output = cmd->add_option("--output", a->output,
                                   "Write a video (.mp4/.avi/.mkv, or .y4m uncompressed), a still "
                                   "of the last frame (.png), or "
                                   "a PNG sequence "
                                   "(a pattern with %d, e.g. out/f%04d.png)");
    cmd->add_option("--demo", a->demo, "Demo to run, instead of the configuration's `demo`");
    cmd->add_flag("--list-demos", a->list, "List the demos and exit");

    return {cmd, [a, frames, output]() -> int {
                if (a->list) {
                    for (const auto& d : demos::all())
                        std::cout << d.name << "\t" << d.description << "\n";
                    return 0;
                }
                AppArguments args;
                for (const auto& f : a->files) // `thirdeye run model`: configs/model.plf
                    args.configFiles.push_back(demos::findConfig(f));
                args.overrides = a->overrides;
                if (!a->demo.empty())
                    args.overrides.push_back("demo=" + a->demo);
                if (frames->count())
                    args.frames = a->frames;
                args.headless = a->headless;
                if (output->count())
                    args.output = a->output;

                // The demo decides the schema, so find its name first from
                // the raw files and overrides (validated fully by the app).
                ParameterList raw;
                for (const auto& f : args.configFiles)
                    raw.load(f);
                for (const auto& o : args.overrides)
                    raw.applyOverride(o);
                std::string name = AppOptions{}.demo; // the default, unless given
                Binder::reading(raw).field("demo", &name, "");
                const demos::DemoInfo demo = demos::find(name);
                std::unique_ptr<App> instance = demo.create();
                return runApp(*instance, args, "thirdeye run");
            }};
}

} // namespace te::cli
