#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/core/Error.hpp>

namespace {

std::filesystem::path tempFile(const std::string& name, const std::string& text) {
    const auto dir = std::filesystem::temp_directory_path() / "te_config_tests";
    std::filesystem::create_directories(dir);
    const auto path = dir / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

} // namespace

TEST(ParameterList, TypedGets) {
    const auto pl = te::ParameterList::fromString(
        "i = 42; big = 9000000000; f = 2.5; neg = -3; b = true; s = hello;\n"
        "q = \"with \\\"quotes\\\"\"; li = 1, 2, 3; lf = 1, 2.5; lb = true, false;\n"
        "e = 1e3; one = single;\n");
    EXPECT_EQ(pl.get<int>("i"), 42);
    EXPECT_EQ(pl.get<std::int64_t>("big"), 9000000000LL);
    EXPECT_DOUBLE_EQ(pl.get<double>("f"), 2.5);
    EXPECT_FLOAT_EQ(pl.get<float>("f"), 2.5f);
    EXPECT_EQ(pl.get<int>("neg"), -3);
    EXPECT_DOUBLE_EQ(pl.get<double>("i"), 42.0); // int accepted as floating point
    EXPECT_TRUE(pl.get<bool>("b"));
    EXPECT_EQ(pl.get<std::string>("s"), "hello");
    EXPECT_EQ(pl.get<std::string>("q"), "with \"quotes\"");
    EXPECT_EQ(pl.get<std::vector<int>>("li"), (std::vector<int>{1, 2, 3}));
    EXPECT_EQ(pl.get<std::vector<std::int64_t>>("li"), (std::vector<std::int64_t>{1, 2, 3}));
    EXPECT_EQ(pl.get<std::vector<double>>("lf"), (std::vector<double>{1.0, 2.5}));
    EXPECT_EQ(pl.get<std::vector<float>>("lf"), (std::vector<float>{1.0f, 2.5f}));
    EXPECT_EQ(pl.get<std::vector<bool>>("lb"), (std::vector<bool>{true, false}));
    EXPECT_DOUBLE_EQ(pl.get<double>("e"), 1000.0);
    // A single value stands for a one-element list.
    EXPECT_EQ(pl.get<std::vector<std::string>>("one"), (std::vector<std::string>{"single"}));
    EXPECT_EQ(pl.get<std::vector<int>>("i"), (std::vector<int>{42}));
}

TEST(ParameterList, FallbackOnlyWhenMissing) {
    const auto pl = te::ParameterList::fromString("a = 1; s = x;");
    EXPECT_EQ(pl.get<int>("a", 7), 1);
    EXPECT_EQ(pl.get<int>("missing", 7), 7);
    EXPECT_EQ(pl.get<std::string>("g.missing", std::string("d")), "d");
    // A present value of the wrong type is an error, not the fallback.
    EXPECT_THROW(pl.get<int>("s", 7), te::Error);
}

TEST(ParameterList, HasAndIsGroup) {
    const auto pl = te::ParameterList::fromString("g = { h = { x = 1; } } v = 2;");
    EXPECT_TRUE(pl.has("g"));
    EXPECT_TRUE(pl.has("g.h"));
    EXPECT_TRUE(pl.has("g.h.x"));
    EXPECT_FALSE(pl.has("g.h.y"));
    EXPECT_FALSE(pl.has("v.x"));
    EXPECT_FALSE(pl.has(""));
    EXPECT_FALSE(pl.has("bad..path"));
    EXPECT_TRUE(pl.isGroup("g.h"));
    EXPECT_FALSE(pl.isGroup("g.h.x"));
    EXPECT_EQ(pl.typeOf("g"), te::ValueType::Group);
    EXPECT_EQ(pl.typeOf("v"), te::ValueType::Int);
}

TEST(ParameterList, SetAddsGroupsAndUpdates) {
    te::ParameterList pl;
    pl.set("screen.size.width", 640);
    pl.set("screen.size.height", 480);
    pl.set("screen.size.width", 800);
    pl.set("title", "T");
    pl.set("list", std::vector<std::string>{"a", "b"});
    EXPECT_EQ(pl.get<int>("screen.size.width"), 800);
    EXPECT_EQ(pl.get<int>("screen.size.height"), 480);
    EXPECT_EQ(pl.get<std::string>("title"), "T");
    EXPECT_EQ(pl.keys(), (std::vector<std::string>{"screen.size.width", "screen.size.height",
                                                   "title", "list"}));
    EXPECT_EQ(pl.locationOf("title").file, "<code>");
}

TEST(ParameterList, SetRefusesToChangeShape) {
    auto pl = te::ParameterList::fromString("g = { x = 1; } v = 2;");
    try {
        pl.set("g", 5);
        FAIL();
    } catch (const te::Error& e) {
        EXPECT_STREQ(e.what(), "cannot set 'g': it is a group (from <string>:1:1), not a value");
    }
    try {
        pl.set("v.x", 5);
        FAIL();
    } catch (const te::Error& e) {
        EXPECT_STREQ(e.what(),
                     "cannot set 'v.x': 'v' is a value (set at <string>:1:16), not a group");
    }
    EXPECT_THROW(pl.set("a..b", 1), te::Error);
    EXPECT_THROW(pl.set("x", std::numeric_limits<double>::infinity()), te::Error);
    EXPECT_EQ(pl.keys(), (std::vector<std::string>{"g.x", "v"})); // nothing changed
}

TEST(ParameterList, RemoveAndChildren) {
    auto pl = te::ParameterList::fromString("g = { a = 1; b = 2; } c = 3;");
    EXPECT_EQ(pl.children(""), (std::vector<std::string>{"g", "c"}));
    EXPECT_TRUE(pl.remove("g.a"));
    EXPECT_FALSE(pl.remove("g.a"));
    EXPECT_EQ(pl.children("g"), (std::vector<std::string>{"b"}));
    EXPECT_TRUE(pl.remove("g"));
    EXPECT_EQ(pl.keys(), (std::vector<std::string>{"c"}));
    EXPECT_TRUE(pl.children("missing").empty());
    EXPECT_THROW(pl.children("c"), te::Error);
}

TEST(ParameterList, LoadMergesLaterWins) {
    const auto a = tempFile("a.plf", "screen = { width = 1280; height = 720; }\nmode = camera;\n");
    const auto b = tempFile("b.plf", "screen = { width = 1920; }\nextra = 1;\n");
    te::ParameterList pl(a);
    pl.load(b);
    EXPECT_EQ(pl.get<int>("screen.width"), 1920);
    EXPECT_EQ(pl.get<int>("screen.height"), 720);
    EXPECT_EQ(pl.get<std::string>("mode"), "camera");
    EXPECT_EQ(pl.get<int>("extra"), 1);
    EXPECT_EQ(pl.locationOf("screen.width").str(), b.string() + ":1:12");
    EXPECT_EQ(pl.locationOf("screen.height").str(), a.string() + ":1:26");
}

TEST(ParameterList, OverrideAppliesPlfValue) {
    auto pl = te::ParameterList::fromString("input = { mode = camera; }");
    pl.applyOverride("input.mode=video");
    pl.applyOverride("input.imagelist = a.jpg, b.png");
    pl.applyOverride("title=ThirdEye Sample Application");
    pl.applyOverride("input.size.width=640");
    EXPECT_EQ(pl.get<std::string>("input.mode"), "video");
    EXPECT_EQ(pl.get<std::vector<std::string>>("input.imagelist"),
              (std::vector<std::string>{"a.jpg", "b.png"}));
    EXPECT_EQ(pl.get<std::string>("title"), "ThirdEye Sample Application");
    EXPECT_EQ(pl.get<int>("input.size.width"), 640);
    EXPECT_EQ(pl.locationOf("input.mode").str(), "--set input.mode=video");
}

TEST(ParameterList, SaveWritesParsableFile) {
    auto pl = te::ParameterList::fromString("a = { b = \"x y\"; c = 1.5; } d = p, q;");
    const auto dir = std::filesystem::temp_directory_path() / "te_config_tests";
    std::filesystem::create_directories(dir);
    const auto path = dir / "saved.plf";
    pl.save(path);
    EXPECT_EQ(te::ParameterList(path), pl);
    EXPECT_FALSE(std::filesystem::exists(dir / "saved.plf.tmp"));
}

TEST(ParameterList, PrintAllShowsOrigins) {
    const auto pl = te::ParameterList::fromString("a = 1;\ng = { b = two; }\n", "x.plf");
    std::ostringstream os;
    pl.printAll(os);
    EXPECT_EQ(os.str(), "a = 1;  # x.plf:1:1\ng = {\n    b = two;  # x.plf:2:7\n}\n");
    EXPECT_EQ(te::ParameterList::fromString(os.str()), pl); // still valid .plf
}

TEST(ParameterList, CopyAndMoveKeepTree) {
    auto pl = te::ParameterList::fromString("a = 1; g = { b = 2; }");
    te::ParameterList copy = pl;
    EXPECT_EQ(copy, pl);
    copy.set("a", 5);
    EXPECT_EQ(pl.get<int>("a"), 1);
    te::ParameterList moved = std::move(copy);
    EXPECT_EQ(moved.get<int>("a"), 5);
    copy = pl; // a moved-from list is usable again
    EXPECT_EQ(copy.get<int>("g.b"), 2);
}

TEST(ParameterList, EqualityIgnoresOrderButNotValuesOrTypes) {
    const auto a = te::ParameterList::fromString("x = 1; y = 2;");
    const auto b = te::ParameterList::fromString("y = 2; x = 1;");
    const auto c = te::ParameterList::fromString("y = 2; x = 1.0;");
    const auto d = te::ParameterList::fromString("y = 2; x = 1; z = {}");
    EXPECT_EQ(a, b);
    EXPECT_FALSE(a == c);
    EXPECT_FALSE(a == d);
}
