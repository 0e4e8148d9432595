// runApp(): the main() of every ThirdEye program — argument parsing, Ctrl-C,
// error printing.
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <iostream>
#include <thirdeye/app/App.hpp>
#include <thirdeye/core/Error.hpp>

namespace te {

namespace {

// A signal handler can only touch lock-free atomics: this flag is the one
// process-wide state, set by SIGINT/SIGTERM and polled by App::step().
std::atomic<bool> g_interrupted{false};

extern "C" void onInterrupt(int) {
    g_interrupted.store(true);
}

} // namespace

int runApp(App& app, const AppArguments& args, const std::string& program) {
    g_interrupted = false;
    auto previousInt = std::signal(SIGINT, onInterrupt);
    auto previousTerm = std::signal(SIGTERM, onInterrupt);
    int rc = 1;
    try {
        app.setArguments(args);
        app.setStopFlag(&g_interrupted);
        rc = app.run();
    } catch (const Error& e) {
        std::cerr << program << ": error: " << e.what() << '\n';
        rc = 1;
    }
    std::signal(SIGINT, previousInt);
    std::signal(SIGTERM, previousTerm);
    return rc;
}

int runApp(App& app, int argc, char** argv) {
    const std::string program =
        argc > 0 ? std::filesystem::path(argv[0]).filename().string() : "app";
    CLI::App cli{program + ": a ThirdEye application"};
    AppArguments args;
    std::vector<std::string> files;
    std::int64_t frames = 0;
    std::string output;
    cli.add_option("config", files, "Configuration files (.plf), merged in order");
    cli.add_option("--set", args.overrides, "Override a parameter: path=value (repeatable)")
        ->type_name("PATH=VALUE");
    auto* framesOpt =
        cli.add_option("--frames", frames, "Stop after N frames")->check(CLI::PositiveNumber);
    cli.add_flag("--headless", args.headless, "Render without a window (EGL)");
    auto* outputOpt = cli.add_option("--output", output,
                                     "Write a video (.mp4/.avi/.mkv), a still (.png) or a PNG "
                                     "sequence (pattern with %d)");
    try {
        cli.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return cli.exit(e) == 0 ? 0 : 2;
    }
    args.configFiles.assign(files.begin(), files.end());
    if (framesOpt->count())
        args.frames = frames;
    if (outputOpt->count())
        args.output = output;
    return runApp(app, args, program);
}

} // namespace te
