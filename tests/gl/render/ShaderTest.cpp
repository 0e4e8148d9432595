#include "GlTest.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <gmock/gmock.h>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/render/EmbeddedShaders.hpp>
#include <thirdeye/render/Shader.hpp>
#include <thread>

using namespace te;
using ::testing::HasSubstr;

namespace {

class ShaderTest : public test::GlTest {};

const char* kVert = "layout(location = 0) in vec3 aPosition;\n"
                    "void main() { gl_Position = vec4(aPosition, 1.0); }\n";

std::string errorOf(const std::function<void()>& fn) {
    try {
        fn();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

std::filesystem::path tempDir(const std::string& name) {
    auto d = std::filesystem::temp_directory_path() /
             ("thirdeye-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

void write(const std::filesystem::path& p, const std::string& text) {
    std::ofstream(p) << text;
}

} // namespace

TEST_F(ShaderTest, CompileErrorNamesFileStageLineAndQuotesTheLine) {
    const std::string msg = errorOf([] {
        Shader::fromSource("broken", kVert,
                           "out vec4 fragColor;\n"
                           "void main() {\n"
                           "    fragColor = colour;\n"
                           "}\n");
    });
    EXPECT_THAT(msg, HasSubstr("shader 'broken.frag' (fragment) does not compile"));
    EXPECT_THAT(msg, HasSubstr("broken.frag:3:"));
    EXPECT_THAT(msg, HasSubstr("3 |     fragColor = colour;"));
    EXPECT_THAT(msg, HasSubstr("colour"));
}

TEST_F(ShaderTest, VertexErrorsNameTheVertexStage) {
    const std::string msg = errorOf([] {
        Shader::fromSource("v", "void main() { gl_Position = vec4(1.0) * nope; }\n",
                           "out vec4 c; void main() { c = vec4(1.0); }\n");
    });
    EXPECT_THAT(msg, HasSubstr("shader 'v.vert' (vertex) does not compile"));
    EXPECT_THAT(msg, HasSubstr("v.vert:1"));
}

TEST_F(ShaderTest, LinkErrorNamesBothFiles) {
    const std::string msg = errorOf([] {
        Shader::fromSource("mismatch",
                           "out vec3 vColour;\n"
                           "void main() { vColour = vec3(1.0); gl_Position = vec4(0.0); }\n",
                           "in vec4 vColour;\nout vec4 c;\n"
                           "void main() { c = vColour; }\n");
    });
    EXPECT_THAT(msg, HasSubstr("shader program 'mismatch' (mismatch.vert + mismatch.frag) does "
                               "not link"));
}

TEST_F(ShaderTest, VersionLinesAreRejectedWithAReason) {
    const std::string msg = errorOf([] {
        Shader::fromSource("old", std::string("#version 330 core\n") + kVert,
                           "out vec4 c; void main() { c = vec4(1.0); }\n");
    });
    EXPECT_THAT(msg, HasSubstr("old.vert':1: remove the #version line"));
}

TEST_F(ShaderTest, EmbeddedShadersCompileWithEveryBackgroundVariant) {
    EXPECT_TRUE(embeddedShader("model.frag").has_value());
    EXPECT_FALSE(embeddedShader("no-such.frag").has_value());
    for (const char* format : {"FORMAT_RGBA", "FORMAT_NV12", "FORMAT_I420", "FORMAT_YUYV"})
        for (bool linear : {false, true}) {
            std::vector<std::string> d{format, "UNDISTORT"};
            if (linear)
                d.push_back("LINEAR");
            EXPECT_NO_THROW(Shader::load("fullscreen.vert", "background.frag", {.defines = d}))
                << format;
        }
    EXPECT_NO_THROW(Shader::load("model.vert", "model.frag"));
}

TEST_F(ShaderTest, UnknownNameListsTheEmbeddedShaders) {
    const std::string msg = errorOf([] { Shader::load("nope.vert", "model.frag"); });
    EXPECT_THAT(msg, HasSubstr("shader 'nope.vert': not found"));
    EXPECT_THAT(msg, HasSubstr("model.frag"));
}

TEST_F(ShaderTest, ErrorsInIncludedFilesNameTheIncludedFile) {
    const auto dir = tempDir("shader-include");
    write(dir / "helper.glsl", "float helper() {\n    return missing;\n}\n");
    write(dir / "uses.frag", "#include \"helper.glsl\"\nout vec4 c;\n"
                             "void main() { c = vec4(helper()); }\n");
    write(dir / "uses.vert", kVert);
    const std::string msg =
        errorOf([&] { Shader::load("uses.vert", "uses.frag", {.directory = dir}); });
    EXPECT_THAT(msg, HasSubstr("helper.glsl:2"));
    EXPECT_THAT(msg, HasSubstr("2 |     return missing;"));
    std::filesystem::remove_all(dir);
}

TEST_F(ShaderTest, ReloadKeepsTheLastGoodProgramWhenAnEditDoesNotCompile) {
    const auto dir = tempDir("shader-reload");
    write(dir / "live.vert", kVert);
    write(dir / "live.frag", "out vec4 c;\nuniform float uA;\nvoid main() { c = vec4(uA); }\n");
    Shader s = Shader::load("live.vert", "live.frag", {.directory = dir});
    const unsigned good = s.id();
    EXPECT_FALSE(s.reloadIfChanged()); // nothing changed

    // File times can be coarse: set them explicitly.
    auto bump = [&](const std::filesystem::path& p) {
        std::filesystem::last_write_time(p, std::filesystem::last_write_time(p) +
                                                std::chrono::seconds(2));
    };
    write(dir / "live.frag", "out vec4 c;\nvoid main() { c = vec4(oops); }\n");
    bump(dir / "live.frag");
    {
        LogCapture log;
        EXPECT_FALSE(s.reloadIfChanged());
        EXPECT_TRUE(log.contains("live.frag:2", LogLevel::Warning));
        EXPECT_TRUE(log.contains("keeping the last good program", LogLevel::Warning));
    }
    EXPECT_EQ(s.id(), good);
    EXPECT_GE(s.uniformLocation("uA"), 0); // still the old program

    write(dir / "live.frag", "out vec4 c;\nuniform float uB;\nvoid main() { c = vec4(uB); }\n");
    bump(dir / "live.frag");
    EXPECT_TRUE(s.reloadIfChanged());
    EXPECT_GE(s.uniformLocation("uB"), 0);
    EXPECT_EQ(s.uniformLocation("uA"), -1);
    std::filesystem::remove_all(dir);
}

TEST_F(ShaderTest, ShaderDirOverridesOnlyTheFilesItHolds) {
    const auto dir = tempDir("shader-override");
    write(dir / "model.frag", "out vec4 fragColor;\nuniform vec4 uOverride;\n"
                              "void main() { fragColor = uOverride; }\n");
    Shader s = Shader::load("model.vert", "model.frag", {.directory = dir});
    EXPECT_GE(s.uniformLocation("uOverride"), 0);   // the directory's fragment shader
    EXPECT_GE(s.uniformLocation("uProjection"), 0); // the embedded vertex shader
    std::filesystem::remove_all(dir);
}
