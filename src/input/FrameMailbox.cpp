#include <atomic>
#include <chrono>
#include <thirdeye/input/FrameMailbox.hpp>
#include <utility>

namespace te {

bool ownsPixelsExclusively(const Frame& frame) {
    const cv::Mat& m = frame.pixels;
    if (!m.u)
        return m.data == nullptr; // user-allocated data is never ours to recycle
    // OpenCV changes refcount atomically; read it the same way.
    // (The builtin, not std::atomic_ref: libc++ 13, the browser build's, lacks it.)
    return __atomic_load_n(&m.u->refcount, __ATOMIC_ACQUIRE) == 1;
}

bool FrameMailbox::publish(Frame& frame) {
    {
        std::lock_guard lock(m_mutex);
        if (m_closed)
            return false;
        std::swap(m_slot, frame);
        if (m_full)
            ++m_dropped;
        m_full = true;
        ++m_published;
    }
    m_ready.notify_all();
    // `frame` now holds the buffers of the dropped frame or those a consumer
    // handed back; drop them if anyone else still references them.
    if (!ownsPixelsExclusively(frame))
        frame.pixels.release();
    return true;
}

bool FrameMailbox::take(Frame& frame, double timeoutSeconds) {
    std::unique_lock lock(m_mutex);
    if (!m_full && !m_closed && timeoutSeconds > 0) {
        m_ready.wait_for(lock, std::chrono::duration<double>(timeoutSeconds),
                         [&] { return m_full || m_closed; });
    }
    if (!m_full)
        return false;
    // The consumer's old buffers go into the slot for the producer to reuse,
    // unless a copy of them is still alive somewhere.
    if (!ownsPixelsExclusively(frame))
        frame.pixels.release();
    std::swap(m_slot, frame);
    m_full = false;
    return true;
}

void FrameMailbox::close() {
    {
        std::lock_guard lock(m_mutex);
        m_closed = true;
    }
    m_ready.notify_all();
}

bool FrameMailbox::closed() const {
    std::lock_guard lock(m_mutex);
    return m_closed;
}

std::uint64_t FrameMailbox::published() const {
    std::lock_guard lock(m_mutex);
    return m_published;
}

std::uint64_t FrameMailbox::dropped() const {
    std::lock_guard lock(m_mutex);
    return m_dropped;
}

} // namespace te
