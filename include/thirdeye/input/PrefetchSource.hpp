// PrefetchSource: wraps a file or synthetic source and reads the next frame
// on a worker thread while the caller works on the current one. Order and
// content are unchanged — every frame is delivered, in order — only the
// waiting overlaps. A te::Error thrown while prefetching is rethrown by the
// read() that would have returned that frame. seek() waits for the read in
// flight, discards it and starts again from the new position.
//
//   auto source = std::make_unique<te::PrefetchSource>(
//       std::make_unique<te::VideoSource>(te::VideoFileOptions{"clip.mp4"}));
#pragma once

#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thirdeye/input/FrameSource.hpp>
#include <thread>

namespace te {

/// Reads the next frame of another source on a thread while the current
/// one is used (input.prefetch); delivers exactly what `inner` would.
class PrefetchSource : public FrameSource {
public:
    /// Wraps `inner` (owned).
    explicit PrefetchSource(std::unique_ptr<FrameSource> inner);
    ~PrefetchSource() override;

    SourceInfo info() const override;
    std::int64_t position() const override;
    void seek(std::int64_t index) override;
    FrameSource& inner() { return *m_inner; } ///< the wrapped source

protected:
    bool readFrame(Frame& frame) override;

private:
    void workerLoop();
    void request();        ///< starts reading the next frame (worker idle)
    void waitIdle() const; ///< waits for the read in flight

    std::unique_ptr<FrameSource> m_inner;
    mutable std::mutex m_mutex;
    mutable std::condition_variable m_cv;
    bool m_requested = false; ///< a read was asked for ...
    bool m_busy = false;      ///< ... and has not finished
    bool m_stop = false;
    bool m_ok = false; ///< result of the last finished read
    std::exception_ptr m_error;
    std::int64_t m_position = 0; ///< position of the frame being prefetched
    Frame m_next;
    std::thread m_thread;
};

} // namespace te
