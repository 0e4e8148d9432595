// Shared by the loader fuzzers whose loaders read from a path: the input is
// written to a file in a private folder (with a sibling that a confined
// loader must never read), and the loader may only throw te::Error.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace te::fuzz {

inline std::filesystem::path folder() {
    static const std::filesystem::path dir = [] {
        auto d = std::filesystem::temp_directory_path() /
                 ("te-fuzz-" + std::to_string(::getpid())) / "in";
        std::filesystem::create_directories(d);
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
