// runApp(): the main() of every ThirdEye program — argument parsing, Ctrl-C,
// error printing, and --defaults / --check (the program's own schema, so a
// program's keys can be listed and its files checked without running it).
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
    bool defaults = false, check = false;
    cli.add_option("config", files, "Configuration files (.plf), merged in order");
    auto* defaultsOpt = cli.add_flag(
        "--defaults", defaults,
        "Print every parameter this program accepts with its default and doc (as .plf), exit");
    cli.add_flag("--check", check,
                 "Validate the configuration (files, --set and the flags), print it merged with "
                 "each value's origin, exit")
        ->excludes(defaultsOpt);
    cli.add_option("--set", args.overrides, "Override a parameter: path=value (repeatable)")
        ->type_name("PATH=VALUE");
    auto* framesOpt =
        cli.add_option("--frames", frames, "Stop after N frames")->check(CLI::PositiveNumber);
    cli.add_flag("--headless", args.headless, "Render without a window (EGL)");
    auto* outputOpt = cli.add_option("--output", output,
                                     "Write a video (.mp4/.avi/.mkv/.y4m), a still (.png) or a PNG "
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
    if (defaults || check) {
        // Only the schema and the files: no window, no input opened.
        try {
            const Schema schema = app.declaredSchema();
            if (defaults) {
                std::cout << schema.defaultsText();
                return 0;
            }
            const ParameterList pl =
                loadConfiguration(schema, args.configFiles, args.allOverrides());
            std::cout << "# Valid: ";
            if (files.empty())
                std::cout << "(no files)";
            for (std::size_t i = 0; i < files.size(); ++i)
                std::cout << (i ? ", " : "") << files[i];
            std::cout << ". Merged configuration, each value with its origin:\n";
            pl.printAll(std::cout);
            return 0;
        } catch (const Error& e) {
            std::cerr << program << ": error: " << e.what() << '\n';
            return 1;
        }
    }
    return runApp(app, args, program);
}

} // namespace te
