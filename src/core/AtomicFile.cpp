#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <system_error>
#include <thirdeye/core/AtomicFile.hpp>
#include <thirdeye/core/Error.hpp>
#include <unistd.h>

namespace te {

namespace {

[[noreturn]] void fail(const std::string& context, const std::filesystem::path& file,
                       const std::string& reason) {
    throw Error((context.empty() ? std::string() : context + ": ") + "cannot write '" +
                file.string() + "': " + reason);
}

std::string errnoText(int e) {
    return std::strerror(e != 0 ? e : EIO);
}

// Every byte written, then fsync and close checked: a full disk shows up
// here (write, or the flush at fsync/close), not as a short file later.
void writeAll(const std::filesystem::path& path, std::string_view bytes, bool truncate,
              const std::string& context, const std::filesystem::path& shown) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | (truncate ? O_TRUNC : 0));
    if (fd < 0)
        fail(context, shown, errnoText(errno) + "; check that the folder exists and is writable");
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0) {
            const int e = n < 0 ? errno : ENOSPC;
            ::close(fd);
            fail(context, shown, errnoText(e));
        }
        done += static_cast<std::size_t>(n);
    }
    struct stat st {};
    const bool regular = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
    if (regular && ::fsync(fd) != 0) {
        const int e = errno;
        ::close(fd);
        fail(context, shown, errnoText(e));
    }
    if (::close(fd) != 0)
        fail(context, shown, errnoText(errno));
}

// The pid in "<stem>.partial-<pid>-XXXXXX<ext>" when `name` is a temporary of
// `file`, else 0; older builds' "<stem>.partial<ext>" gives -1.
long partialOwner(const std::filesystem::path& file, const std::string& name) {
    const std::string stem = file.stem().string(), ext = file.extension().string();
    if (name == stem + ".partial" + ext)
        return -1;
    const std::string head = stem + ".partial-";
    if (name.size() < head.size() + ext.size() + 8 || name.compare(0, head.size(), head) != 0 ||
        name.compare(name.size() - ext.size(), ext.size(), ext) != 0)
        return 0;
    const std::string mid = name.substr(head.size(), name.size() - head.size() - ext.size());
    const auto dash = mid.find('-');
    if (dash == std::string::npos || dash == 0 || mid.size() - dash - 1 != 6)
        return 0;
    long pid = 0;
    for (std::size_t i = 0; i < dash; ++i) {
        if (mid[i] < '0' || mid[i] > '9' || pid > 100'000'000)
            return 0;
        pid = pid * 10 + (mid[i] - '0');
    }
    return pid;
}

} // namespace

std::filesystem::path partialPath(const std::filesystem::path& file) {
    auto p = file;
    p.replace_filename(file.stem().string() + ".partial" + file.extension().string());
    return p;
}

std::size_t removeStalePartials(const std::filesystem::path& file) {
    const auto dir = file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
    std::error_code ec;
    std::size_t removed = 0;
    for (auto it = std::filesystem::directory_iterator(dir, ec);
         !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
        const long pid = partialOwner(file, it->path().filename().string());
        if (pid == 0 || pid == static_cast<long>(::getpid()))
            continue;
        // A live writer's temporary is left alone; a dead one's is stale.
        if (pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH))
            continue;
        std::error_code rm;
        if (it->is_regular_file(rm) && std::filesystem::remove(it->path(), rm))
            ++removed;
    }
    return removed;
}

PendingFile::PendingFile(std::filesystem::path file, std::string context)
    : m_file(std::move(file)), m_context(std::move(context)) {}

PendingFile::PendingFile(PendingFile&& other) noexcept
    : m_file(std::move(other.m_file)), m_target(std::move(other.m_target)),
      m_temp(std::move(other.m_temp)), m_context(std::move(other.m_context)),
      m_direct(other.m_direct), m_done(other.m_done) {
    other.m_done = true; // the moved-from object owns no temporary
    other.m_temp.clear();
}

PendingFile::~PendingFile() {
    if (!m_done)
        discard();
}

const std::filesystem::path& PendingFile::temp() {
    if (!m_temp.empty() || m_done)
        return m_temp;
    // Where the bytes go: a symbolic link is written through (its target is
    // replaced, the link stays); a FIFO or character device (/dev/stdout,
    // /dev/null) is written directly, without a temporary.
    std::error_code ec;
    m_target = m_file;
    if (std::filesystem::is_symlink(m_file, ec)) {
        struct stat target {};
        if (::stat(m_file.c_str(), &target) == 0) {
            const auto real = std::filesystem::weakly_canonical(m_file, ec);
            if (!ec)
                m_target = real;
        } else {
            // A link to a file not made yet: followed link by link, so that
            // it is written through too (weakly_canonical stops at it).
            for (int hops = 0; hops < 40 && std::filesystem::is_symlink(m_target, ec); ++hops) {
                const auto next = std::filesystem::read_symlink(m_target, ec);
                if (ec)
                    break;
                m_target = next.is_absolute() ? next : m_target.parent_path() / next;
            }
        }
    }
    struct stat st {};
    if (::stat(m_target.c_str(), &st) == 0) {
        if (S_ISDIR(st.st_mode))
            fail(m_context, m_file, "it is a directory");
        if (S_ISBLK(st.st_mode) || S_ISSOCK(st.st_mode))
            fail(m_context, m_file, "it is a block device or socket; ThirdEye refuses to write it");
        if (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode)) {
            m_direct = true;
            m_temp = m_target;
            return m_temp;
        }
    }
    removeStalePartials(m_target);
    // Unique in the target's folder (mkstemps): two runs writing the same
    // output never share a temporary.
    const std::string name = m_target.stem().string() + ".partial-" + std::to_string(::getpid()) +
                             "-XXXXXX" + m_target.extension().string();
    std::string path = (m_target.parent_path() / name).string();
    const int fd = ::mkstemps(path.data(), static_cast<int>(m_target.extension().string().size()));
    if (fd < 0)
        fail(m_context, m_file,
             errnoText(errno) + "; check that the folder exists and is writable");
    // mkstemps makes it 0600; a finished file gets the usual 0666 & ~umask.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
    ::close(fd);
    m_temp = path;
    return m_temp;
}

void PendingFile::discard() noexcept {
    if (!m_direct && !m_temp.empty()) {
        std::error_code ec;
        std::filesystem::remove(m_temp, ec);
    }
    m_done = true;
}

void PendingFile::commit() {
    if (m_done)
        return;
    if (m_temp.empty())
        temp(); // nothing was written: an empty file
    if (m_direct) {
        m_done = true;
        return;
    }
    std::error_code ec;
    std::filesystem::rename(m_temp, m_target, ec);
    if (ec) {
        discard();
        fail(m_context, m_file, ec.message());
    }
    m_done = true;
}

void PendingFile::sync() {
    const auto& t = temp();
    if (m_direct)
        return;
    const int fd = ::open(t.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        fail(m_context, m_file, errnoText(errno));
    const int rc = ::fsync(fd);
    const int e = errno;
    struct statvfs vfs {};
    const bool full = ::fstatvfs(fd, &vfs) == 0 && vfs.f_bavail == 0;
    // The other way the kernel refuses a write: the file reached the
    // process's size limit (RLIMIT_FSIZE, `ulimit -f`), and write() failed
    // with EFBIG (SIGXFSZ ignored), which such a writer did not report.
    struct stat st {};
    rlimit fsize{};
    const bool tooLarge = ::fstat(fd, &st) == 0 && ::getrlimit(RLIMIT_FSIZE, &fsize) == 0 &&
                          fsize.rlim_cur != RLIM_INFINITY &&
                          static_cast<rlim_t>(st.st_size) >= fsize.rlim_cur;
    ::close(fd);
    if (rc != 0)
        fail(m_context, m_file, errnoText(e));
    if (full) // writers that do not report errors (FFmpeg through OpenCV) stopped here
        fail(m_context, m_file, errnoText(ENOSPC));
    if (tooLarge)
        fail(m_context, m_file, errnoText(EFBIG));
}

void PendingFile::write(std::string_view bytes) {
    const auto& t = temp();
    writeAll(t, bytes, !m_direct, m_context, m_file);
}

void writeFileAtomically(const std::filesystem::path& file, std::string_view bytes,
                         const std::string& context) {
    PendingFile f(file, context);
    f.write(bytes);
    f.commit();
}

void AtomicFiles::add(std::filesystem::path path, std::string bytes) {
    m_files.emplace_back(std::move(path), std::move(bytes));
}

void AtomicFiles::commit(const std::string& context) {
    std::vector<PendingFile> pending;
    pending.reserve(m_files.size());
    for (const auto& [path, bytes] : m_files) {
        pending.emplace_back(path, context);
        pending.back().write(bytes);
    }
    // Every temporary is complete: now rename them (a failure here removes
    // the rest; files already renamed are whole).
    for (auto& p : pending)
        p.commit();
}

} // namespace te
