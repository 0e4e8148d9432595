#include "ThreadPool.hpp"

#include <algorithm>
#include <thirdeye/input/ParallelConverter.hpp>
#include <thirdeye/input/PixelConversion.hpp>
#include <thread>

namespace te {

ParallelConverter::ParallelConverter(int threads)
    : m_threads(threads > 0 ? threads
                            : std::max(1, static_cast<int>(std::thread::hardware_concurrency()))),
      m_pool(std::make_unique<detail::ThreadPool>(m_threads - 1)) {}

ParallelConverter::~ParallelConverter() = default;

void ParallelConverter::convert(const Frame& src, PixelFormat to, Frame& dst) {
    checkFrame(src);
    if (isYuv(to) || m_threads == 1 || &src == &dst ||
        (dst.pixels.data && dst.pixels.data == src.pixels.data)) {
        convertFrame(src, to, dst);
        return;
    }
    cv::Mat pixels = std::move(dst.pixels);
    dst = src;
    dst.pixels = std::move(pixels);
    dst.format = to;
    dst.pixels.create(storageSize(to, src.size), storageType(to));

    // Bands of whole row pairs (4:2:0 chroma rows are shared by two rows).
    const int pairs = (src.size.height + 1) / 2;
    const int bands = std::min(m_threads, pairs);
    m_pool->run(bands, [&](int band) {
        const int y0 = std::min(src.size.height, 2 * (pairs * band / bands));
        const int y1 = std::min(src.size.height, 2 * (pairs * (band + 1) / bands));
        detail::convertRows(src, dst, y0, y1);
    });
}

bool ParallelConverter::convertAndPublish(const Frame& src, PixelFormat to, FrameMailbox& mailbox) {
    if (!ownsPixelsExclusively(m_back))
        m_back.pixels.release();
    convert(src, to, m_back);
    return mailbox.publish(m_back); // m_back now holds a buffer nobody else sees
}

} // namespace te
