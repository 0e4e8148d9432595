#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>
#include <thirdeye/core/AtomicFile.hpp>
#include <thirdeye/core/Error.hpp>

namespace te {

namespace {

[[noreturn]] void fail(const std::string& context, const std::filesystem::path& file,
                       const std::string& reason) {
    throw Error((context.empty() ? std::string() : context + ": ") + "cannot write '" +
                file.string() + "': " + reason);
}

void writeBytes(const PendingFile& f, std::string_view bytes, const std::string& context) {
    std::ofstream out(f.temp(), std::ios::binary | std::ios::trunc);
    if (out)
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (out)
        out.close();
    if (!out)
        fail(context, f.file(),
             std::string(std::strerror(errno != 0 ? errno : EIO)) +
                 "; check that the folder exists and is writable");
}

} // namespace

std::filesystem::path partialPath(const std::filesystem::path& file) {
    auto p = file;
    p.replace_filename(file.stem().string() + ".partial" + file.extension().string());
    return p;
}

PendingFile::PendingFile(std::filesystem::path file, std::string context)
    : m_file(std::move(file)), m_temp(partialPath(m_file)), m_context(std::move(context)) {}

PendingFile::PendingFile(PendingFile&& other) noexcept
    : m_file(std::move(other.m_file)), m_temp(std::move(other.m_temp)),
      m_context(std::move(other.m_context)), m_done(other.m_done) {
    other.m_done = true; // the moved-from object owns no temporary
}

PendingFile::~PendingFile() {
    if (!m_done)
        discard();
}

void PendingFile::discard() noexcept {
    std::error_code ec;
    std::filesystem::remove(m_temp, ec);
    m_done = true;
}

void PendingFile::commit() {
    if (m_done)
        return;
    std::error_code ec;
    std::filesystem::rename(m_temp, m_file, ec);
    if (ec) {
        discard();
        fail(m_context, m_file, ec.message());
    }
    m_done = true;
}

void writeFileAtomically(const std::filesystem::path& file, std::string_view bytes,
                         const std::string& context) {
    PendingFile f(file, context);
    writeBytes(f, bytes, context);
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
        writeBytes(pending.back(), bytes, context);
    }
    // Every temporary is complete: now rename them (a failure here removes
    // the rest; files already renamed are whole).
    for (auto& p : pending)
        p.commit();
}

} // namespace te
