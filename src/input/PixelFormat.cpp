#include <thirdeye/core/Error.hpp>
#include <thirdeye/input/Frame.hpp>

namespace te {
bool isYuv(PixelFormat format) {
    return format == PixelFormat::NV21 || format == PixelFormat::NV12 ||
           format == PixelFormat::I420 || format == PixelFormat::YUYV;
}

bool isPlanarYuv(PixelFormat format) {
    return isYuv(format) && format != PixelFormat::YUYV;
}

cv::Size imageSizeOfStorage(PixelFormat format, cv::Size storage) {
    if (isPlanarYuv(format))
        return {storage.width, storage.height * 2 / 3};
    return storage;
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
