#include <thirdeye/input/FrameMailbox.hpp>
#include <thirdeye/input/PrefetchSource.hpp>
#include <utility>

namespace te {

PrefetchSource::PrefetchSource(std::unique_ptr<FrameSource> inner) : m_inner(std::move(inner)) {
    m_position = m_inner->position();
    m_thread = std::thread([this] { workerLoop(); });
    request();
}

PrefetchSource::~PrefetchSource() {
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
    }
    m_cv.notify_all();
    m_thread.join();
}

void PrefetchSource::workerLoop() {
    std::unique_lock lock(m_mutex);
    for (;;) {
        m_cv.wait(lock, [&] { return m_stop || m_requested; });
        if (m_stop)
            return;
        m_requested = false;
        lock.unlock();
        bool ok = false;
        std::exception_ptr error;
        try {
            ok = m_inner->read(m_next);
        } catch (...) {
            error = std::current_exception();
        }
        lock.lock();
        m_ok = ok;
        m_error = error;
        m_busy = false;
        m_cv.notify_all();
    }
}

void PrefetchSource::request() {
    {
        std::lock_guard lock(m_mutex);
        m_position = m_inner->position();
        m_requested = true;
        m_busy = true;
    }
    m_cv.notify_all();
}

void PrefetchSource::waitIdle() const {
    std::unique_lock lock(m_mutex);
    m_cv.wait(lock, [&] { return !m_busy; });
}

SourceInfo PrefetchSource::info() const {
    waitIdle(); // the inner source is not read while we ask it
    return m_inner->info();
}

std::int64_t PrefetchSource::position() const {
    std::lock_guard lock(m_mutex);
    return m_position;
}

void PrefetchSource::seek(std::int64_t index) {
    waitIdle();
    m_inner->seek(index); // throws for a bad index; the prefetched frame stays valid then
    resume();
    request();
}

bool PrefetchSource::readFrame(Frame& frame) {
    waitIdle();
    std::exception_ptr error;
    bool ok;
    {
        std::lock_guard lock(m_mutex);
        error = std::exchange(m_error, nullptr);
        ok = m_ok;
    }
    if (error) {
        // Try again on the next read, as the unwrapped source would.
        request();
        std::rethrow_exception(error);
    }
    if (!ok) {
        if (m_inner->state() == SourceState::Failed)
            fail(m_inner->error());
        else
            end();
        return false;
    }
    std::swap(frame, m_next); // the caller's old buffers are reused for the next read ...
    if (!ownsPixelsExclusively(m_next))
        m_next.pixels.release(); // ... unless still referenced
    request();
    return true;
}

} // namespace te
