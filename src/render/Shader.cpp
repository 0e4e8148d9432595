#include "Gl.hpp"

#include <fstream>
#include <glm/gtc/type_ptr.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/render/EmbeddedShaders.hpp>
#include <thirdeye/render/Shader.hpp>
#include <utility>

namespace te {

namespace {

#if defined(__EMSCRIPTEN__)
constexpr std::string_view kHeader = "#version 300 es\n"
                                     "precision highp float;\n"
                                     "precision highp int;\n"
                                     "precision highp sampler2DShadow;\n"
                                     "#define TE_GLES 1\n";
#else
constexpr std::string_view kHeader = "#version 330 core\n";
#endif

struct Origin {
    std::string file;
    int line = 0; // 1-based line in `file`
};

struct Expanded {
    std::string text;
    std::vector<Origin> lines;            // origin of each line of `text`
    std::vector<std::string> sourceLines; // the text of each line, for quoting
};

struct SourceFile {
    std::string text;
    std::filesystem::path path; // empty for embedded or inline sources
};

std::string readFile(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in)
        throw Error("shader: cannot read '" + p.string() + "'");
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Small hand-written matchers (std::regex trips GCC 12's -Wmaybe-uninitialized
// under sanitizers, and these run on every shader line).
struct Cursor {
    std::string_view s;
    std::size_t i = 0;
    void spaces() {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\t'))
            ++i;
    }
    bool literal(std::string_view t) {
        if (s.substr(i, t.size()) != t)
            return false;
        i += t.size();
        return true;
    }
    bool number(int& out) {
        const std::size_t start = i;
        long v = 0;
        while (i < s.size() && s[i] >= '0' && s[i] <= '9' && i - start < 9)
            v = v * 10 + (s[i++] - '0');
        out = static_cast<int>(v);
        return i > start;
    }
    std::string_view rest() const { return s.substr(i); }
};

// `#include "name"` (spaces allowed around the #) -> name.
std::optional<std::string> includeName(std::string_view line) {
    Cursor c{line};
    c.spaces();
    if (!c.literal("#"))
        return std::nullopt;
    c.spaces();
    if (!c.literal("include"))
        return std::nullopt;
    c.spaces();
    if (!c.literal("\""))
        return std::nullopt;
    const std::size_t end = line.find('"', c.i);
    if (end == std::string_view::npos || end == c.i)
        return std::nullopt;
    std::string name(line.substr(c.i, end - c.i));
    c.i = end + 1;
    c.spaces();
    return c.i == line.size() ? std::optional<std::string>(name) : std::nullopt;
}

bool isVersionLine(std::string_view line) {
    Cursor c{line};
    c.spaces();
    if (!c.literal("#"))
        return false;
    c.spaces();
    if (!c.literal("version"))
        return false;
    return c.i == line.size() || line[c.i] == ' ' || line[c.i] == '\t';
}

// One driver log line -> source line, column (may be empty) and message:
// Mesa "0:7(12): error: ...", ANGLE/Adreno "ERROR: 0:7: ...", NVIDIA "0(7) : error ...".
bool parseLogLine(std::string_view line, int& lineNo, std::string& column, std::string& text) {
    Cursor c{line};
    c.spaces();
    if (!c.literal("ERROR:"))
        c.literal("WARNING:");
    c.spaces();
    int file = 0;
    if (!c.number(file))
        return false;
    if (c.literal(":")) {
        if (!c.number(lineNo))
            return false;
        if (c.literal("(")) { // Mesa
            int col = 0;
            if (!c.number(col) || !c.literal(")"))
                return false;
            column = std::to_string(col);
        }
        if (!c.literal(":"))
            return false;
    } else if (c.literal("(")) { // NVIDIA
        if (!c.number(lineNo) || !c.literal(")"))
            return false;
        c.spaces();
        if (!c.literal(":"))
            return false;
    } else {
        return false;
    }
    c.spaces();
    text = std::string(c.rest());
    return true;
}

std::string embeddedList() {
    std::string s;
    for (auto n : embeddedShaderNames())
        s += (s.empty() ? "" : ", ") + std::string(n);
    return s;
}

SourceFile resolve(const std::string& name, const std::filesystem::path& dir) {
    if (!dir.empty()) {
        const auto p = dir / name;
        std::error_code ec;
        if (std::filesystem::is_regular_file(p, ec))
            return {readFile(p), p};
    }
    if (auto e = embeddedShader(name))
        return {std::string(*e), {}};
    throw Error("shader '" + name + "': not found" +
                (dir.empty() ? std::string() : " in render.shaderdir '" + dir.string() + "' or") +
                " among the embedded shaders (" + embeddedList() + ")");
}

void addWatch(std::vector<std::pair<std::filesystem::path, std::filesystem::file_time_type>>* w,
              const std::filesystem::path& p) {
    if (!w || p.empty())
        return;
    std::error_code ec;
    w->push_back({p, std::filesystem::last_write_time(p, ec)});
}

using WatchList = std::vector<std::pair<std::filesystem::path, std::filesystem::file_time_type>>;

void expandInto(Expanded& out, const std::string& name, const std::string& text,
                const std::filesystem::path& dir, std::set<std::string>& included, WatchList* watch,
                int depth) {
    std::istringstream in(text);
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (isVersionLine(line))
            throw Error("shader '" + name + "':" + std::to_string(number) +
                        ": remove the #version line; ThirdEye adds the version for each target "
                        "(\"#version 330 core\" on the desktop, \"#version 300 es\" for WebGL2)");
        if (const auto includeLine = includeName(line)) {
            const std::string inc = *includeLine;
            if (depth > 16)
                throw Error("shader '" + name + "':" + std::to_string(number) +
                            ": includes nested too deeply (a cycle?)");
            if (included.insert(inc).second) {
                SourceFile f;
                try {
                    f = resolve(inc, dir);
                } catch (const Error& e) {
                    throw Error(name + ":" + std::to_string(number) + ": #include \"" + inc +
                                "\": " + e.what());
                }
                addWatch(watch, f.path);
                expandInto(out, inc, f.text, dir, included, watch, depth + 1);
            }
            // Keep line numbering simple: the include line itself becomes empty.
            out.text += "\n";
            out.lines.push_back({name, number});
            out.sourceLines.push_back(line);
            continue;
        }
        out.text += line;
        out.text += '\n';
        out.lines.push_back({name, number});
        out.sourceLines.push_back(line);
    }
}

Expanded expand(const std::string& name, const std::string& text, const std::filesystem::path& dir,
                const std::vector<std::string>& defines, WatchList* watch) {
    Expanded out;
    std::istringstream hdr{std::string(kHeader)};
    std::string line;
    int n = 0;
    while (std::getline(hdr, line)) {
        out.text += line + "\n";
        out.lines.push_back({"<header>", ++n});
        out.sourceLines.push_back(line);
    }
    for (const auto& d : defines) {
        out.text += "#define " + d + "\n";
        out.lines.push_back({"<define>", ++n});
        out.sourceLines.push_back("#define " + d);
    }
    std::set<std::string> included;
    expandInto(out, name, text, dir, included, watch, 0);
    return out;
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

// Rewrites a driver's compile log with file names, source lines and quotes.
std::string formatLog(const std::string& log, const Expanded& src) {
    // Mesa "0:7(12): error: ...", ANGLE/Adreno "ERROR: 0:7: ...", NVIDIA "0(7) : error ...".
    std::ostringstream os;
    std::istringstream in(log);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty())
            continue;
        int lineNo = -1;
        std::string column, text;
        if (!parseLogLine(line, lineNo, column, text))
            lineNo = -1;
        if (lineNo >= 1 && lineNo <= static_cast<int>(src.lines.size())) {
            const Origin& o = src.lines[static_cast<std::size_t>(lineNo - 1)];
            os << "  " << o.file << ":" << o.line << (column.empty() ? "" : ":" + column) << ": "
               << text << "\n";
            std::string quoted = src.sourceLines[static_cast<std::size_t>(lineNo - 1)];
            std::ostringstream num;
            num << o.line;
            os << "    " << std::string(num.str().size() < 5 ? 5 - num.str().size() : 0, ' ')
               << o.line << " | " << quoted << "\n";
        } else {
            os << "  " << line << "\n";
        }
    }
    std::string s = os.str();
    if (!s.empty() && s.back() == '\n')
        s.pop_back();
    return s;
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
                    formatLog(log, src));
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
    return kHeader;
}

Shader Shader::fromSource(const std::string& name, std::string_view vertexSource,
                          std::string_view fragmentSource,
                          const std::vector<std::string>& defines) {
    const std::string vn = name + ".vert", fn = name + ".frag";
    const Expanded v = expand(vn, std::string(vertexSource), {}, defines, nullptr);
    const Expanded f = expand(fn, std::string(fragmentSource), {}, defines, nullptr);
    Shader s;
    s.m_program = linkProgram(name, vn, v, fn, f);
    s.m_name = name;
    return s;
}

Shader Shader::build(const Recipe& r, std::vector<Watched>& watched) {
    WatchList w;
    const SourceFile vf = resolve(r.vertexName, r.directory);
    const SourceFile ff = resolve(r.fragmentName, r.directory);
    addWatch(&w, vf.path);
    addWatch(&w, ff.path);
    const Expanded v = expand(r.vertexName, vf.text, r.directory, r.defines, &w);
    const Expanded f = expand(r.fragmentName, ff.text, r.directory, r.defines, &w);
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
