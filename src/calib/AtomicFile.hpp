// AtomicFile (private to calib): outputs are written to a temporary file in
// the destination's folder and renamed into place only when every file of a
// set is complete, so a failure never leaves a half-written camera file,
// sheet or board definition behind.
//
//   te::AtomicFiles out;
//   out.add("board.pdf", pdfBytes);
//   out.add("board.plf", plfText);
//   out.commit(); // all or (on a write error) none, te::Error naming the path
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace te {

class AtomicFiles {
public:
    /// Queues `bytes` for `path`; nothing touches the disk before commit().
    void add(std::filesystem::path path, std::string bytes);
    /// Writes every queued file to `<path>.tmp-<pid>`, then renames them all.
    /// On failure removes the temporaries and throws te::Error naming the path.
    void commit();
    const std::vector<std::pair<std::filesystem::path, std::string>>& files() const {
        return m_files;
    }

private:
    std::vector<std::pair<std::filesystem::path, std::string>> m_files;
};

/// Throws te::Error ("<what> '<path>': folder '<dir>' does not exist ...")
/// unless the folder that will hold `path` exists.
void requireOutputFolder(const std::filesystem::path& path, const std::string& what);

} // namespace te
