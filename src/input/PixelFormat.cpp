#include <algorithm>
#include <array>
#include <cctype>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/input/Frame.hpp>

namespace te {
namespace {

constexpr std::array<std::pair<PixelFormat, const char*>, 9> kNames = {{
    {PixelFormat::BGR, "bgr"},
    {PixelFormat::RGB, "rgb"},
    {PixelFormat::BGRA, "bgra"},
    {PixelFormat::RGBA, "rgba"},
    {PixelFormat::GRAY, "gray"},
    {PixelFormat::NV21, "nv21"},
    {PixelFormat::NV12, "nv12"},
    {PixelFormat::I420, "i420"},
    {PixelFormat::YUYV, "yuyv"},
}};

} // namespace

const char* toString(PixelFormat format) {
    for (const auto& [f, name] : kNames)
        if (f == format)
            return name;
    return "?";
}

PixelFormat pixelFormatFromString(const std::string& name) {
    std::string key = name;
    std::transform(key.begin(), key.end(), key.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    for (const auto& [f, n] : kNames)
        if (key == n)
            return f;
    std::string list;
    for (const auto& [f, n] : kNames)
        list += (list.empty() ? "" : ", ") + std::string(n);
    throw Error("unknown pixel format '" + name + "'; valid formats: " + list);
}

bool isYuv(PixelFormat format) {
    return format == PixelFormat::NV21 || format == PixelFormat::NV12 ||
           format == PixelFormat::I420 || format == PixelFormat::YUYV;
}

int storageType(PixelFormat format) {
    switch (format) {
    case PixelFormat::BGR:
    case PixelFormat::RGB:
        return CV_8UC3;
    case PixelFormat::BGRA:
    case PixelFormat::RGBA:
        return CV_8UC4;
    case PixelFormat::YUYV:
        return CV_8UC2;
    case PixelFormat::GRAY:
    case PixelFormat::NV21:
    case PixelFormat::NV12:
    case PixelFormat::I420:
        return CV_8UC1;
    }
    return CV_8UC1;
}

cv::Size storageSize(PixelFormat format, cv::Size size) {
    const std::string what = std::string(toString(format)) + " image of " +
                             std::to_string(size.width) + "x" + std::to_string(size.height);
    if (size.width <= 0 || size.height <= 0)
        throw Error(what + ": the size must be positive");
    switch (format) {
    case PixelFormat::NV21:
    case PixelFormat::NV12:
    case PixelFormat::I420:
        // 4:2:0 chroma covers 2x2 blocks; the one-Mat layout of OpenCV and
        // Android needs whole blocks.
        if (size.width % 2 || size.height % 2)
            throw Error(what + ": 4:2:0 formats need an even width and height");
        return {size.width, size.height * 3 / 2};
    case PixelFormat::YUYV:
        if (size.width % 2)
            throw Error(what + ": yuyv needs an even width");
        return size;
    default:
        return size;
    }
}

} // namespace te
