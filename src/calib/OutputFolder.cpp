#include "OutputFolder.hpp"

#include <system_error>
#include <thirdeye/core/Error.hpp>

namespace te {

void requireOutputFolder(const std::filesystem::path& path, const std::string& what) {
    namespace fs = std::filesystem;
    const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw Error(what + " '" + path.string() + "': folder '" + dir.string() +
                    "' does not exist; create it or choose another output path");
    if (fs::is_directory(path, ec))
        throw Error(what + " '" + path.string() + "' is a folder; give a file name");
}

} // namespace te
