// thirdeye track: runs only the input and the tracker, on any source, and
// writes what was found per frame as JSON lines (one object per frame), then
// a summary (frames, detection rate per id, ms per frame) to stderr — so
// tracking results can be scripted and compared.
//   thirdeye track --frames 100                      (the default synthetic scene)
//   thirdeye track configs/model.plf --frames 100
//   thirdeye track photo.jpg --set tracker.aruco.dictionary=DICT_4X4_50
//   thirdeye track clip.mp4 --set tracker.video.enabled=true --output clip.jsonl
//
// Each line: {"frame", "time", "fullSearch", "ms", "markers": [{"id",
// "corners" [[x, y] x4], "center", "rvec", "tvec", "modelMatrix" (16 values,
// column-major, marker -> OpenGL camera), "reprojectionError",
// "ambiguous", "hamming", "decisionMargin" (-1: not reported by the backend)}], "board": {...} or
// null}. Conventions: docs/tracking.md.
// --output writes to a temporary file renamed into place when complete.
// Progress goes to stderr while it is a terminal; --quiet drops it and the
// summary; --summary-json FILE writes the summary as one JSON object
// (fields in docs/tracking.md, "Scripting").
#include "Command.hpp"

#include <Demos.hpp>
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <thirdeye/app/Parameters.hpp>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/config/Value.hpp>
#include <thirdeye/core/AtomicFile.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/core/Stats.hpp>
#include <thirdeye/input/InputOptions.hpp>
#include <thirdeye/tracking/DictionaryProbe.hpp>
#include <thirdeye/tracking/Tracker.hpp>
#include <unistd.h>

namespace te::cli {

namespace {

struct TrackArgs {
    std::vector<std::string> inputs;
    std::vector<std::string> overrides;
    std::int64_t frames = 0;
    std::string output;
    std::string summaryJson;
    bool quiet = false;
};

std::atomic<bool> g_stop{false};
extern "C" void onSignal(int) {
    g_stop = true;
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

bool isImage(const std::string& ext) {
    for (const char* e :
         {".jpg", ".jpeg", ".png", ".bmp", ".tif", ".tiff", ".webp", ".pgm", ".ppm", ".pnm"})
        if (ext == e)
            return true;
    return false;
}

// Splits the positional arguments into configuration files and input files;
// input files become input.* overrides placed before the user's --set.
void classify(const std::vector<std::string>& inputs, std::vector<std::filesystem::path>& configs,
              std::vector<std::string>& overrides) {
    std::vector<std::string> images, videos;
    for (const auto& in : inputs) {
        const std::string ext = lower(std::filesystem::path(in).extension().string());
        if (ext == ".plf")
            configs.emplace_back(in);
        else if (isImage(ext))
            images.push_back(in);
        else
            videos.push_back(in);
    }
    if (!images.empty() && !videos.empty())
        throw Error("give images or one video, not both (got '" + images.front() + "' and '" +
                    videos.front() + "')");
    if (videos.size() > 1)
        throw Error("give one video file (got '" + videos[0] + "' and '" + videos[1] + "')");
    if (!images.empty()) {
        std::string list;
        for (const auto& i : images)
            list += (list.empty() ? "" : ", ") + te::plfQuote(i);
        overrides.push_back("input.mode=image");
        overrides.push_back("input.imagelist=" + list);
    } else if (!videos.empty()) {
        overrides.push_back("input.mode=video");
        overrides.push_back("input.videofile=" + te::plfQuote(videos[0]));
    }
}

nlohmann::json vec(const cv::Vec3d& v) {
    return {v[0], v[1], v[2]};
}

nlohmann::json mat(const glm::mat4& m) {
    nlohmann::json a = nlohmann::json::array();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            a.push_back(m[c][r]);
    return a;
}

nlohmann::json frameJson(const Frame& f, const TrackingResult& r, bool haveBoard, double ms) {
    nlohmann::json markers = nlohmann::json::array();
    for (const MarkerInfo& m : r.markers) {
        nlohmann::json corners = nlohmann::json::array();
        for (const auto& c : m.corners)
            corners.push_back({c.x, c.y});
        markers.push_back({{"id", m.id},
                           {"corners", corners},
                           {"center", {m.center.x, m.center.y}},
                           {"rvec", vec(m.rvec)},
                           {"tvec", vec(m.tvec)},
                           {"modelMatrix", mat(m.modelMatrix)},
                           {"reprojectionError", m.reprojectionError},
                           {"ambiguous", m.ambiguous},
                           {"hamming", m.hamming},
                           {"decisionMargin", m.decisionMargin}});
    }
    nlohmann::json board = nullptr;
    if (haveBoard) {
        board = {{"found", r.board.found},
                 {"markersUsed", r.board.markersUsed},
                 {"pointsUsed", r.board.pointsUsed}};
        if (r.board.found) {
            board["rvec"] = vec(r.board.rvec);
            board["tvec"] = vec(r.board.tvec);
            board["modelMatrix"] = mat(r.board.modelMatrix);
            board["reprojectionError"] = r.board.reprojectionError;
            board["fromCharucoCorners"] = r.board.fromCharucoCorners;
        }
    }
    return {{"frame", f.index}, {"time", f.mediaTime}, {"fullSearch", r.fullSearch},
            {"ms", ms},         {"markers", markers},  {"board", board}};
}

// The JSON lines go to stdout, or to --output through its temporary name
// (renamed into place by commit(), removed if the run fails).
class OutputFile {
public:
    explicit OutputFile(const std::string& path) {
        if (path.empty())
            return;
        m_file.emplace(path, "--output");
        m_out.open(m_file->temp());
        if (!m_out)
            throw Error("--output: cannot write '" + path + "': " + std::strerror(errno) +
                        " (does the folder exist?)");
    }
    std::ostream& stream() { return m_file ? m_out : std::cout; }
    void commit() {
        if (!m_file)
            return;
        errno = 0;
        m_out.close();
        if (!m_out)
            throw Error("--output: writing '" + m_file->file().string() +
                        "' failed: " + std::strerror(errno != 0 ? errno : EIO) +
                        " (the existing file, if any, is kept)");
        m_file->sync();
        m_file->commit();
    }

private:
    std::optional<PendingFile> m_file; // declared first: destroyed after the stream closes
    std::ofstream m_out;
};

// --summary-json: what the stderr summary says, for scripts. The field names
// are documented in docs/tracking.md and kept stable.
// Frames without markers the dictionary probe reads for the hint (it
// searches nine times per frame): enough to see a marker several times.
constexpr int kProbeFrames = 30;

// What the stderr summary adds after "markers in 0 frames" for the aruco
// backend: the dictionaries the candidates decode in, and what to set.
std::string noMarkerHint(const DictionaryProbe& probe, bool automatic) {
    const std::vector<DictionaryVote> votes = probe.votes();
    const int n = probe.framesProbed();
    const std::string probed = std::to_string(n) + (n == 1 ? " frame probed" : " frames probed");
    if (votes.empty())
        return "no candidate decodes in any ArUco dictionary (" + probed +
               "): no markers in view, too small, or too blurred?";
    if (automatic)
        return "tracker.aruco.dictionary = auto chose none: " + probe.hint() + " (" + probed +
               "; auto needs two ids, or one id in three frames, of one dictionary)";
    return probe.hint() + ": set tracker.aruco.dictionary = " + votes.front().dictionary +
           " or auto";
}

void writeSummaryJson(const std::string& path, const std::string& source, const char* backend,
                      const std::string& markerSet, const DictionaryProbe* probe,
                      std::int64_t frames, std::int64_t withMarkers,
                      std::optional<std::int64_t> boardFound,
                      const std::map<int, std::int64_t>& seen, const Stats& stats,
                      const std::string& output) {
    nlohmann::json ids = nlohmann::json::array();
    for (const auto& [id, n] : seen)
        ids.push_back(
            {{"id", id},
             {"frames", n},
             {"rate", frames ? static_cast<double>(n) / static_cast<double>(frames) : 0.0}});
    nlohmann::json stages = nlohmann::json::array();
    for (const auto& s : stats.summary())
        stages.push_back({{"name", s.name},
                          {"frames", s.count},
                          {"medianMs", s.median},
                          {"p95Ms", s.p95},
                          {"meanMs", s.mean}});
    nlohmann::json candidates = nlohmann::json::array();
    if (probe)
        for (const DictionaryVote& v : probe->votes())
            candidates.push_back({{"dictionary", v.dictionary},
                                  {"frames", v.frames},
                                  {"decodes", v.decodes},
                                  {"ids", v.ids}});
    nlohmann::json j = {
        {"source", source},
        {"backend", backend},
        {"markerSet", markerSet},
        {"dictionaryCandidates", candidates},
        {"frames", frames},
        {"framesWithMarkers", withMarkers},
        {"framesWithBoard", boardFound ? nlohmann::json(*boardFound) : nlohmann::json()},
        {"ids", ids},
        {"stages", stages},
        {"output", output.empty() ? nlohmann::json() : nlohmann::json(output)}};
    PendingFile file(path, "--summary-json");
    {
        std::ofstream f(file.temp());
        f << j.dump(2) << '\n';
        if (!f)
            throw Error("--summary-json: cannot write '" + path + "': " + std::strerror(errno) +
                        " (does the folder exist?)");
    }
    file.commit();
}

int runTrack(const TrackArgs& a) {
    std::vector<std::filesystem::path> configs;
    std::vector<std::string> overrides;
    classify(a.inputs, configs, overrides);
    overrides.insert(overrides.end(), a.overrides.begin(), a.overrides.end());

    // A file naming a demo may hold that demo's keys (scene.*): its schema.
    Schema schema = demos::schemaOf(demos::demoNamedIn(configs, overrides));
    if (!schema.find("input.mode"))
        declareInputParameters(schema);
    if (!schema.find("tracker.backend"))
        declareTrackerParameters(schema);
    const ParameterList pl = loadConfiguration(schema, configs, overrides);
    if (a.quiet && logLevel() < LogLevel::Warning)
        setLogLevel(LogLevel::Warning); // notes go, warnings and errors stay

    const InputOptions inOpt = inputOptions(pl);
    setLimits(inOpt.limits); // the caps (limits.*) the image and calibration readers apply
    const TrackerOptions trOpt = trackerOptions(pl);
    std::unique_ptr<FrameSource> source = makeFrameSource(inOpt);
    const SourceInfo info = source->info();
    if (!a.output.empty() && a.frames == 0 && (info.frameCount < 0 || inOpt.loop))
        throw Error("the source (" + info.name + ") has no end" +
                    (inOpt.loop ? std::string(" (input.loop is true)") : std::string()) +
                    "; give --frames N to write --output (or set input.loop=false or "
                    "input.synthetic.frames)");

    OutputFile out(a.output);
    Frame frame;
    std::unique_ptr<Tracker> tracker;
    Stats stats;
    const auto trackStage = stats.stage("tracking (ms per frame)");
    const auto detectStage = stats.stage("  detection");
    const auto poseStage = stats.stage("  pose, filter, board");
    std::map<int, std::int64_t> seen; // id -> frames it was found in
    std::int64_t frames = 0, withMarkers = 0, boardFound = 0;

    // Progress on a terminal only (never into a pipe or a log), at most 4 times a second.
    const bool progress = !a.quiet && ::isatty(STDERR_FILENO);
    const double started = nowSeconds();
    double lastProgress = 0;
    auto showProgress = [&](bool done) {
        const double now = nowSeconds();
        if (!progress || (!done && now - lastProgress < 0.25))
            return;
        lastProgress = now;
        char line[160];
        const double fps = static_cast<double>(frames) / std::max(1e-9, now - started);
        if (info.frameCount > 0)
            std::snprintf(line, sizeof line, "\rthirdeye track: frame %lld/%lld, %.1f fps",
                          static_cast<long long>(frames), static_cast<long long>(info.frameCount),
                          fps);
        else
            std::snprintf(line, sizeof line, "\rthirdeye track: frame %lld, %.1f fps",
                          static_cast<long long>(frames), fps);
        std::cerr << line << (done ? "\r\033[K" : "") << std::flush;
    };

    // For the hint when nothing is found (aruco only; the probe runs on
    // frames without markers, and only while no frame had any).
    std::optional<DictionaryProbe> probe;
    if (trOpt.backend == "aruco")
        probe.emplace(trOpt);

    g_stop = false;
    auto previous = std::signal(SIGINT, onSignal);
    auto previousTerm = std::signal(SIGTERM, onSignal); // as `run`: stop, write what was tracked
    while (!g_stop && (a.frames == 0 || frames < a.frames) && source->read(frame)) {
        if (!tracker) {
            // The camera: the calibration file; for synthetic frames without
            // one, the exact camera they were rendered with.
            if (trOpt.calibrationFile.empty() && frame.truth) {
                logInfo("tracker: using the synthetic scene's camera (no tracker.calibrationfile)");
                tracker = makeTracker(trOpt, CameraModel(frame.truth->camera, "synthetic scene"));
            } else {
                tracker = makeTracker(trOpt, trackerCamera(trOpt));
            }
        }
        const double t0 = nowSeconds();
        const TrackingResult& r = tracker->track(frame);
        const double ms = 1e3 * (nowSeconds() - t0);
        stats.add(trackStage, ms);
        stats.add(detectStage, r.detectMs);
        stats.add(poseStage, r.poseMs);
        ++frames;
        withMarkers += r.markers.empty() ? 0 : 1;
        if (probe && withMarkers == 0 && probe->framesProbed() < kProbeFrames)
            probe->add(frame);
        boardFound += r.board.found ? 1 : 0;
        for (const auto& m : r.markers) {
            bool dup = false;
            for (const auto& o : r.markers) {
                if (&o == &m)
                    break;
                dup = dup || o.id == m.id;
            }
            if (!dup)
                ++seen[m.id];
        }
        out.stream() << frameJson(frame, r, trOpt.board.type != BoardType::None, ms).dump() << '\n';
        showProgress(false);
    }
    showProgress(true);
    std::signal(SIGINT, previous);
    std::signal(SIGTERM, previousTerm);
    if (source->state() == SourceState::Failed)
        logError("thirdeye track: the source stopped: " + source->error());
    out.commit();

    // The marker set ids are in: the chosen one for tracker.aruco.dictionary = auto.
    const std::string markerSet =
        tracker ? tracker->markerSet()
                : (trOpt.backend == "aruco" ? trOpt.aruco.dictionary : trOpt.apriltag.family);
    const bool automatic = trOpt.backend == "aruco" && trOpt.aruco.dictionary == "auto";
    const DictionaryProbe* hintProbe = probe && withMarkers == 0 && frames > 0 ? &*probe : nullptr;
    if (!a.summaryJson.empty())
        writeSummaryJson(a.summaryJson, info.name, trOpt.backend.c_str(), markerSet, hintProbe,
                         frames, withMarkers,
                         trOpt.board.type != BoardType::None ? std::optional(boardFound)
                                                             : std::nullopt,
                         seen, stats, a.output);
    if (a.quiet)
        return source->state() == SourceState::Failed ? 1 : 0;

    // Summary.
    std::ostream& e = std::cerr;
    e << "thirdeye track: " << frames << " frames from " << info.name << ", backend "
      << trOpt.backend;
    if (automatic)
        e << " (tracker.aruco.dictionary = auto: " << (markerSet == "auto" ? "none" : markerSet)
          << ")";
    e << "; markers in " << withMarkers << " frames";
    if (trOpt.board.type != BoardType::None)
        e << ", board pose in " << boardFound << " frames";
    if (hintProbe)
        e << "; " << noMarkerHint(*hintProbe, automatic);
    e << "\n";
    if (frames > 0) {
        e << "detection rate per id (frames with the id / frames):\n";
        for (const auto& [id, n] : seen) {
            char line[96];
            std::snprintf(line, sizeof line, "  id %4d: %6.1f %%  (%lld/%lld)\n", id,
                          100.0 * static_cast<double>(n) / static_cast<double>(frames),
                          static_cast<long long>(n), static_cast<long long>(frames));
            e << line;
        }
        if (seen.empty())
            e << "  (no markers found)\n";
        e << stats.report();
    }
    if (!a.output.empty())
        e << "wrote " << a.output << "\n";
    return source->state() == SourceState::Failed ? 1 : 0;
}

} // namespace

Command addTrackCommand(CLI::App& app) {
    auto a = std::make_shared<TrackArgs>();
    CLI::App* cmd = app.add_subcommand(
        "track", "Run input and tracking only; write the markers of each frame as JSON lines");
    cmd->add_option("inputs", a->inputs,
                    "Configuration files (.plf, merged in order) and/or an input: image files "
                    "(an image list) or one video file; none: the configured (default: synthetic) "
                    "input");
    cmd->add_option("--set", a->overrides,
                    "Override a parameter after the files: path=value, e.g. --set "
                    "tracker.backend=apriltag (repeatable)")
        ->type_name("PATH=VALUE")
        ->allow_extra_args(false);
    cmd->add_option("--frames", a->frames, "Stop after N frames (default: the end of the source)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--output", a->output,
                    "Write the JSON lines to this file instead of stdout (written to a "
                    "temporary name, renamed when complete)");
    cmd->add_option("--summary-json", a->summaryJson,
                    "Also write the summary (frames, detection rate per id, stage timings) as "
                    "one JSON object to this file");
    cmd->add_flag("--quiet,-q", a->quiet,
                  "No progress and no summary on stderr (errors and warnings still are)");
    return {cmd, [a]() -> int { return runTrack(*a); }};
}

} // namespace te::cli
