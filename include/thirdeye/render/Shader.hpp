// Shader: a linked GLSL program (vertex + fragment) owning its GL name;
// move-only.
//
// Sources are written once without a #version line; ThirdEye adds
// "#version 330 core" on the desktop and "#version 300 es" (with precision
// statements) for WebGL2, plus one "#define NAME" per requested define and
// TE_GLES on ES. `#include "common.glsl"` pulls in another shader file
// (each file at most once).
//
// Errors: compile and link failures throw te::Error naming the shader file,
// the stage and the line, quoting the offending source line:
//
//   shader 'broken.frag' (fragment) does not compile:
//     broken.frag:7:12: error: `colour' undeclared
//         7 |     fragColor = colour;
//
// Hot reload: Shader::load() takes files from `directory` (render.shaderdir)
// when they are there and from the embedded copies (EmbeddedShaders.hpp)
// otherwise. reloadIfChanged() rebuilds the program when a file in the
// directory changed; an edit that does not compile is logged as a warning and
// the last good program stays in use.
//
//   te::Shader s = te::Shader::load("model.vert", "model.frag", {.directory = dir});
//   s.use();
//   s.set("uColor", glm::vec4(1, 0, 0, 1));
//   if (s.reloadIfChanged()) { /* uniforms of the new program need setting again */ }
#pragma once

#include <filesystem>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace te {

/// Where shader files come from and what is defined in them.
struct ShaderLoadOptions {
    /// Where to look for shader files first (render.shaderdir); empty: embedded only.
    std::filesystem::path directory{};
    /// Each becomes "\#define <text>" after the \#version line ("USE_TEXTURE", "SAMPLES 16").
    std::vector<std::string> defines{};
};

/// A linked GLSL program, RAII, with uniform setters and hot reload (see
/// the top of this file).
class Shader {
public:
    Shader() = default; ///< empty: no program
    /// Builds a program from source text; `name` stands for it in messages
    /// ("<name>.vert", "<name>.frag"). Includes resolve to embedded files.
    static Shader fromSource(const std::string& name, std::string_view vertexSource,
                             std::string_view fragmentSource,
                             const std::vector<std::string>& defines = {});
    /// Builds a program from named files (see above); throws te::Error when a
    /// name is neither in the directory nor embedded.
    static Shader load(const std::string& vertexName, const std::string& fragmentName,
                       const ShaderLoadOptions& options = {});

    ~Shader();
    ///@{
    /// Takes over `other`'s program (`other` is left empty).
    Shader(Shader&& other) noexcept;
    Shader& operator=(Shader&& other) noexcept;
    ///@}
    Shader(const Shader&) = delete;
    Shader& operator=(const Shader&) = delete;

    /// Rebuilds when a watched file changed (load() with a directory only);
    /// true when the program was replaced. Never throws for a bad edit.
    bool reloadIfChanged();

    void use() const; ///< binds the program (glUseProgram)
    /// Location of a uniform (cached); -1 when the program has no such
    /// active uniform, which set() ignores as GL does.
    int uniformLocation(std::string_view name) const;

    ///@{
    /// Sets uniform `name` of the program bound with use() (ignored when
    /// the program has no such active uniform).
    void set(std::string_view name, int v) const;
    void set(std::string_view name, bool v) const { set(name, v ? 1 : 0); }
    void set(std::string_view name, float v) const;
    void set(std::string_view name, const glm::vec2& v) const;
    void set(std::string_view name, const glm::vec3& v) const;
    void set(std::string_view name, const glm::vec4& v) const;
    void set(std::string_view name, const glm::ivec2& v) const;
    void set(std::string_view name, const glm::ivec4& v) const;
    void set(std::string_view name, const glm::mat3& m) const;
    void set(std::string_view name, const glm::mat4& m) const;
    void set(std::string_view name, const std::vector<glm::vec2>& v) const;
    ///@}

    unsigned id() const { return m_program; }          ///< the GL program name
    const std::string& name() const { return m_name; } ///< for messages
    bool empty() const { return m_program == 0; }      ///< no program

    /// The \#version/precision header this build prepends (for tools and tests).
    static std::string_view glslHeader();

private:
    struct Recipe {
        std::string vertexName, fragmentName;
        std::filesystem::path directory{};
        std::vector<std::string> defines{};
    };
    struct Watched {
        std::filesystem::path file;
        std::filesystem::file_time_type time;
    };
    static Shader build(const Recipe& recipe, std::vector<Watched>& watched);
    void reset();

    unsigned m_program = 0;
    std::string m_name;
    Recipe m_recipe;
    std::vector<Watched> m_watched;
    mutable std::map<std::string, int, std::less<>> m_locations;
};

} // namespace te
