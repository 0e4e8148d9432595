#include <bench/SystemInfo.hpp>
#include <fstream>
#include <string>
#include <thread>

#ifndef THIRDEYE_GIT_REVISION
#define THIRDEYE_GIT_REVISION "unknown"
#endif
#ifndef THIRDEYE_BUILD_TYPE
#define THIRDEYE_BUILD_TYPE "unknown"
#endif

namespace te::bench {

namespace {

// The value after "key:" on the first line of `file` starting with `key`.
std::string procField(const char* file, const std::string& key) {
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line)) {
        if (line.compare(0, key.size(), key) != 0)
            continue;
        const auto colon = line.find(':');
        if (colon == std::string::npos)
            continue;
        const auto begin = line.find_first_not_of(" \t", colon + 1);
        return begin == std::string::npos ? std::string() : line.substr(begin);
    }
    return {};
}

} // namespace

std::string cpuModel() {
    const std::string m = procField("/proc/cpuinfo", "model name");
    return m.empty() ? "unknown" : m;
}

int coreCount() {
    const unsigned n = std::thread::hardware_concurrency();
    return n > 0 ? static_cast<int>(n) : 1;
}

std::string buildType() {
    const std::string t = THIRDEYE_BUILD_TYPE;
    return t.empty() ? "unknown" : t;
}

std::string gitRevision() {
    const std::string r = THIRDEYE_GIT_REVISION;
    return r.empty() ? "unknown" : r;
}

std::string compiler() {
#if defined(__clang__)
    return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
    return std::string("gcc ") + __VERSION__;
#else
    return "unknown";
#endif
}

std::int64_t residentKiB() {
    const std::string v = procField("/proc/self/status", "VmRSS");
    try {
        return v.empty() ? 0 : std::stoll(v); // "123456 kB"
    } catch (const std::exception&) {
        return 0;
    }
}

} // namespace te::bench
