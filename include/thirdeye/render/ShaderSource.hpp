// ShaderSource: the GLSL preprocessing ThirdEye does before a driver sees a
// shader, with no GL involved (so it is unit-tested without a context):
// finding a shader file (render.shaderdir first, then the embedded copies),
// expanding `#include "name"` (each file once; a file that includes itself,
// directly or through others, is an error naming the cycle), refusing a
// #version line (the target's is added: ShaderSource::header()), and mapping
// a driver's compile log back to file names and lines.
//
// Files are hostile input: an include or shader name must resolve inside the
// shader folder (te::resolveInside: no absolute paths, no '..' out), and each
// file is a regular file of at most te::limits().shaderBytes (limits.shaderbytes).
//
//   te::ExpandedShader e = te::expandShader("model.frag", text, "shaders", {"USE_TEXTURE"});
//   glShaderSource(s, 1, &e.text ...);
//   std::string nice = te::formatShaderLog(driverLog, e);   // "model.frag:7:12: error: ..."
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace te {

/// Where one line of an expanded shader came from.
struct ShaderOrigin {
    std::string file; ///< shader file name (embedded or in the directory)
    int line = 0;     ///< 1-based line in `file`
};

/// A shader source with its includes expanded, and where each line came from
/// (so compile errors can name file and line).
struct ExpandedShader {
    std::string text;                        ///< what goes to the driver
    std::vector<ShaderOrigin> lines;         ///< origin of each line of `text`
    std::vector<std::string> sourceLines;    ///< the text of each line, for quoting
    std::vector<std::filesystem::path> read; ///< files read from the directory (for hot reload)
};

/// One shader source file's text and where it was found.
struct ShaderFile {
    std::string text;           ///< the source
    std::filesystem::path path; ///< empty for an embedded source
};

/// The version header for this build's target ("#version 330 core\n" on the
/// desktop; "#version 300 es" with precisions and TE_GLES for WebGL2).
std::string_view shaderHeader();

/// `name` from `directory` (resolved inside it) when it is a file there,
/// else the embedded copy; throws te::Error when neither exists or the name
/// leads out of the directory.
ShaderFile findShaderFile(const std::string& name, const std::filesystem::path& directory);

/// Header, one "#define" per entry of `defines`, then `text` with its
/// includes expanded. Throws te::Error "<file>:<line>: ..." for a #version
/// line, a missing or refused include, or an include cycle.
ExpandedShader expandShader(const std::string& name, const std::string& text,
                            const std::filesystem::path& directory,
                            const std::vector<std::string>& defines = {});

/// One driver log line -> source line, column (may be empty) and message:
/// Mesa "0:7(12): error: ...", ANGLE/Adreno "ERROR: 0:7: ...", NVIDIA "0(7) : error ...".
bool parseShaderLogLine(std::string_view line, int& lineNo, std::string& column, std::string& text);

/// A driver's compile log rewritten with file names, source lines and quotes.
std::string formatShaderLog(const std::string& log, const ExpandedShader& source);

} // namespace te
