// Fuzzes image decoding as the input sources, the calibrator and the model
// loaders do it (te::decodeImage: header checks and the pixel cap first).
#include "FileFuzzer.hpp"

#include <cstdint>
#include <opencv2/imgcodecs.hpp>
#include <span>
#include <thirdeye/core/ImageFile.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // Odd sizes as textures are read (IMREAD_UNCHANGED: 16-bit, alpha), even
    // ones as frames (IMREAD_COLOR).
    const int flags = size % 2 ? cv::IMREAD_UNCHANGED : cv::IMREAD_COLOR;
    cv::Mat out;
    (void)te::decodeImage(std::span<const unsigned char>(data, size), flags, out);
    return 0;
}
