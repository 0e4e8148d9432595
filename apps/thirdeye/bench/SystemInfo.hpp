// What a benchmark result was measured on: CPU, cores, build, revision,
// resident memory. Linux: read from /proc; "unknown" where it cannot be.
#pragma once

#include <cstdint>
#include <string>

namespace te::bench {

/// /proc/cpuinfo's "model name" (or "unknown").
std::string cpuModel();
/// std::thread::hardware_concurrency() (at least 1).
int coreCount();
/// CMAKE_BUILD_TYPE of this build.
std::string buildType();
/// `git describe --always --dirty` when CMake configured the build, or "unknown".
std::string gitRevision();
/// Compiler name and version.
std::string compiler();
/// VmRSS from /proc/self/status, KiB (0 when it cannot be read).
std::int64_t residentKiB();

} // namespace te::bench
