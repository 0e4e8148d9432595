// Fuzzes the shader preprocessor (te::expandShader, no GL): includes resolve
// in a folder holding "a.glsl" (itself fuzzed text) and must never leave it;
// a driver-style log made from the input is mapped back as well.
#include "FileFuzzer.hpp"

#include <string_view>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/render/ShaderSource.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const auto half = text.size() / 2;
    te::fuzz::writeInput("a.glsl", data + half, size - half);
    try {
        const auto e =
            te::expandShader("m.frag", text.substr(0, half), te::fuzz::folder(), {"X 1"});
        (void)te::formatShaderLog(text, e);
    } catch (const te::Error&) {
    }
    return 0;
}
