// Fuzzes the glTF loader (.gltf JSON and .glb): any bytes load or throw
// te::Error — no crash, no overflow, no unbounded memory or time (the caps of
// te::limits() apply; run-fuzzers' -rss_limit_mb makes a bomb a finding).
#include "FileFuzzer.hpp"

#include <thirdeye/core/Error.hpp>
#include <thirdeye/render/ModelData.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // The first byte picks the container so one corpus covers both.
    const bool binary = size > 0 && (data[0] & 1);
    const auto file = te::fuzz::writeInput(binary ? "m.glb" : "m.gltf", data, size);
    try {
        (void)te::ModelData::loadGltf(file);
    } catch (const te::Error&) {
    }
    return 0;
}
