// loadConfiguration: files in order, then --set overrides, validated, then
// defaults; and the errors a user meets on the way.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/core/Error.hpp>

namespace {

std::filesystem::path writeFile(const std::string& name, const std::string& text) {
    const auto dir = std::filesystem::temp_directory_path() / "te_config_load_tests";
    std::filesystem::create_directories(dir);
    const auto path = dir / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

te::Schema schema() {
    te::Schema s;
    s.add("windowtitle", "ThirdEye", "Window title");
    s.add("input.mode", "camera", "Frame source").oneOf({"camera", "video", "image"});
    s.add("input.size.width", 1920, "Frame width").range(16, 16384).unit("px");
    s.add("input.imagelist", te::Value::List{"a.jpg"}, "Images");
    return s;
}

std::string errorOf(const std::vector<std::filesystem::path>& files,
                    const std::vector<std::string>& overrides) {
    try {
        (void)te::loadConfiguration(schema(), files, overrides);
    } catch (const te::Error& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

TEST(LoadConfiguration, FilesThenOverridesThenDefaults) {
    const auto a = writeFile("a.plf", "input = { mode = video; size = { width = 640; } }\n");
    const auto b = writeFile("b.plf", "input.size.width = 800;\n");
    const auto pl = te::loadConfiguration(schema(), {a, b}, {"input.mode=image"});
    EXPECT_EQ(pl.get<std::string>("input.mode"), "image");
    EXPECT_EQ(pl.get<int>("input.size.width"), 800);
    EXPECT_EQ(pl.get<std::string>("windowtitle"), "ThirdEye");
    EXPECT_EQ(pl.get<std::vector<std::string>>("input.imagelist"),
              std::vector<std::string>{"a.jpg"});
    EXPECT_EQ(pl.locationOf("input.size.width").str(), b.string() + ":1:1");
    EXPECT_EQ(pl.locationOf("windowtitle").str(), "<default>");
}

TEST(LoadConfiguration, UnreadableFileNamesPathAndReason) {
    const auto missing = std::filesystem::temp_directory_path() / "te_no_such_dir" / "x.plf";
    EXPECT_EQ(errorOf({missing}, {}), "cannot read configuration file '" + missing.string() +
                                          "': " + std::strerror(ENOENT));
    const auto dir = std::filesystem::temp_directory_path();
    EXPECT_EQ(errorOf({dir}, {}),
              "cannot read configuration file '" + dir.string() + "': " + std::strerror(EISDIR));
}

TEST(LoadConfiguration, OverrideWithoutEquals) {
    EXPECT_EQ(errorOf({}, {"input.mode"}),
              "--set input.mode: expected 'path=value', e.g. --set input.mode=video");
}

TEST(LoadConfiguration, OverrideWithBadValueSyntax) {
    EXPECT_EQ(errorOf({}, {"windowtitle=\"open"}),
              "--set windowtitle=\"open: unterminated string: missing closing '\"' on this line (a "
              "string cannot span lines; write a line break as \\n)\n"
              "    windowtitle=\"open\n"
              "                ^");
    EXPECT_EQ(errorOf({}, {"input.imagelist=a.jpg,"}),
              "--set input.imagelist=a.jpg,: expected a value, found the end of the input\n"
              "    input.imagelist=a.jpg,\n"
              "                          ^");
    EXPECT_EQ(errorOf({}, {"input.mode="}), "--set input.mode=: missing value\n"
                                            "    input.mode=\n"
                                            "               ^");
    EXPECT_EQ(
        errorOf({}, {"input={ mode = video; }"}),
        "--set input={ mode = video; }: a group cannot be given here; set its keys one by one "
        "(e.g. --set input.size.width=640)\n"
        "    input={ mode = video; }\n"
        "          ^");
    EXPECT_EQ(errorOf({}, {"in put=1"}).substr(0, 48),
              "--set in put=1: invalid parameter path 'in put' ");
}

TEST(LoadConfiguration, OverrideValidatedAgainstSchema) {
    EXPECT_EQ(errorOf({}, {"input.mode=vidoe"}),
              "--set input.mode=vidoe: value vidoe of 'input.mode' is not one of the allowed "
              "values: camera, video, image (did you mean 'video'?)");
    EXPECT_EQ(
        errorOf({}, {"inptu.mode=video"}),
        "--set inptu.mode=video: unknown parameter 'inptu.mode' (did you mean 'input.mode'?)");
    EXPECT_EQ(errorOf({}, {"input.size.width=wide"}),
              "--set input.size.width=wide: wrong type for 'input.size.width': expected int, found "
              "string wide");
    EXPECT_EQ(
        errorOf({}, {"input=5"}),
        "--set input=5: 'input' is a group of parameters (such as 'input.mode'), found int 5");
}

TEST(LoadConfiguration, OverrideCannotTurnGroupIntoValue) {
    const auto a = writeFile("g.plf", "input = { mode = video; }\n");
    EXPECT_EQ(errorOf({a}, {"input=5"}), "--set input=5: cannot set 'input': it is a group (from " +
                                             a.string() + ":1:1), not a value");
}

TEST(LoadConfiguration, LaterFileCannotTurnGroupIntoValue) {
    const auto a = writeFile("g1.plf", "input = { mode = video; }\n");
    const auto b = writeFile("g2.plf", "\ninput = 5;\n");
    EXPECT_EQ(errorOf({a, b}, {}), b.string() + ":2:1: 'input' is a group (from " + a.string() +
                                       ":1:1) and cannot be given a value\n"
                                       "    2 | input = 5;\n"
                                       "      | ^");
}

TEST(LoadConfiguration, ErrorsInLaterFilesQuoteTheirOwnLine) {
    const auto a = writeFile("ok.plf", "windowtitle = x;\n");
    const auto b = writeFile("bad.plf", "# b\ninput.size.width = 5;\n");
    EXPECT_EQ(errorOf({a, b}, {}),
              b.string() + ":2:1: value 5 of 'input.size.width' is out of range: must be between "
                           "16 and 16384 px\n"
                           "    2 | input.size.width = 5;\n"
                           "      | ^");
}
