// Shared by the loader fuzzers: the input is written to a file in a private
// folder (with a sibling that a confined loader must never read), and the
// loader may only throw te::Error.
//
// The loaders' caps (te::limits()) are lowered so that whatever a loader
// accepts fits well inside run-fuzzers' -rss_limit_mb=2048 under ASan: an
// input that still runs out of memory (or time) found a missing bound, not a
// large but legal model (te::setLimits, as a program does with its
// configuration's limits.* keys).
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thirdeye/core/InputFile.hpp>
#include <unistd.h>

namespace te::fuzz {

inline void lowerCaps() {
    Limits caps = limits();
    caps.modelVertices = 1'000'000; // ~100 MiB of mesh at most
    caps.modelInstances = 10'000;
    caps.imagePixels = 4'000'000; // 16 MiB as RGBA
    setLimits(caps);
}

inline std::filesystem::path folder() {
    static const std::filesystem::path dir = [] {
        auto d = std::filesystem::temp_directory_path() /
                 ("te-fuzz-" + std::to_string(::getpid())) / "in";
        std::filesystem::create_directories(d);
        std::atexit([] {
            std::error_code ec;
            std::filesystem::remove_all(std::filesystem::temp_directory_path() /
                                            ("te-fuzz-" + std::to_string(::getpid())),
                                        ec);
        });
        // Targets a hostile reference might name: "../outside.bin" must never be read.
        std::ofstream(d.parent_path() / "outside.bin") << "OUTSIDE";
        return d;
    }();
    return dir;
}

inline std::filesystem::path writeInput(const std::string& name, const std::uint8_t* data,
                                        std::size_t size) {
    const auto p = folder() / name;
    std::ofstream(p, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return p;
}

} // namespace te::fuzz

// libFuzzer calls this once before the first input.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
    te::fuzz::lowerCaps();
    return 0;
}
