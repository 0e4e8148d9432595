#include "Gl.hpp"

#include <glm/gtc/type_ptr.hpp>
#include <sstream>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/render/EmbeddedShaders.hpp>
#include <thirdeye/render/Shader.hpp>
#include <thirdeye/render/ShaderSource.hpp>
#include <utility>

namespace te {

namespace {

using Expanded = ExpandedShader;
using WatchList = std::vector<std::pair<std::filesystem::path, std::filesystem::file_time_type>>;

void addWatch(WatchList* w, const std::filesystem::path& p) {
    if (!w || p.empty())
        return;
    std::error_code ec;
    w->push_back({p, std::filesystem::last_write_time(p, ec)});
}

std::string infoLog(GLuint object, bool program) {
    GLint len = 0;
    if (program)
        glGetProgramiv(object, GL_INFO_LOG_LENGTH, &len);
    else
        glGetShaderiv(object, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<std::size_t>(len > 1 ? len : 1), '\0');
    if (program)
        glGetProgramInfoLog(object, len, nullptr, log.data());
    else
        glGetShaderInfoLog(object, len, nullptr, log.data());
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n'))
        log.pop_back();
    return log;
}

GLuint compileStage(GLenum stage, const std::string& name, const Expanded& src) {
    GLuint s = glCreateShader(stage);
    const char* text = src.text.c_str();
    glShaderSource(s, 1, &text, nullptr);
    glCompileShader(s);
    GLint ok = GL_FALSE;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        const std::string log = infoLog(s, false);
        glDeleteShader(s);
        throw Error("shader '" + name + "' (" +
                    (stage == GL_VERTEX_SHADER ? "vertex" : "fragment") + ") does not compile:\n" +
                    formatShaderLog(log, src));
    }
    return s;
}

GLuint linkProgram(const std::string& programName, const std::string& vertName,
                   const Expanded& vert, const std::string& fragName, const Expanded& frag) {
    GLuint vs = compileStage(GL_VERTEX_SHADER, vertName, vert);
    GLuint fs = 0;
    try {
        fs = compileStage(GL_FRAGMENT_SHADER, fragName, frag);
    } catch (...) {
        glDeleteShader(vs);
        throw;
    }
    GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    // Fixed attribute slots shared by every mesh (Mesh.hpp); the shaders also
    // say so with layout(location) but ES 1-style shaders may not.
    glLinkProgram(p);
    glDetachShader(p, vs);
    glDetachShader(p, fs);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = GL_FALSE;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        const std::string log = infoLog(p, true);
        glDeleteProgram(p);
        throw Error("shader program '" + programName + "' (" + vertName + " + " + fragName +
                    ") does not link:\n  " + log);
    }
    return p;
}

} // namespace

std::string_view Shader::glslHeader() {
    return shaderHeader();
}

Shader Shader::fromSource(const std::string& name, std::string_view vertexSource,
                          std::string_view fragmentSource,
                          const std::vector<std::string>& defines) {
    const std::string vn = name + ".vert", fn = name + ".frag";
    const Expanded v = expandShader(vn, std::string(vertexSource), {}, defines);
    const Expanded f = expandShader(fn, std::string(fragmentSource), {}, defines);
    Shader s;
    s.m_program = linkProgram(name, vn, v, fn, f);
    s.m_name = name;
    return s;
}

Shader Shader::build(const Recipe& r, std::vector<Watched>& watched) {
    if (!r.directory.empty()) { // a mistyped render.shaderdir must not fall back silently
        std::error_code ec;
        if (!std::filesystem::exists(r.directory, ec))
            throw Error("render.shaderdir '" + r.directory.string() + "': no such folder");
        if (!std::filesystem::is_directory(r.directory, ec))
            throw Error("render.shaderdir '" + r.directory.string() + "': is not a folder");
    }
    WatchList w;
    const ShaderFile vf = findShaderFile(r.vertexName, r.directory);
    const ShaderFile ff = findShaderFile(r.fragmentName, r.directory);
    addWatch(&w, vf.path);
    addWatch(&w, ff.path);
    const Expanded v = expandShader(r.vertexName, vf.text, r.directory, r.defines);
    const Expanded f = expandShader(r.fragmentName, ff.text, r.directory, r.defines);
    for (const auto* e : {&v, &f})
        for (const auto& p : e->read)
            addWatch(&w, p);
    std::string name = r.vertexName;
    if (auto dot = name.rfind('.'); dot != std::string::npos)
        name.resize(dot);
    Shader s;
    s.m_program = linkProgram(name, r.vertexName, v, r.fragmentName, f);
    s.m_name = name;
    s.m_recipe = r;
    watched.clear();
    for (auto& [p, t] : w)
        watched.push_back({p, t});
    return s;
}

Shader Shader::load(const std::string& vertexName, const std::string& fragmentName,
                    const ShaderLoadOptions& options) {
    Recipe r{vertexName, fragmentName, options.directory, options.defines};
    std::vector<Watched> watched;
    Shader s = build(r, watched);
    s.m_watched = std::move(watched);
    return s;
}

bool Shader::reloadIfChanged() {
    if (m_recipe.directory.empty())
        return false;
    bool changed = false;
    for (auto& w : m_watched) {
        std::error_code ec;
        const auto t = std::filesystem::last_write_time(w.file, ec);
        if (!ec && t != w.time) {
            changed = true;
            w.time = t;
        }
    }
    // A file newly placed in the directory overrides its embedded copy.
    for (const auto* n : {&m_recipe.vertexName, &m_recipe.fragmentName}) {
        std::error_code ec;
        const auto p = m_recipe.directory / *n;
        bool known = false;
        for (auto& w : m_watched)
            known = known || w.file == p;
        if (!known && std::filesystem::is_regular_file(p, ec)) {
            changed = true;
            m_watched.push_back({p, std::filesystem::last_write_time(p, ec)});
        }
    }
    if (!changed)
        return false;
    try {
        std::vector<Watched> watched;
        Shader fresh = build(m_recipe, watched);
        fresh.m_watched = std::move(watched);
        *this = std::move(fresh);
        logInfo("shader '" + m_name + "' reloaded from " + m_recipe.directory.string());
        return true;
    } catch (const Error& e) {
        logWarning(std::string(e.what()) + "\n  (keeping the last good program of '" + m_name +
                   "')");
        return false;
    }
}

Shader::~Shader() {
    reset();
}

void Shader::reset() {
    if (m_program)
        glDeleteProgram(m_program);
    m_program = 0;
    m_locations.clear();
}

Shader::Shader(Shader&& o) noexcept
    : m_program(std::exchange(o.m_program, 0u)), m_name(std::move(o.m_name)),
      m_recipe(std::move(o.m_recipe)), m_watched(std::move(o.m_watched)),
      m_locations(std::move(o.m_locations)) {}

Shader& Shader::operator=(Shader&& o) noexcept {
    if (this != &o) {
        reset();
        m_program = std::exchange(o.m_program, 0u);
        m_name = std::move(o.m_name);
        m_recipe = std::move(o.m_recipe);
        m_watched = std::move(o.m_watched);
        m_locations = std::move(o.m_locations);
    }
    return *this;
}

void Shader::use() const {
    glUseProgram(m_program);
}

int Shader::uniformLocation(std::string_view name) const {
    if (auto it = m_locations.find(name); it != m_locations.end())
        return it->second;
    const std::string key(name);
    const int loc = glGetUniformLocation(m_program, key.c_str());
    m_locations.emplace(key, loc);
    return loc;
}

void Shader::set(std::string_view n, int v) const {
    glUniform1i(uniformLocation(n), v);
}
void Shader::set(std::string_view n, float v) const {
    glUniform1f(uniformLocation(n), v);
}
void Shader::set(std::string_view n, const glm::vec2& v) const {
    glUniform2fv(uniformLocation(n), 1, glm::value_ptr(v));
}
void Shader::set(std::string_view n, const glm::vec3& v) const {
    glUniform3fv(uniformLocation(n), 1, glm::value_ptr(v));
}
void Shader::set(std::string_view n, const glm::vec4& v) const {
    glUniform4fv(uniformLocation(n), 1, glm::value_ptr(v));
}
void Shader::set(std::string_view n, const glm::ivec2& v) const {
    glUniform2iv(uniformLocation(n), 1, glm::value_ptr(v));
}
void Shader::set(std::string_view n, const glm::ivec4& v) const {
    glUniform4iv(uniformLocation(n), 1, glm::value_ptr(v));
}
void Shader::set(std::string_view n, const glm::mat3& m) const {
    glUniformMatrix3fv(uniformLocation(n), 1, GL_FALSE, glm::value_ptr(m));
}
void Shader::set(std::string_view n, const glm::mat4& m) const {
    glUniformMatrix4fv(uniformLocation(n), 1, GL_FALSE, glm::value_ptr(m));
}
void Shader::set(std::string_view n, const std::vector<glm::vec2>& v) const {
    if (!v.empty())
        glUniform2fv(uniformLocation(n), static_cast<GLsizei>(v.size()), glm::value_ptr(v[0]));
}

} // namespace te
