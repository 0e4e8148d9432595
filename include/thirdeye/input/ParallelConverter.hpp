// ParallelConverter: the fast conversion of PixelConversion.hpp split into
// bands of rows over a persistent pool of threads (thesis §5.3.4 splits the
// image over n-1 threads; here n-1 workers plus the calling thread).
//
// Tearing (thesis Figure 31: a frame shown while the threads were still
// writing it) cannot happen, by construction:
//  - convert() returns only after every band has finished (the pool joins
//    the job), and nothing else writes `dst`;
//  - convertAndPublish() converts into a back buffer that only this
//    converter references and hands it to a FrameMailbox in one swap after
//    the join; readers only ever see frames the mailbox handed out whole.
// Results equal convertFrame()/convertFrameReference() byte for byte (bands
// are just row ranges of the same kernels). Conversions *to* YUV formats
// (encoding, used for synthetic frames) run on the calling thread.
//
// One converter is used from one thread at a time.
//
//   te::ParallelConverter conv;             // hardware_concurrency() threads
//   conv.convert(nv21, te::PixelFormat::RGBA, rgba);
#pragma once

#include <memory>
#include <thirdeye/input/Frame.hpp>
#include <thirdeye/input/FrameMailbox.hpp>

namespace te {

namespace detail {
class ThreadPool;
}

/// Pixel format conversion split into bands over a small thread pool.
class ParallelConverter {
public:
    /// `threads`: how many threads convert a frame, the caller included
    /// (0 = std::thread::hardware_concurrency()); threads - 1 workers start
    /// here and live as long as the converter.
    explicit ParallelConverter(int threads = 0);
    ~ParallelConverter();
    ParallelConverter(const ParallelConverter&) = delete;
    ParallelConverter& operator=(const ParallelConverter&) = delete;

    int threads() const { return m_threads; } ///< threads converting, the caller included

    /// Converts src into dst; returns when every band is done.
    void convert(const Frame& src, PixelFormat to, Frame& dst);
    /// Converts into the converter's back buffer and, after the join,
    /// publishes it to `mailbox` (one swap). Returns mailbox.publish()'s result.
    bool convertAndPublish(const Frame& src, PixelFormat to, FrameMailbox& mailbox);

private:
    int m_threads;
    std::unique_ptr<detail::ThreadPool> m_pool;
    Frame m_back;
};

} // namespace te
