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
using ::testing::Not;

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

nlohmann::json readJson(const std::filesystem::path& p) {
    std::ifstream in(p);
    return nlohmann::json::parse(in);
}

// 4x4 markers with the default 6x6 dictionary: nothing found, and the
// summary says which dictionary the candidates decode in.
TEST(TrackCommandTest, NoMarkersHintNamesTheDictionaryTheCandidatesDecodeIn) {
    const auto summary = tempFile("hint.json");
    const CommandRun r =
        run("--frames 2 --set input.size.width=640 --set input.size.height=360 "
            "--set input.synthetic.dictionary=DICT_4X4_50 --output " +
            tempFile("hint.jsonl").string() + " --summary-json " + summary.string());
    ASSERT_EQ(r.rc, 0) << r.out;
    EXPECT_THAT(r.out, HasSubstr("markers in 0 frames; candidates decode as DICT_4X4_50 (2 "
                                 "frames): set tracker.aruco.dictionary = DICT_4X4_50 or auto"));
    const nlohmann::json j = readJson(summary);
    EXPECT_EQ(j["markerSet"], "DICT_6X6_250");
    ASSERT_EQ(j["dictionaryCandidates"].size(), 1u) << j.dump();
    EXPECT_EQ(j["dictionaryCandidates"][0]["dictionary"], "DICT_4X4_50");
    EXPECT_EQ(j["dictionaryCandidates"][0]["frames"], 2);
    EXPECT_EQ(j["dictionaryCandidates"][0]["ids"], nlohmann::json({0, 1}));
}

// auto on AprilTag 36h11 markers: chosen on the first frame, said in the log,
// the summary and the summary JSON.
TEST(TrackCommandTest, AutoDictionaryIsChosenAndReported) {
    const auto summary = tempFile("auto.json");
    const CommandRun r =
        run("--frames 3 --set input.size.width=640 --set input.size.height=360 "
            "--set input.synthetic.dictionary=DICT_APRILTAG_36h11 "
            "--set tracker.aruco.dictionary=auto --output " +
            tempFile("auto.jsonl").string() + " --summary-json " + summary.string());
    ASSERT_EQ(r.rc, 0) << r.out;
    EXPECT_THAT(r.out, HasSubstr("tracker.aruco.dictionary = auto chose DICT_APRILTAG_36h11 (ids "
                                 "0, 1 in 1 of 1 probed frames)"));
    EXPECT_THAT(r.out, HasSubstr("backend aruco (tracker.aruco.dictionary = auto: "
                                 "DICT_APRILTAG_36h11); markers in 3 frames"));
    const nlohmann::json j = readJson(summary);
    EXPECT_EQ(j["markerSet"], "DICT_APRILTAG_36h11");
    EXPECT_EQ(j["framesWithMarkers"], 3);
    EXPECT_TRUE(j["dictionaryCandidates"].empty());
}

// A photo without markers (a chessboard): auto chooses nothing.
TEST(TrackCommandTest, AutoOnAMarkerFreePhotoChoosesNothing) {
    TE_REQUIRE_SHARED(photo, "calibration/chessboard_9x6/left01.jpg");
    const auto summary = tempFile("none.json");
    const CommandRun r =
        run(photo.string() + " --set tracker.aruco.dictionary=auto --output " +
            tempFile("none.jsonl").string() + " --summary-json " + summary.string());
    ASSERT_EQ(r.rc, 0) << r.out;
    EXPECT_THAT(r.out, HasSubstr("(tracker.aruco.dictionary = auto: none); markers in 0 frames; "));
    EXPECT_THAT(r.out, Not(HasSubstr("auto chose DICT")));
    EXPECT_EQ(readJson(summary)["markerSet"], "auto");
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
