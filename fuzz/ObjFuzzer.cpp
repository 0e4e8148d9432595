// Fuzzes the OBJ loader with its MTL: the input is split at the first line
// "#--mtl--" into the .obj text and the m.mtl it may name (mtllib m.mtl).
#include "FileFuzzer.hpp"

#include <string_view>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/render/ModelData.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view all(reinterpret_cast<const char*>(data), size);
    const auto cut = all.find("#--mtl--");
    const std::string_view obj = all.substr(0, cut);
    const std::string_view mtl =
        cut == std::string_view::npos ? std::string_view() : all.substr(cut + 8);
    te::fuzz::writeInput("m.mtl", reinterpret_cast<const std::uint8_t*>(mtl.data()), mtl.size());
    const auto file = te::fuzz::writeInput(
        "m.obj", reinterpret_cast<const std::uint8_t*>(obj.data()), obj.size());
    try {
        (void)te::ModelData::loadObj(file);
    } catch (const te::Error&) {
    }
    return 0;
}
