// Output files that appear whole or not at all. Each is written under a
// temporary name beside its destination (same folder, so the final rename is
// atomic on one file system) and renamed into place only when complete; a
// failure or an exception unwinding past it removes the temporary. So a failed
// run never leaves a half-written file, nor replaces a good one with a broken one.
//
//   te::writeFileAtomically("out.plf", text, "ui.savefile");   // one file
//
//   te::AtomicFiles set;                                      // several, all or none
//   set.add("board.pdf", pdf);
//   set.add("board.plf", plf);
//   set.commit("--output");
//
//   te::PendingFile f("video.mp4", "output.video");           // written by someone else
//   cv::VideoWriter w(f.temp().string(), ...); ...; w.release();
//   f.commit();
//
// Errors are te::Error "<context>: cannot write '<file>': <reason>" (no
// prefix when `context` is empty).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace te {

/// The temporary name for `file`: "<stem>.partial<ext>" in its folder. The
/// extension is kept so writers that choose the format from it (cv::imwrite,
/// cv::VideoWriter) still do.
std::filesystem::path partialPath(const std::filesystem::path& file);

/// A destination and its temporary; the temporary is removed on destruction
/// unless commit() renamed it into place.
class PendingFile {
public:
    PendingFile(std::filesystem::path file, std::string context);
    ~PendingFile();
    PendingFile(PendingFile&& other) noexcept;
    PendingFile& operator=(PendingFile&&) = delete;
    PendingFile(const PendingFile&) = delete;
    PendingFile& operator=(const PendingFile&) = delete;

    const std::filesystem::path& file() const { return m_file; }
    const std::filesystem::path& temp() const { return m_temp; }
    /// Renames the temporary over the destination. Throws te::Error.
    void commit();
    /// Removes the temporary now (the destination is left as it was).
    void discard() noexcept;
    bool committed() const { return m_done; }

private:
    std::filesystem::path m_file, m_temp;
    std::string m_context;
    bool m_done = false;
};

/// Writes `bytes` to `file` through its temporary. Throws te::Error.
void writeFileAtomically(const std::filesystem::path& file, std::string_view bytes,
                         const std::string& context = {});

/// A set of files committed together: every file is written to its
/// temporary first, and only when all succeeded are they renamed.
class AtomicFiles {
public:
    /// Queues `bytes` for `path`; nothing touches the disk before commit().
    void add(std::filesystem::path path, std::string bytes);
    /// All or (on a write error, te::Error) none.
    void commit(const std::string& context = {});
    const std::vector<std::pair<std::filesystem::path, std::string>>& files() const {
        return m_files;
    }

private:
    std::vector<std::pair<std::filesystem::path, std::string>> m_files;
};

} // namespace te
