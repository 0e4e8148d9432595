#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <sys/stat.h>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/InputFile.hpp>

namespace te {

namespace {

std::uint64_t fromEnv(const char* name, std::uint64_t fallback) {
    const char* v = std::getenv(name);
    if (!v || !*v)
        return fallback;
    char* end = nullptr;
    errno = 0;
    const unsigned long long n = std::strtoull(v, &end, 10);
    if (errno != 0 || *end != '\0' || n == 0 || v[0] == '-')
        throw Error(std::string(name) + ": '" + v + "' is not a positive whole number");
    return n;
}

// Whether `inner` lies in `outer` (both absolute and normal), component-wise.
bool within(const std::filesystem::path& outer, const std::filesystem::path& inner) {
    auto o = outer.begin(), i = inner.begin();
    for (; o != outer.end(); ++o, ++i) {
        if (o->empty()) // a trailing separator
            continue;
        if (i == inner.end() || *o != *i)
            return false;
    }
    return true;
}

// Set once per run, read by loaders on any thread.
std::mutex g_limitsMutex;
Limits g_limits;

} // namespace

Limits limits() {
    Limits l;
    {
        std::lock_guard lock(g_limitsMutex);
        l = g_limits;
    }
    l.configBytes = fromEnv(limitKeys::configBytes, Limits{}.configBytes);
    return l;
}

void setLimits(const Limits& caps) {
    std::lock_guard lock(g_limitsMutex);
    g_limits = caps;
}

std::string byteText(std::uint64_t bytes) {
    const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB"};
    double v = static_cast<double>(bytes);
    int u = 0;
    while (v >= 1024 && u < 4) {
        v /= 1024;
        ++u;
    }
    char buf[48];
    if (u == 0)
        std::snprintf(buf, sizeof buf, "%llu bytes", static_cast<unsigned long long>(bytes));
    else if (v == static_cast<double>(static_cast<std::uint64_t>(v)))
        std::snprintf(buf, sizeof buf, "%.0f %s", v, units[u]);
    else
        std::snprintf(buf, sizeof buf, "%.1f %s", v, units[u]);
    return buf;
}

std::string regularFileProblem(const std::filesystem::path& file) {
    struct stat st {};
    if (::stat(file.c_str(), &st) != 0)
        return std::strerror(errno);
    if (S_ISREG(st.st_mode))
        return {};
    if (S_ISDIR(st.st_mode))
        return std::strerror(EISDIR);
    if (S_ISCHR(st.st_mode))
        return "is a character device, not a regular file";
    if (S_ISBLK(st.st_mode))
        return "is a block device, not a regular file";
    if (S_ISFIFO(st.st_mode))
        return "is a FIFO (named pipe), not a regular file";
    if (S_ISSOCK(st.st_mode))
        return "is a socket, not a regular file";
    return "is not a regular file";
}

std::string readInputFile(const std::filesystem::path& file, std::uint64_t maxBytes,
                          std::string_view raiseWith) {
    if (std::string p = regularFileProblem(file); !p.empty())
        throw Error(p);
    std::FILE* f = std::fopen(file.c_str(), "rb");
    if (!f)
        throw Error(std::strerror(errno));
    const auto tooBig = [&](std::uint64_t size) {
        return Error("is " + (size > maxBytes + 1 ? byteText(size) : "over " + byteText(maxBytes)) +
                     "; the limit is " + byteText(maxBytes) + " (raise it with " +
                     std::string(raiseWith) + ")");
    };
    struct stat st {};
    if (::fstat(fileno(f), &st) == 0 && static_cast<std::uint64_t>(st.st_size) > maxBytes) {
        std::fclose(f);
        throw tooBig(static_cast<std::uint64_t>(st.st_size));
    }
    std::string text;
    char buf[65536];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) {
        text.append(buf, n);
        if (text.size() > maxBytes) {
            std::fclose(f);
            throw tooBig(text.size());
        }
    }
    const bool failed = std::ferror(f);
    const int err = errno;
    std::fclose(f);
    if (failed)
        throw Error(std::string("reading it failed: ") + std::strerror(err));
    return text;
}

std::string percentDecode(std::string_view s) {
    std::string out;
    out.reserve(s.size());
    const auto hex = [](char c) -> int {
        if (c >= '0' && c <= '9')
            return c - '0';
        if (c >= 'a' && c <= 'f')
            return c - 'a' + 10;
        if (c >= 'A' && c <= 'F')
            return c - 'A' + 10;
        return -1;
    };
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] != '%') {
            out += s[i];
            continue;
        }
        const int hi = i + 2 < s.size() ? hex(s[i + 1]) : -1;
        const int lo = hi >= 0 ? hex(s[i + 2]) : -1;
        if (lo < 0)
            throw Error("malformed percent escape at character " + std::to_string(i + 1));
        if (hi == 0 && lo == 0)
            throw Error("a percent escape decodes to a NUL byte");
        out += static_cast<char>(hi * 16 + lo);
        i += 2;
    }
    return out;
}

std::filesystem::path resolveInside(const std::filesystem::path& folder, std::string_view reference,
                                    bool decode) {
    const std::string shown(reference);
    const auto refuse = [&](const std::string& rule) {
        return Error("'" + shown + "' is refused: " + rule +
                     "; a referenced file must be a relative path inside the referring "
                     "file's folder");
    };
    std::string ref;
    if (decode) {
        try {
            ref = percentDecode(reference);
        } catch (const Error& e) {
            throw refuse(e.what());
        }
    } else {
        ref = std::string(reference);
    }
    if (ref.empty())
        throw refuse("the reference is empty");
    if (ref.find('\0') != std::string::npos)
        throw refuse("it holds a NUL byte");
    if (ref.find('\\') != std::string::npos)
        throw refuse("it holds a backslash");
    const std::filesystem::path p(ref);
    if (p.is_absolute() || p.has_root_name() || p.has_root_directory())
        throw refuse("absolute paths are not allowed");
    int depth = 0;
    for (const auto& part : p) {
        if (part == "..")
            --depth;
        else if (!part.empty() && part != ".")
            ++depth;
        if (depth < 0)
            throw refuse("'..' leads out of the folder");
    }
    const std::filesystem::path base = folder.empty() ? std::filesystem::path(".") : folder;
    const std::filesystem::path joined = (base / p).lexically_normal();
    // A symbolic link inside the folder must not lead out of it either.
    std::error_code ec1, ec2;
    const auto realBase = std::filesystem::weakly_canonical(std::filesystem::absolute(base), ec1);
    const auto realFile = std::filesystem::weakly_canonical(std::filesystem::absolute(joined), ec2);
    if (ec1 || ec2 || !within(realBase, realFile))
        throw refuse("a symbolic link leads out of the folder");
    return joined;
}

} // namespace te
