#include <algorithm>
#include <optional>
#include <sstream>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/InputFile.hpp>
#include <thirdeye/render/EmbeddedShaders.hpp>
#include <thirdeye/render/ShaderSource.hpp>

namespace te {

namespace {

#if defined(__EMSCRIPTEN__)
constexpr std::string_view kHeader = "#version 300 es\n"
                                     "precision highp float;\n"
                                     "precision highp int;\n"
                                     "precision highp sampler2DShadow;\n"
                                     // ES defaults samplers to lowp: float maps (undistortion,
                                     // depth) would lose their precision on phones.
                                     "precision highp sampler2D;\n"
                                     "precision highp samplerCube;\n"
                                     "#define TE_GLES 1\n";
#else
constexpr std::string_view kHeader = "#version 330 core\n";
#endif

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
bool parseLine(std::string_view line, int& lineNo, std::string& column, std::string& text) {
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

// The files being expanded, outermost first: an include of one of them is a cycle.
struct Expansion {
    ExpandedShader& out;
    const std::filesystem::path& dir;
    std::vector<std::string> stack;
    std::vector<std::string> done; // included once already: later includes are skipped
};

void expandInto(Expansion& x, const std::string& name, const std::string& text) {
    x.stack.push_back(name);
    std::istringstream in(text);
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        const std::string at = name + ":" + std::to_string(number) + ": ";
        if (isVersionLine(line))
            throw Error("shader '" + name + "':" + std::to_string(number) +
                        ": remove the #version line; ThirdEye adds the version for each target "
                        "(\"#version 330 core\" on the desktop, \"#version 300 es\" for WebGL2)");
        if (const auto includeLine = includeName(line)) {
            const std::string inc = *includeLine;
            if (std::find(x.stack.begin(), x.stack.end(), inc) != x.stack.end()) {
                std::string cycle;
                for (auto it = std::find(x.stack.begin(), x.stack.end(), inc); it != x.stack.end();
                     ++it)
                    cycle += *it + " -> ";
                throw Error(at + "#include \"" + inc + "\" is a cycle: " + cycle + inc);
            }
            if (x.stack.size() > 32)
                throw Error(at + "includes nested more than 32 deep");
            if (std::find(x.done.begin(), x.done.end(), inc) == x.done.end()) {
                x.done.push_back(inc);
                ShaderFile f;
                try {
                    f = findShaderFile(inc, x.dir);
                } catch (const Error& e) {
                    throw Error(at + "#include \"" + inc + "\": " + e.what());
                }
                if (!f.path.empty())
                    x.out.read.push_back(f.path);
                expandInto(x, inc, f.text);
            }
            // Keep line numbering simple: the include line itself becomes empty.
            x.out.text += "\n";
            x.out.lines.push_back({name, number});
            x.out.sourceLines.push_back(line);
            continue;
        }
        x.out.text += line;
        x.out.text += '\n';
        x.out.lines.push_back({name, number});
        x.out.sourceLines.push_back(line);
    }
    x.stack.pop_back();
}

// Rewrites a driver's compile log with file names, source lines and quotes.
} // namespace

std::string formatShaderLog(const std::string& log, const ExpandedShader& src) {
    // Mesa "0:7(12): error: ...", ANGLE/Adreno "ERROR: 0:7: ...", NVIDIA "0(7) : error ...".
    std::ostringstream os;
    std::istringstream in(log);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty())
            continue;
        int lineNo = -1;
        std::string column, text;
        if (!parseLine(line, lineNo, column, text))
            lineNo = -1;
        if (lineNo >= 1 && lineNo <= static_cast<int>(src.lines.size())) {
            const ShaderOrigin& o = src.lines[static_cast<std::size_t>(lineNo - 1)];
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

std::string_view shaderHeader() {
    return kHeader;
}

bool parseShaderLogLine(std::string_view line, int& lineNo, std::string& column,
                        std::string& text) {
    return parseLine(line, lineNo, column, text);
}

ShaderFile findShaderFile(const std::string& name, const std::filesystem::path& dir) {
    if (!dir.empty()) {
        const auto p = resolveInside(dir, name); // throws for a name leading out
        std::error_code ec;
        if (std::filesystem::exists(p, ec)) {
            try {
                return {readInputFile(p, limits().configBytes, "THIRDEYE_MAX_CONFIG_BYTES"), p};
            } catch (const Error& e) {
                throw Error("shader '" + name + "' in render.shaderdir '" + dir.string() +
                            "': " + e.what());
            }
        }
    }
    if (auto e = embeddedShader(name))
        return {std::string(*e), {}};
    throw Error("shader '" + name + "': not found" +
                (dir.empty() ? std::string() : " in render.shaderdir '" + dir.string() + "' or") +
                " among the embedded shaders (" + embeddedList() + ")");
}

ExpandedShader expandShader(const std::string& name, const std::string& text,
                            const std::filesystem::path& dir,
                            const std::vector<std::string>& defines) {
    ExpandedShader out;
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
    Expansion x{out, dir, {}, {name}};
    expandInto(x, name, text);
    return out;
}

} // namespace te
