#include <bench/Report.hpp>
#include <thirdeye/app/Sink.hpp>
#include <thirdeye/core/AtomicFile.hpp>

namespace te::bench {

void prepareReportDirectory(const std::filesystem::path& dir, const std::string& option) {
    prepareOutputFile(dir / "bench.json", option); // creates dir, probes a write
}

std::vector<std::filesystem::path> writeReport(const nlohmann::json& results,
                                               const std::filesystem::path& dir,
                                               const std::string& option) {
    prepareReportDirectory(dir, option);
    // All four or none: formatted first, then written to temporaries, then renamed.
    AtomicFiles files;
    files.add(dir / "bench.json", results.dump(2) + "\n");
    files.add(dir / "bench.md", markdownReport(results));
    files.add(dir / "bench-fps.svg", fpsChartSvg(results));
    files.add(dir / "bench-stages.svg", stagesChartSvg(results));
    files.commit(option);
    std::vector<std::filesystem::path> written;
    for (const auto& f : files.files())
        written.push_back(f.first);
    return written;
}

} // namespace te::bench
