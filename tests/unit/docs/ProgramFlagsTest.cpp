// What a user runs on the shipped configurations: `thirdeye config check`
// with the schema of the demo a file names (or --demo), and the --defaults
// and --check every te::runApp program gets (docs/writing-a-demo.md's hello).
#include "RunCommand.hpp"

#include <Demos.hpp>
#include <array>
#include <cstdio>
#include <gtest/gtest.h>
#include <string>
#include <sys/wait.h>

namespace {

using Result = te::test::CommandResult;

Result run(const std::string& program, const std::string& args) {
    return te::test::runCommand("cd '" THIRDEYE_SOURCE_DIR "' && '" + program + "' " + args +
                                " 2>&1");
}

} // namespace

TEST(ConfigCheck, UsesTheSchemaOfTheDemoTheFileNames) {
    for (const char* demo : {"simple", "model", "shadow", "refraction", "light"}) {
        const Result r = run(THIRDEYE_CLI, std::string("config check configs/") + demo + ".plf");
        EXPECT_EQ(r.code, 0) << r.out;
        EXPECT_EQ(r.out.rfind(std::string("# Valid for demo '") + demo + "': configs/", 0), 0u)
            << r.out;
    }
    // --demo overrides the file's `demo`: simple has no scene.*.
    const Result wrong = run(THIRDEYE_CLI, "config check configs/shadow.plf --demo simple");
    EXPECT_EQ(wrong.code, 1);
    EXPECT_NE(wrong.out.find("configs/shadow.plf:19:5: unknown parameter 'scene.shape'"),
              std::string::npos)
        << wrong.out;
}

TEST(ConfigDefaults, WithDemoPrintsThatDemosSchema) {
    const Result r = run(THIRDEYE_CLI, "config --defaults --demo shadow");
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(r.out, te::demos::schemaOf("shadow").defaultsText());
    EXPECT_NE(r.out.find("shape = torus;"), std::string::npos);
    const Result m = run(THIRDEYE_CLI, "config --markdown --demo model");
    EXPECT_EQ(m.out, te::demos::schemaOf("model").markdown());
    const Result bad = run(THIRDEYE_CLI, "config --defaults --demo teapot");
    EXPECT_EQ(bad.code, 1);
    EXPECT_NE(bad.out.find("unknown demo 'teapot'; known demos: light, model"), std::string::npos)
        << bad.out;
}

TEST(RunAppFlags, DefaultsAndCheckWithoutRunning) {
    const Result d = run(THIRDEYE_HELLO, "--defaults");
    EXPECT_EQ(d.code, 0) << d.out;
    EXPECT_NE(d.out.find("windowtitle = ThirdEye;"), std::string::npos) << d.out;
    const Result ok = run(THIRDEYE_HELLO, "--check configs/simple.plf --set app.frames=3");
    EXPECT_EQ(ok.code, 0) << ok.out;
    EXPECT_NE(ok.out.find("# Valid: configs/simple.plf."), std::string::npos) << ok.out;
    EXPECT_NE(ok.out.find("frames = 3;  # --set app.frames=3"), std::string::npos) << ok.out;
    const Result bad = run(THIRDEYE_HELLO, "--check configs/shadow.plf");
    EXPECT_EQ(bad.code, 1);
    EXPECT_EQ(bad.out.rfind("thirdeye-demo-hello: error: configs/shadow.plf:19:5: unknown "
                            "parameter 'scene.shape'",
                            0),
              0u)
        << bad.out;
}

TEST(ScriptableOutput, TrackSummaryJsonAndQuiet) {
    const std::string file = ::testing::TempDir() + "te_track_summary.json";
    std::remove(file.c_str());
    const Result r =
        run(THIRDEYE_CLI, "track --frames 3 --quiet --summary-json '" + file + "' > /dev/null");
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(r.out, "") << "--quiet prints nothing on stderr";
    const Result cat = run("cat", "'" + file + "'");
    for (const char* field : {"\"frames\": 3", "\"framesWithMarkers\": 3", "\"backend\": \"aruco\"",
                              "\"framesWithBoard\": null", "\"medianMs\"", "\"rate\": 1.0"})
        EXPECT_NE(cat.out.find(field), std::string::npos) << field << " in " << cat.out;
}

TEST(ScriptableOutput, InfoJson) {
    const Result r = run(THIRDEYE_CLI, "info --json");
    for (const char* field : {"\"thirdeye\": \"", "\"headless\": {",
                              "\"available\": ", "\"cameras\": [", "\"eglDevices\": ["})
        EXPECT_NE(r.out.find(field), std::string::npos) << field << " in " << r.out;
}
