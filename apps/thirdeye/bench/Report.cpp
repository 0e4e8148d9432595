// The Markdown tables of bench.md.
#include <bench/Report.hpp>
#include <cstdio>
#include <sstream>

namespace te::bench {

namespace {

std::string num(double v, int decimals = 2) {
    char b[32];
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
    return b;
}

std::string str(const nlohmann::json& j, const char* key) {
    return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : "";
}

} // namespace

const std::vector<std::string>& reportedStages() {
    static const std::vector<std::string> s = {"input",     "conversion", "tracking",
                                               "upload",    "background", "shadow pass",
                                               "main pass", "readback",   "present"};
    return s;
}

std::string markdownReport(const nlohmann::json& r) {
    std::ostringstream o;
    const auto& m = r["machine"];
    const auto& s = r["settings"];
    o << "# ThirdEye benchmark\n\n"
      << "| | |\n|---|---|\n"
      << "| CPU | " << str(m, "cpu") << " (" << m["cores"].get<int>() << " cores) |\n"
      << "| GL | " << str(m["gl"], "renderer") << ", " << str(m["gl"], "version") << " ("
      << str(m["gl"], "vendor") << "; " << str(m["gl"], "platform") << ") |\n"
      << "| build | " << str(m, "build_type") << ", " << str(m, "compiler") << ", OpenCV "
      << str(m, "opencv") << " |\n"
      << "| revision | " << str(m, "git_revision") << " |\n"
      << "| input | " << str(s, "input") << ", " << s["size"][0].get<int>() << "x"
      << s["size"][1].get<int>() << (s["headless"].get<bool>() ? ", headless" : ", window")
      << " |\n"
      << "| frames | ";
    if (s["seconds"].get<double>() > 0)
        o << num(s["seconds"].get<double>(), 1) << " s per run";
    else
        o << s["frames"].get<int>() << " per run";
    o << " after " << s["warmup"].get<int>() << " warm-up frames"
      << (s["quick"].get<bool>() ? " (--quick)" : "") << " |\n"
      << "| memory | resident " << r["memory"]["rss_start_kib"].get<std::int64_t>() / 1024
      << " MiB at the start, " << r["memory"]["rss_end_kib"].get<std::int64_t>() / 1024
      << " MiB at the end |\n\n";

    o << "## Frames per second and per-stage times\n\n"
      << "Median / 95th percentile, milliseconds per frame; `frame` is the whole step. RSS "
         "growth: resident memory at the end of the measured frames minus after the "
         "warm-up.\n\n"
      << "| case | objects | mode | fps | RSS growth KiB | frame |";
    for (const auto& st : reportedStages())
        o << " " << st << " |";
    o << "\n|---|---:|---|---:|---:|---:|";
    for (std::size_t i = 0; i < reportedStages().size(); ++i)
        o << "---:|";
    o << "\n";
    auto cell = [&](const nlohmann::json& stages, const std::string& name) {
        if (!stages.contains(name))
            return std::string("–");
        return num(stages[name]["median_ms"].get<double>()) + " / " +
               num(stages[name]["p95_ms"].get<double>());
    };
    for (const auto& run : r["runs"]) {
        o << "| " << str(run, "case") << " | " << run["objects"].get<int>() << " | "
          << str(run, "mode") << " | " << num(run["fps"].get<double>(), 1) << " | "
          << (run.contains("rss_after_warmup_kib")
                  ? std::to_string(run["rss_end_kib"].get<std::int64_t>() -
                                   run["rss_after_warmup_kib"].get<std::int64_t>())
                  : std::string("–"))
          << " | " << cell(run["stages"], "frame") << " |";
        for (const auto& st : reportedStages())
            o << " " << cell(run["stages"], st) << " |";
        o << "\n";
    }

    if (!r["pipelining"].empty()) {
        o << "\n## Pipelining (streaming case)\n\n"
          << "| objects | sequential fps | pipelined fps | ratio |\n|---:|---:|---:|---:|\n";
        for (const auto& p : r["pipelining"])
            o << "| " << p["objects"].get<int>() << " | "
              << num(p["sequential_fps"].get<double>(), 1) << " | "
              << num(p["pipelined_fps"].get<double>(), 1) << " | " << num(p["ratio"].get<double>())
              << "x |\n";
    }
    if (r.contains("conversion")) {
        const auto& c = r["conversion"];
        o << "\n## Colour conversion, " << str(c, "from") << " to " << str(c, "to") << ", "
          << c["size"][0].get<int>() << "x" << c["size"][1].get<int>() << "\n\n"
          << "| path | median ms | p95 ms | speed-up over scalar |\n|---|---:|---:|---:|\n";
        for (const auto& row : c["results"])
            o << "| " << str(row, "name") << " | " << num(row["median_ms"].get<double>()) << " | "
              << num(row["p95_ms"].get<double>()) << " | "
              << num(row["speedup_vs_scalar"].get<double>(), 1) << "x |\n";
    }
    if (r.contains("tracking")) {
        const auto& t = r["tracking"];
        o << "\n## Tracking (detection + pose per frame), " << str(t, "scene") << ", "
          << t["size"][0].get<int>() << "x" << t["size"][1].get<int>() << "\n\n"
          << "| setting | median ms | p95 ms | speed-up over detectMarkers | markers found "
             "|\n|---|---:|---:|---:|---:|\n";
        auto line = [&](const nlohmann::json& row) {
            o << "| " << str(row, "name") << " | " << num(row["median_ms"].get<double>()) << " | "
              << num(row["p95_ms"].get<double>()) << " | "
              << num(row["speedup_vs_baseline"].get<double>(), 1) << "x | "
              << row["markers_found"].get<std::size_t>() << " / " << row["frames"].get<int>()
              << " frames |\n";
        };
        line(t["baseline"]);
        for (const auto& row : t["settings"])
            line(row);
    }
    return o.str();
}

} // namespace te::bench
