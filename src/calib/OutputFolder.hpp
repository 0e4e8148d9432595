// Checks made before a calibration or sheet job does any work, so that a bad
// output path fails at once; the files themselves are written through
// te::AtomicFiles (thirdeye/core/AtomicFile.hpp).
#pragma once

#include <filesystem>
#include <string>

namespace te {

/// Throws te::Error ("<what> '<path>': folder '<dir>' does not exist ...")
/// unless the folder that will hold `path` exists.
void requireOutputFolder(const std::filesystem::path& path, const std::string& what);

} // namespace te
