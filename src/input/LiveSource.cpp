#include <sstream>
#include <thirdeye/core/Stats.hpp>
#include <thirdeye/input/LiveSource.hpp>

namespace te {

LiveSource::LiveSource(std::unique_ptr<FrameGrabber> grabber, LiveOptions options)
    : m_grabber(std::move(grabber)), m_options(std::move(options)) {
    setOnError(m_options.onError);
    m_thread = std::thread([this] { captureLoop(); });
}

LiveSource::~LiveSource() {
    stop();
}

void LiveSource::stop() {
    m_stop = true;
    m_mailbox.close();
    if (m_thread.joinable())
        m_thread.join();
}

void LiveSource::captureLoop() {
    Frame work;
    while (!m_stop) {
        bool ok = false;
        std::string why;
        try {
            ok = m_grabber->grab(work);
            if (!ok)
                why = m_grabber->lastError();
        } catch (const std::exception& e) {
            why = e.what();
        }
        if (!ok) {
            std::lock_guard lock(m_mutex);
            m_threadError = m_options.name + " stopped delivering frames: " + why;
            break;
        }
        const double now = nowSeconds();
        if (m_start < 0)
            m_start = now;
        work.timestamp = now;
        work.mediaTime = now - m_start;
        work.index = m_captured.load();
        if (work.origin.empty())
            work.origin = m_options.name;
        {
            std::lock_guard lock(m_mutex);
            m_size = work.size;
        }
        ++m_captured;
        if (!m_mailbox.publish(work))
            break;
    }
    m_mailbox.close();
}

SourceInfo LiveSource::info() const {
    SourceInfo i;
    i.mode = m_options.mode;
    i.name = m_options.name;
    {
        std::lock_guard lock(m_mutex);
        i.size = m_size;
    }
    i.fps = m_options.fps;
    i.live = true;
    return i;
}

bool LiveSource::readFrame(Frame& frame) {
    if (m_mailbox.take(frame, m_options.timeout))
        return true;
    std::string why;
    {
        std::lock_guard lock(m_mutex);
        why = m_threadError;
    }
    if (why.empty()) {
        std::ostringstream s;
        s << m_options.name << " delivered no frame for " << m_options.timeout << " s";
        why = s.str();
    }
    fail(why);
    return false;
}

} // namespace te
