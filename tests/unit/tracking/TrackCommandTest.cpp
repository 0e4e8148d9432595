// `thirdeye track` end to end: the built binary on a real photo and on the
// synthetic input, its JSON lines, the summary, and its errors.
#include <SharedData.hpp>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <sys/wait.h>

namespace {

using ::testing::HasSubstr;

const std::string kBinary = std::string(THIRDEYE_BINARY_DIR) + "/apps/thirdeye/thirdeye";

struct CommandRun {
    int rc = -1;
    std::string out; // stdout and stderr together
};

CommandRun run(const std::string& args) {
    CommandRun r;
    const std::string cmd = kBinary + " track " + args + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    if (!p)
        return r;
    std::array<char, 4096> buf{};
    std::size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), p)) > 0)
        r.out.append(buf.data(), n);
    const int status = pclose(p);
    r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

std::filesystem::path tempFile(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / "te_track_cmd_tests";
    std::filesystem::create_directories(dir);
    const auto p = dir / name;
    std::filesystem::remove(p);
    return p;
}

std::vector<nlohmann::json> readLines(const std::filesystem::path& p) {
    std::vector<nlohmann::json> v;
    std::ifstream in(p);
    for (std::string line; std::getline(in, line);)
        v.push_back(nlohmann::json::parse(line));
    return v;
}

TEST(TrackCommandTest, PhotoGivesTheSixIdsAsJson) {
    TE_REQUIRE_SHARED(photo, "photos/singlemarkersoriginal.jpg");
    TE_REQUIRE_SHARED(calib, "calibration/opencv_tutorial_camera_charuco.yml");
    const auto out = tempFile("photo.jsonl");
    const CommandRun r = run(photo.string() + " --set tracker.calibrationfile=" + calib.string() +
                             " --output " + out.string());
    ASSERT_EQ(r.rc, 0) << r.out;
    const auto lines = readLines(out);
    ASSERT_EQ(lines.size(), 1u);
    std::set<int> ids;
    for (const auto& m : lines[0]["markers"]) {
        ids.insert(m["id"].get<int>());
        EXPECT_EQ(m["corners"].size(), 4u);
        EXPECT_EQ(m["modelMatrix"].size(), 16u);
        EXPECT_EQ(m["rvec"].size(), 3u);
        EXPECT_LT(m["reprojectionError"].get<double>(), 1.0);
    }
    EXPECT_EQ(ids, (std::set<int>{23, 40, 62, 98, 124, 203}));
    EXPECT_TRUE(lines[0]["board"].is_null());
    EXPECT_THAT(r.out, HasSubstr("id  203:  100.0 %"));
    EXPECT_THAT(r.out, HasSubstr("tracking (ms per frame)"));
    // Renamed into place: no temporary file left beside it.
    for (const auto& e : std::filesystem::directory_iterator(out.parent_path()))
        EXPECT_EQ(e.path().string().find(".partial"), std::string::npos) << e.path();
}

TEST(TrackCommandTest, SyntheticFramesWithABoardLine) {
    const auto out = tempFile("synthetic.jsonl");
    const CommandRun r = run("--frames 3 --set input.size.width=640 --set input.size.height=360 "
                             "--set tracker.board.type=grid --set tracker.board.columns=2 "
                             "--set tracker.board.rows=1 --output " +
                             out.string());
    ASSERT_EQ(r.rc, 0) << r.out;
    const auto lines = readLines(out);
    ASSERT_EQ(lines.size(), 3u);
    EXPECT_EQ(lines[2]["frame"].get<int>(), 2);
    EXPECT_TRUE(lines[0]["board"].is_object());
    EXPECT_THAT(r.out, HasSubstr("3 frames from synthetic"));
    EXPECT_THAT(r.out, HasSubstr("synthetic scene's camera"));
}

TEST(TrackCommandTest, ErrorsNameTheCause) {
    CommandRun r = run("/nonexistent/photo.jpg");
    EXPECT_EQ(r.rc, 1);
    EXPECT_THAT(r.out, HasSubstr("/nonexistent/photo.jpg"));
    r = run("--frames 1 --set tracker.calibrationfile=/nonexistent/cam.yml");
    EXPECT_EQ(r.rc, 1);
    EXPECT_THAT(
        r.out,
        HasSubstr("tracker.calibrationfile: cannot open '/nonexistent/cam.yml': no such file"));
    r = run("--frames 1 --set tracker.aruco.dictionary=DICT_9X9_1");
    EXPECT_EQ(r.rc, 1);
    EXPECT_THAT(r.out, HasSubstr("DICT_6X6_250"));
    const auto out = tempFile("endless.jsonl");
    r = run("--output " + out.string());
    EXPECT_EQ(r.rc, 1);
    EXPECT_THAT(r.out, HasSubstr("give --frames N"));
    EXPECT_FALSE(std::filesystem::exists(out));
}

} // namespace
