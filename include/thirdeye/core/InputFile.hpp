// Reading files a user gives (configurations, calibration files, models,
// images) as hostile input: only regular files (not /dev/zero, a FIFO or a
// folder), never more than a stated number of bytes, every file a loader
// refers to resolved inside the referring file's folder.
//
// The caps (Limits) have defaults that no real ThirdEye input comes near. All
// but one are configuration keys, the `limits` group (declared with the input
// options, docs/configuration.md), set for the process by the program once it
// has read its configuration (setLimits) and named in every error:
//
//   limits.calibrationbytes     4 MiB   camera calibration files (YAML, JSON, XML)
//   limits.calibrationdepth     64      nesting of a calibration file
//   limits.modelbytes         512 MiB   a model file and each file it refers to
//   limits.modelvertices       50 M     vertices of one model, instances expanded
//   limits.modelinstances     100 k     glTF node instances (a node listed twice counts twice)
//   limits.imagepixels        100 M     pixels of one image (width x height)
//   limits.imagebytes         512 MiB   bytes of one image file
//   limits.shaderbytes         16 MiB   a shader file under render.shaderdir
//
// The cap on a configuration file itself applies before any configuration is
// read, so it cannot be a key of one: the environment variable
// THIRDEYE_MAX_CONFIG_BYTES (16 MiB) raises it.
//
//   std::string text = te::readInputFile("camera.yml", te::limits().calibrationBytes,
//                                        te::limitKeys::calibrationBytes);
//   auto tex = te::resolveInside("models/duck", "textures/duck.png");
//   // models/duck/textures/duck.png
//   te::resolveInside("models/duck", "../../etc/passwd");   // throws te::Error
//
// Errors are te::Error with the reason only ("is a character device, not a
// regular file", "is 7.0 GiB; the limit is 4 MiB (raise it with
// limits.calibrationbytes)"): callers put the key or file in front.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace te {

/// The caps on hostile input (the table above names the key that raises each).
struct Limits {
    std::uint64_t configBytes =
        16ull << 20; ///< bytes of a .plf file (THIRDEYE_MAX_CONFIG_BYTES, not a key)
    std::uint64_t calibrationBytes = 4ull << 20; ///< bytes of a calibration file
    int calibrationDepth = 64;                   ///< nesting of maps, lists or XML elements
    std::uint64_t modelBytes = 512ull << 20;     ///< bytes of a model file and of each it refers to
    std::uint64_t modelVertices = 50'000'000;    ///< vertices of one model, instances expanded
    std::uint64_t modelInstances = 100'000;      ///< glTF node instances
    std::uint64_t imagePixels = 100'000'000;     ///< width x height of one image
    std::uint64_t imageBytes = 512ull << 20;     ///< bytes of one image file
    std::uint64_t shaderBytes = 16ull << 20;     ///< bytes of a shader file
};

/// The keys that raise each cap, for messages (and the schema's declaration).
namespace limitKeys {
/// Limits::configBytes: an environment variable (read before any configuration).
inline constexpr const char* configBytes = "THIRDEYE_MAX_CONFIG_BYTES";
/// The key of Limits::calibrationBytes.
inline constexpr const char* calibrationBytes = "limits.calibrationbytes";
/// The key of Limits::calibrationDepth.
inline constexpr const char* calibrationDepth = "limits.calibrationdepth";
/// The key of Limits::modelBytes.
inline constexpr const char* modelBytes = "limits.modelbytes";
/// The key of Limits::modelVertices.
inline constexpr const char* modelVertices = "limits.modelvertices";
/// The key of Limits::modelInstances.
inline constexpr const char* modelInstances = "limits.modelinstances";
/// The key of Limits::imagePixels.
inline constexpr const char* imagePixels = "limits.imagepixels";
/// The key of Limits::imageBytes.
inline constexpr const char* imageBytes = "limits.imagebytes";
/// The key of Limits::shaderBytes.
inline constexpr const char* shaderBytes = "limits.shaderbytes";
} // namespace limitKeys

/// The caps in force: the last setLimits() (the defaults until then), with
/// configBytes from THIRDEYE_MAX_CONFIG_BYTES when that is set to a positive
/// number (an error otherwise).
Limits limits();

/// Sets the caps for the whole process (configBytes is ignored: it is the
/// environment's). Programs call it once their configuration is read, before
/// any loader runs; loaders on other threads see it from then on.
void setLimits(const Limits& caps);

/// "12 MiB", "3.5 GiB": for messages.
std::string byteText(std::uint64_t bytes);

/// Why `file` is not a regular file that can be opened (strerror's "No such
/// file or directory", "Is a directory"; "is a FIFO (named pipe), not a
/// regular file", ...), or empty when it is.
/// Symbolic links are followed.
std::string regularFileProblem(const std::filesystem::path& file);

/// The whole of `file`, refused (te::Error, reason only) when it is not a
/// regular file or holds more than `maxBytes` (`raiseWith`, the key or
/// variable that raises the cap, is named in the message). Reads at most maxBytes + 1 bytes, so
/// a file that grows while read is refused too.
std::string readInputFile(const std::filesystem::path& file, std::uint64_t maxBytes,
                          std::string_view raiseWith);

/// `%XX` sequences decoded (URI style); throws te::Error on a malformed one or
/// one that decodes to a NUL byte.
std::string percentDecode(std::string_view text);

/// The file that `reference` (as written in a file of `folder`) names, when it
/// lies inside `folder`: a relative path without '..' leading out, no
/// backslash or NUL, and no symbolic link inside `folder` leading out. With
/// `decode` the reference is percent-decoded first (glTF URIs; every check is
/// made after decoding). Otherwise throws te::Error whose message names the
/// reference and the rule, never whether the file it points at exists.
std::filesystem::path resolveInside(const std::filesystem::path& folder, std::string_view reference,
                                    bool decode = false);

} // namespace te
