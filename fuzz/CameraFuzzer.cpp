// Fuzzes the one reader of camera calibration files (te::CameraModel, YAML,
// JSON or XML through OpenCV's FileStorage, after the size and depth bounds).
#include "FileFuzzer.hpp"

#include <thirdeye/core/CameraModel.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const char* names[] = {"c.yml", "c.json", "c.xml"};
    const auto file = te::fuzz::writeInput(names[size % 3], data, size);
    try {
        (void)te::CameraModel::fromFile(file);
    } catch (const te::Error&) {
    }
    return 0;
}
