// Fuzzes image decoding as the input sources, the calibrator and the model
// loaders do it (te::decodeImage: header checks and the pixel cap first).
#include "FileFuzzer.hpp"

#include <cstdint>
#include <opencv2/imgcodecs.hpp>
#include <span>
#include <thirdeye/core/ImageFile.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    cv::Mat out;
    (void)te::decodeImage(std::span<const unsigned char>(data, size), cv::IMREAD_COLOR, out);
    return 0;
}
