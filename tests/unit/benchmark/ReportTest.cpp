// The bench's Markdown and SVG outputs from a hand-made result document:
// no GL, no timing — only what the files contain.
#include <bench/Report.hpp>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <thirdeye/core/Error.hpp>

using namespace te::bench;

namespace {

nlohmann::json stage(double ms) {
    return {{"median_ms", ms}, {"p95_ms", ms * 1.2}, {"mean_ms", ms}, {"samples", 10}};
}

nlohmann::json results() {
    nlohmann::json runs = nlohmann::json::array();
    for (const char* c : {"still", "streaming"})
        for (int n : {1, 10, 100})
            for (const char* mode : {"sequential", "pipelined"}) {
                if (std::string(c) == "still" && std::string(mode) == "pipelined")
                    continue;
                runs.push_back({{"case", c},
                                {"objects", n},
                                {"mode", mode},
                                {"frames", 10},
                                {"seconds", 0.5},
                                {"fps", 100.0 / n},
                                {"markers_per_frame", 4.0},
                                {"rss_end_kib", 1000},
                                {"stages",
                                 {{"shadow pass", stage(1.0 * n)},
                                  {"main pass", stage(2.0 * n)},
                                  {"frame", stage(3.5 * n)}}}});
            }
    return {
        {"machine",
         {{"cpu", "Test CPU"},
          {"cores", 2},
          {"gl", {{"vendor", "v"}, {"renderer", "r<&>"}, {"version", "4.5"}, {"platform", "p"}}},
          {"build_type", "Release"},
          {"git_revision", "abc123"},
          {"compiler", "gcc"},
          {"opencv", "4.6.0"}}},
        {"settings",
         {{"size", {640, 360}},
          {"frames", 10},
          {"seconds", 0.0},
          {"warmup", 2},
          {"headless", true},
          {"quick", false},
          {"input", "synthetic"}}},
        {"runs", runs},
        {"pipelining",
         {{{"objects", 1}, {"sequential_fps", 100.0}, {"pipelined_fps", 130.0}, {"ratio", 1.3}}}},
        {"memory", {{"rss_start_kib", 2048}, {"rss_end_kib", 4096}}}};
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1))
        ++n;
    return n;
}

} // namespace

TEST(BenchReport, MarkdownHasARowPerRun) {
    const std::string md = markdownReport(results());
    EXPECT_NE(md.find("| Test CPU (2 cores) |"), std::string::npos);
    EXPECT_NE(md.find("| revision | abc123 |"), std::string::npos);
    EXPECT_NE(md.find("| still | 10 | sequential | 10.0 | – | 35.00 / 42.00 |"), std::string::npos)
        << md;
    EXPECT_NE(md.find("| 1 | 100.0 | 130.0 | 1.30x |"), std::string::npos);
    EXPECT_EQ(count(md, "| streaming |"), 6u);
    EXPECT_EQ(md.find("## Colour conversion"), std::string::npos); // not run: no section
}

TEST(BenchReport, FpsChartHasALinePerSeries) {
    const std::string svg = fpsChartSvg(results());
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
    EXPECT_EQ(count(svg, "<polyline"), 3u); // still, streaming, streaming (pipelined)
    EXPECT_EQ(count(svg, "<circle"), 9u);
    EXPECT_EQ(count(svg, "stroke-dasharray"), 2u);            // the pipelined line and its legend
    EXPECT_NE(svg.find("r&lt;&amp;&gt;"), std::string::npos); // text is escaped
    EXPECT_EQ(svg.find("r<&>"), std::string::npos);
}

TEST(BenchReport, StagesChartStacksTheSequentialRuns) {
    const std::string svg = stagesChartSvg(results());
    // 6 sequential runs x 2 stages present (frame is not a stage of the stack).
    EXPECT_EQ(count(svg, "<title>shadow pass"), 6u);
    EXPECT_EQ(count(svg, "<title>main pass"), 6u);
    EXPECT_EQ(count(svg, "<title>frame"), 0u);
}

TEST(BenchReport, WritesFourFilesOrFailsNamingTheOption) {
    const auto dir =
        std::filesystem::temp_directory_path() / ("thirdeye-report-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    nlohmann::json r = results();
    const auto files = writeReport(r, dir / "sub", "--out");
    EXPECT_EQ(files.size(), 4u);
    for (const auto& f : files)
        EXPECT_TRUE(std::filesystem::is_regular_file(f)) << f;
    std::ifstream in(dir / "sub" / "bench.json");
    EXPECT_EQ(nlohmann::json::parse(in), r);
    std::filesystem::remove_all(dir);
    try {
        writeReport(r, "/dev/null/x", "--out");
        FAIL() << "no error";
    } catch (const te::Error& e) {
        EXPECT_NE(std::string(e.what()).find("--out: cannot write"), std::string::npos) << e.what();
    }
}
