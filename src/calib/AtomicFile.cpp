#include "AtomicFile.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>
#include <thirdeye/core/Error.hpp>
#include <unistd.h>

namespace te {

void AtomicFiles::add(std::filesystem::path path, std::string bytes) {
    m_files.emplace_back(std::move(path), std::move(bytes));
}

void AtomicFiles::commit() {
    namespace fs = std::filesystem;
    std::vector<fs::path> temps;
    auto cleanup = [&temps] {
        std::error_code ec;
        for (const auto& t : temps)
            fs::remove(t, ec);
    };
    for (const auto& [path, bytes] : m_files) {
        fs::path tmp = path;
        tmp += ".tmp-" + std::to_string(::getpid());
        temps.push_back(tmp);
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        if (f)
            f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        if (f)
            f.flush();
        if (!f) {
            const std::string reason = std::strerror(errno);
            cleanup();
            throw Error("cannot write '" + path.string() + "': " + reason +
                        "; check that the folder exists and is writable");
        }
    }
    for (std::size_t i = 0; i < m_files.size(); ++i) {
        std::error_code ec;
        fs::rename(temps[i], m_files[i].first, ec);
        if (ec) {
            cleanup();
            throw Error("cannot write '" + m_files[i].first.string() + "': " + ec.message());
        }
    }
}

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
