#include <cerrno>
#include <cstring>
#include <fstream>
#include <thirdeye/app/Sink.hpp>
#include <thirdeye/benchmark/Report.hpp>
#include <thirdeye/core/Error.hpp>
#include <utility>

namespace te::bench {

void prepareReportDirectory(const std::filesystem::path& dir, const std::string& option) {
    prepareOutputFile(dir / "bench.json", option); // creates dir, probes a write
}

std::vector<std::filesystem::path> writeReport(const nlohmann::json& results,
                                               const std::filesystem::path& dir,
                                               const std::string& option) {
    prepareReportDirectory(dir, option);
    // Everything is formatted before the first file is touched.
    const std::vector<std::pair<std::string, std::string>> files = {
        {"bench.json", results.dump(2) + "\n"},
        {"bench.md", markdownReport(results)},
        {"bench-fps.svg", fpsChartSvg(results)},
        {"bench-stages.svg", stagesChartSvg(results)},
    };
    std::vector<std::filesystem::path> written;
    for (const auto& [name, text] : files) {
        const auto file = dir / name;
        const auto partial = partialName(file);
        {
            std::ofstream out(partial, std::ios::binary | std::ios::trunc);
            out << text;
            out.close();
            if (!out) {
                std::error_code ec;
                std::filesystem::remove(partial, ec);
                throw Error(option + ": cannot write '" + file.string() +
                            "': " + std::strerror(errno));
            }
        }
        std::error_code ec;
        std::filesystem::rename(partial, file, ec);
        if (ec) {
            std::filesystem::remove(partial, ec);
            throw Error(option + ": cannot write '" + file.string() + "': " + ec.message());
        }
        written.push_back(file);
    }
    return written;
}

} // namespace te::bench
