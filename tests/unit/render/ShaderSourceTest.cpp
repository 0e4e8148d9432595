// The shader preprocessor without a GL context: includes (once each, inside
// the shader folder only), cycles, #version, driver log mapping.
#include <filesystem>
#include <fstream>
#include <functional>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/render/ShaderSource.hpp>
#include <unistd.h>

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

struct Folder {
    fs::path root = fs::temp_directory_path() / ("te-shadersrc-" + std::to_string(::getpid()));
    fs::path dir = root / "shaders";
    Folder() {
        fs::remove_all(root);
        fs::create_directories(dir);
        std::ofstream(root / "secret.glsl") << "CANARY_SECRET_LINE\n";
    }
    ~Folder() { fs::remove_all(root); }
    void put(const std::string& name, const std::string& text) const {
        std::ofstream(dir / name) << text;
    }
};

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const te::Error& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

TEST(ShaderSource, ExpandsIncludesOnceAndMapsLines) {
    Folder f;
    f.put("a.glsl", "float a;\n");
    f.put("main.frag", "#include \"a.glsl\"\n#include \"a.glsl\"\nvoid main() {}\n");
    const auto e = te::expandShader("main.frag", "#include \"a.glsl\"\n#include \"a.glsl\"\nx;\n",
                                    f.dir, {"FOO 1"});
    EXPECT_THAT(e.text, HasSubstr("#define FOO 1\nfloat a;\n"));
    EXPECT_EQ(e.text.find("float a;"), e.text.rfind("float a;")); // once
    ASSERT_EQ(e.read.size(), 1u);
    EXPECT_EQ(e.read[0], f.dir / "a.glsl");
    EXPECT_EQ(e.lines.back().file, "main.frag");
    EXPECT_EQ(e.lines.back().line, 3);
}

TEST(ShaderSource, ASelfIncludeNamesTheCycle) {
    Folder f;
    f.put("loop.glsl", "#include \"loop.glsl\"\n");
    f.put("b.glsl", "#include \"c.glsl\"\n");
    f.put("c.glsl", "\n#include \"b.glsl\"\n");
    EXPECT_EQ(errorOf([&] { te::expandShader("loop.glsl", "#include \"loop.glsl\"\n", f.dir); }),
              "loop.glsl:1: #include \"loop.glsl\" is a cycle: loop.glsl -> loop.glsl");
    EXPECT_EQ(errorOf([&] { te::expandShader("b.glsl", "#include \"c.glsl\"\n", f.dir); }),
              "c.glsl:2: #include \"b.glsl\" is a cycle: b.glsl -> c.glsl -> b.glsl");
}

TEST(ShaderSource, IncludesOutsideTheFolderAreRefusedWithoutReadingThem) {
    Folder f;
    for (const std::string ref :
         {"../secret.glsl", "../../../../etc/passwd", "/etc/passwd", "sub/../../secret.glsl"}) {
        const std::string e =
            errorOf([&] { te::expandShader("m.frag", "#include \"" + ref + "\"\n", f.dir); });
        EXPECT_THAT(e, HasSubstr("m.frag:1: #include \"" + ref + "\": '" + ref + "' is refused"));
        EXPECT_THAT(e, Not(HasSubstr("CANARY")));
        EXPECT_THAT(e, Not(HasSubstr("root:")));
    }
}

TEST(ShaderSource, AVersionLineIsAnError) {
    EXPECT_THAT(errorOf([] { te::expandShader("v.frag", "// hi\n  #  version 330\n", {}); }),
                HasSubstr("shader 'v.frag':2: remove the #version line"));
}

TEST(ShaderSource, EmbeddedShadersAreFoundWithoutAFolder) {
    const te::ShaderFile s = te::findShaderFile("lighting.glsl", {});
    EXPECT_FALSE(s.text.empty());
    EXPECT_TRUE(s.path.empty());
    EXPECT_THAT(errorOf([] { te::findShaderFile("nope.glsl", {}); }),
                HasSubstr("shader 'nope.glsl': not found among the embedded shaders"));
}

TEST(ShaderSource, DriverLogsMapToFilesAndLines) {
    Folder f;
    f.put("inc.glsl", "float b = q;\n");
    const auto e = te::expandShader("m.frag", "#include \"inc.glsl\"\nvoid main() {}\n", f.dir);
    // The included line is line 2 of the expanded text (after the header).
    const int line = static_cast<int>(te::shaderHeader().size() > 0 ? 2 : 1);
    int n = 0;
    std::string col, text;
    ASSERT_TRUE(te::parseShaderLogLine("0:" + std::to_string(line) + "(7): error: `q' undeclared",
                                       n, col, text));
    EXPECT_EQ(n, line);
    EXPECT_EQ(col, "7");
    EXPECT_EQ(text, "error: `q' undeclared");
    EXPECT_TRUE(te::parseShaderLogLine("ERROR: 0:3: bad", n, col, text));
    EXPECT_TRUE(te::parseShaderLogLine("0(4) : error C1: x", n, col, text));
    EXPECT_FALSE(te::parseShaderLogLine("random text", n, col, text));
    const std::string nice =
        te::formatShaderLog("0:" + std::to_string(line) + "(7): error: `q' undeclared", e);
    EXPECT_THAT(nice, HasSubstr("inc.glsl:1:7: error: `q' undeclared"));
    EXPECT_THAT(nice, HasSubstr("1 | float b = q;"));
}
