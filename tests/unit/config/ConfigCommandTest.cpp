// `thirdeye config`: --defaults, --markdown and check, through the real binary.
#include "RunCommand.hpp"

#include <Demos.hpp>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sys/wait.h>

namespace {

using Result = te::test::CommandResult;

Result run(const std::string& args) {
    return te::test::runCommand(std::string("'") + THIRDEYE_CLI + "' " + args + " 2>&1");
}

std::string writeFile(const std::string& name, const std::string& text) {
    const auto dir = std::filesystem::temp_directory_path() / "te_config_cli_tests";
    std::filesystem::create_directories(dir);
    const auto path = dir / name;
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
}

} // namespace

TEST(ConfigCommand, DefaultsPrintsTheSchemaDefaults) {
    const Result r = run("config --defaults");
    EXPECT_EQ(r.code, 0);
    EXPECT_EQ(r.out, te::demos::documentedSchema().defaultsText());
}

TEST(ConfigCommand, MarkdownPrintsTheReference) {
    const Result r = run("config --markdown");
    EXPECT_EQ(r.code, 0);
    EXPECT_EQ(r.out, te::demos::referenceMarkdown());
}

TEST(ConfigCommand, CheckPrintsMergedConfiguration) {
    const std::string a = writeFile("a.plf", "windowtitle = First;\n");
    const std::string b = writeFile("b.plf", "windowtitle = Second Title;\n");
    const Result r = run("config check '" + a + "' '" + b + "'");
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("windowtitle = Second Title;  # " + b + ":1:1\n"), std::string::npos)
        << r.out;
    const Result s = run("config check '" + a + "' --set 'windowtitle=From Set'");
    EXPECT_EQ(s.code, 0) << s.out;
    EXPECT_NE(s.out.find("windowtitle = From Set;  # --set windowtitle=From Set\n"),
              std::string::npos)
        << s.out;
}

TEST(ConfigCommand, CheckReportsTheErrorAndFails) {
    const std::string bad = writeFile("bad.plf", "windowtitel = x;\n");
    const Result r = run("config check '" + bad + "'");
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.out, "thirdeye config: error: " + bad +
                         ":1:1: unknown parameter 'windowtitel' (did you mean 'windowtitle'?)\n"
                         "    1 | windowtitel = x;\n"
                         "      | ^\n");
    const Result m = run("config check /nonexistent/x.plf");
    EXPECT_EQ(m.code, 1);
    EXPECT_EQ(m.out, "thirdeye config: error: cannot read configuration file '/nonexistent/x.plf': "
                     "No such file or directory\n");
    const Result s = run("config check --set windowtitle");
    EXPECT_EQ(s.code, 1);
    EXPECT_EQ(s.out, "thirdeye config: error: --set windowtitle: expected 'path=value', e.g. --set "
                     "input.mode=video\n");
}

TEST(ConfigCommand, HelpAndUsage) {
    const Result h = run("config --help");
    EXPECT_EQ(h.code, 0);
    EXPECT_NE(h.out.find("--defaults"), std::string::npos);
    EXPECT_NE(h.out.find("check"), std::string::npos);
    const Result none = run("config");
    EXPECT_EQ(none.code, 1);
    EXPECT_NE(none.out.find("--markdown"), std::string::npos) << none.out;
    const Result both = run("config --defaults --markdown");
    EXPECT_NE(both.code, 0);
}
