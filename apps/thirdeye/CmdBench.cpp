// thirdeye bench: the thesis's measurements (§6.3) as one command — the
// three cases against the number of objects, per-stage times, sequential
// against pipelined, colour conversion and tracking against OpenCV — written
// as JSON, Markdown and SVG charts (docs/benchmarks.md).
#include "Command.hpp"

#include <bench/BenchRunner.hpp>
#include <bench/Progress.hpp>
#include <bench/Report.hpp>
#include <bench/TrackingCommon.hpp>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>

namespace te::cli {

namespace {

struct BenchArgs {
    std::vector<std::string> configs, overrides;
    std::string out = "bench-results", objects = "1,10,100,1000", cases = "all", size;
    int frames = -1, warmup = -1, comparisonFrames = -1;
    double seconds = 0;
    bool quick = false, window = false, noPipeline = false, noConversion = false,
         noTracking = false;
};

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream in(s);
    std::string item;
    while (std::getline(in, item, ','))
        if (!item.empty())
            out.push_back(item);
    return out;
}

std::vector<int> parseObjects(const std::string& s) {
    std::vector<int> out;
    for (const auto& item : split(s)) {
        std::size_t used = 0;
        int n = 0;
        try {
            n = std::stoi(item, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != item.size() || n < 1 || n > 100000)
            throw Error("--objects: '" + item +
                        "' is not a count from 1 to 100000 (use e.g. --objects 1,10,100)");
        out.push_back(n);
    }
    if (out.empty())
        throw Error("--objects: give at least one count, e.g. --objects 1,10,100");
    return out;
}

int runBench(const BenchArgs& a) {
    bench::BenchOptions o;
    o.quick = a.quick;
    o.objects = parseObjects(a.objects);
    if (a.cases != "all") {
        o.cases.clear();
        for (const auto& c : split(a.cases)) {
            try {
                o.cases.push_back(benchCaseFromString(c));
            } catch (const Error& e) {
                throw Error(std::string("--case: ") + e.what() + " (or all)");
            }
        }
        if (o.cases.empty())
            throw Error("--case: give still, tracking, streaming or all");
    }
    // --quick: a few frames of everything, small, for CI and a first look.
    o.size = !a.size.empty() ? bench::parseSize(a.size) : a.quick ? cv::Size(640, 360) : o.size;
    // --seconds alone measures for that long (no frame cap).
    o.frames = a.frames >= 0 ? a.frames : a.seconds > 0 ? 0 : a.quick ? 3 : o.frames;
    o.warmup = a.warmup >= 0 ? a.warmup : a.quick ? 2 : o.warmup;
    o.comparisonFrames = a.comparisonFrames > 0 ? a.comparisonFrames
                         : a.quick              ? 3
                                                : o.comparisonFrames;
    o.seconds = a.seconds;
    if (o.frames == 0 && o.seconds <= 0)
        throw Error("--frames 0 needs --seconds S (measure for a duration)");
    o.headless = !a.window;
    o.pipeline = !a.noPipeline;
    o.conversion = !a.noConversion;
    o.tracking = !a.noTracking;
    for (const auto& c : a.configs)
        o.configFiles.emplace_back(c);
    o.overrides = a.overrides;

    bench::prepareReportDirectory(a.out, "--out"); // fail before a long run, not after
    bench::ProgressBar bar;
    o.progress = [&](double f, const std::string& what) { bar.update(f, what); };
    // Each run sets up an app; its info lines (GL renderer, ...) would
    // repeat for every run and break the progress bar.
    const LogLevel level = logLevel();
    if (level < LogLevel::Warning)
        setLogLevel(LogLevel::Warning);
    nlohmann::json results;
    try {
        results = bench::runBenchmark(o);
    } catch (...) {
        bar.done();
        setLogLevel(level);
        throw;
    }
    setLogLevel(level);
    bar.done();
    const auto files = bench::writeReport(results, a.out, "--out");

    std::cout << "thirdeye bench: " << results["machine"]["cpu"].get<std::string>() << ", "
              << results["machine"]["gl"]["renderer"].get<std::string>() << "\n";
    for (const auto& run : results["runs"]) {
        char line[160];
        std::snprintf(line, sizeof line, "  %-10s %5d objects  %-10s %8.1f fps\n",
                      run["case"].get<std::string>().c_str(), run["objects"].get<int>(),
                      run["mode"].get<std::string>().c_str(), run["fps"].get<double>());
        std::cout << line;
    }
    for (const auto& p : results["pipelining"]) {
        char line[160];
        std::snprintf(line, sizeof line, "  pipelined / sequential, %d objects: %.2fx\n",
                      p["objects"].get<int>(), p["ratio"].get<double>());
        std::cout << line;
    }
    std::cout << "  resident memory: " << results["memory"]["rss_start_kib"].get<std::int64_t>()
              << " KiB at the start, " << results["memory"]["rss_end_kib"].get<std::int64_t>()
              << " KiB at the end\n";
    for (const auto& f : files)
        std::cout << "wrote " << f.string() << "\n";
    return 0;
}

} // namespace

Command addBenchCommand(CLI::App& app) {
    auto a = std::make_shared<BenchArgs>();
    CLI::App* cmd = app.add_subcommand(
        "bench", "Benchmark: fps and per-stage times for the still, tracking and streaming cases "
                 "against the number of objects; JSON, Markdown and SVG charts "
                 "(docs/benchmarks.md)");
    cmd->add_option("configs", a->configs,
                    "Configuration files (.plf, merged in order), e.g. to benchmark a video: "
                    "input = { mode = video; videofile = clip.mp4; }");
    cmd->add_option("--set", a->overrides,
                    "Override a parameter: path=value, e.g. --set input.mode=video --set "
                    "input.videofile=clip.mp4 (repeatable)")
        ->type_name("PATH=VALUE")
        ->allow_extra_args(false);
    cmd->add_option("--out", a->out, "Folder for bench.json, bench.md and the SVG charts")
        ->capture_default_str();
    cmd->add_flag("--quick", a->quick,
                  "A few frames of everything at 640x360 (checks it runs; figures are rough)");
    cmd->add_option("--objects", a->objects, "Object counts, comma-separated")
        ->capture_default_str();
    cmd->add_option("--case", a->cases,
                    "Cases, comma-separated: still, tracking, streaming, or all")
        ->capture_default_str();
    cmd->add_option("--frames", a->frames,
                    "Measured frames per run (default 60; --quick: 3); with --seconds, a cap "
                    "(default: none)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--seconds", a->seconds, "Measure each run for this many seconds")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--warmup", a->warmup,
                    "Frames run before measuring, excluded (default 5; --quick: 2)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--size", a->size,
                    "Input (and render) size WIDTHxHEIGHT (default 1920x1080; --quick: 640x360)");
    cmd->add_option("--comparison-frames", a->comparisonFrames,
                    "Frames for the colour-conversion and tracking comparisons (default 24)")
        ->check(CLI::PositiveNumber);
    cmd->add_flag("--window", a->window, "Render in a window (default: headless, EGL)");
    cmd->add_flag("--no-pipeline", a->noPipeline, "Skip the pipelined streaming runs");
    cmd->add_flag("--no-conversion", a->noConversion, "Skip the colour-conversion comparison");
    cmd->add_flag("--no-tracking", a->noTracking, "Skip the tracking comparison");
    return {cmd, [a]() -> int { return runBench(*a); }};
}

} // namespace te::cli
