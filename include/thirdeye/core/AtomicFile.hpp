// Output files that appear whole or not at all. Each is written under a
// unique temporary name beside its destination, "<stem>.partial-<pid>-XXXXXX<ext>"
// (mkstemps in the same folder, so the final rename is atomic on one file
// system and two runs never share one), and renamed into place only when
// complete; a failure or an exception unwinding past it removes the
// temporary. So a failed run never leaves a half-written file, nor replaces a
// good one with a broken one. Every write, the fsync and the close are
// checked (a full disk is an error with the system's reason). Temporaries
// left by a killed run (SIGKILL, power loss) are recognisable by that name
// and removed when the same output is next written, unless their process is
// still alive.
//
// Destinations that are not regular files: a symbolic link is written
// through (its target is replaced atomically, the link stays); a FIFO or a
// character device (/dev/stdout, /dev/null) is written directly, without a
// temporary (there is nothing to replace); a directory, block device or
// socket is refused.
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

/// The recognisable base of `file`'s temporaries: "<stem>.partial<ext>" in its
/// folder; each temporary inserts "-<pid>-XXXXXX" before the extension, which
/// is kept so writers that choose the format from it (cv::imwrite,
/// cv::VideoWriter) still do.
std::filesystem::path partialPath(const std::filesystem::path& file);

/// Removes temporaries of `file` whose process is gone (and older builds'
/// "<stem>.partial<ext>"); returns how many.
std::size_t removeStalePartials(const std::filesystem::path& file);

/// A destination and its temporary; the temporary is removed on destruction
/// unless commit() renamed it into place.
class PendingFile {
public:
    /// Plans to write `file`; `context` (an option name, "--output") starts
    /// the error messages. Nothing touches the disk yet.
    PendingFile(std::filesystem::path file, std::string context);
    ~PendingFile();
    /// Takes over `other`'s temporary (`other` then removes nothing).
    PendingFile(PendingFile&& other) noexcept;
    PendingFile& operator=(PendingFile&&) = delete;
    PendingFile(const PendingFile&) = delete;
    PendingFile& operator=(const PendingFile&) = delete;

    /// The destination, as given.
    const std::filesystem::path& file() const { return m_file; }
    /// The path to write: the unique temporary, created on the first call
    /// (so the destination's folder may be made after construction), or the
    /// destination itself for a FIFO or device. Throws te::Error.
    const std::filesystem::path& temp();
    /// Writes `bytes` to temp() (truncating it), checked. Throws te::Error.
    void write(std::string_view bytes);
    /// Flushes what another writer (cv::VideoWriter) put in temp() to the
    /// disk and checks it arrived: fsync's error, or ENOSPC when the file
    /// system is full. Throws te::Error.
    void sync();
    /// Renames the temporary over the destination. Throws te::Error.
    void commit();
    /// True when the destination is a FIFO or device written in place.
    bool direct() const { return m_direct; }
    /// Removes the temporary now (the destination is left as it was).
    void discard() noexcept;
    /// commit() succeeded.
    bool committed() const { return m_done; }

private:
    std::filesystem::path m_file, m_target, m_temp; ///< m_target: m_file with a symlink followed
    std::string m_context;
    bool m_direct = false; ///< a FIFO or device: written in place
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
    /// The files queued so far, with their contents.
    const std::vector<std::pair<std::filesystem::path, std::string>>& files() const {
        return m_files;
    }

private:
    std::vector<std::pair<std::filesystem::path, std::string>> m_files;
};

} // namespace te
