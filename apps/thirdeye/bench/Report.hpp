// The outputs of `thirdeye bench` from its JSON results: a Markdown report,
// two SVG charts (written by hand, no dependency) and the files in the
// output folder, written to temporary names and renamed into place together.
//
//   bench.json        every figure (BenchRunner.hpp)
//   bench.md          the tables
//   bench-fps.svg     fps against the number of objects, per case (log x; thesis Figure 41)
//   bench-stages.svg  median ms per stage, stacked, per case and count (thesis Figure 42)
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace te::bench {

std::string markdownReport(const nlohmann::json& results);
std::string fpsChartSvg(const nlohmann::json& results);
std::string stagesChartSvg(const nlohmann::json& results);

/// Creates `dir` if needed and checks a file can be written in it; throws
/// te::Error naming `option` (e.g. "--out") otherwise. Call before a long run.
void prepareReportDirectory(const std::filesystem::path& dir, const std::string& option);
/// Writes the four files into `dir` (te::AtomicFiles: all four complete, or
/// none); returns their paths.
std::vector<std::filesystem::path> writeReport(const nlohmann::json& results,
                                               const std::filesystem::path& dir,
                                               const std::string& option);

/// The stages a frame is split into, in order, as the charts and tables show them.
const std::vector<std::string>& reportedStages();

} // namespace te::bench
