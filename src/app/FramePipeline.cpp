#include <exception>
#include <thirdeye/app/FramePipeline.hpp>
#include <thirdeye/core/Stats.hpp>

namespace te {

FramePipeline::FramePipeline(FrameSource& source, Tracker& tracker, int depth)
    : m_source(source), m_tracker(tracker), m_depth(depth < 1 ? 1 : depth),
      m_slots(static_cast<std::size_t>(m_depth + 1)), m_worker([this] { work(); }) {}

FramePipeline::~FramePipeline() {
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
    }
    m_changed.notify_all();
    m_worker.join();
}

void FramePipeline::work() {
    const auto ring = static_cast<std::int64_t>(m_slots.size());
    for (;;) {
        std::int64_t slot = 0;
        {
            std::unique_lock lock(m_mutex);
            // The slot after the ready ones must not be the one the caller holds.
            m_changed.wait(lock, [&] { return m_stop || m_produced - m_consumed < m_depth; });
            if (m_stop)
                return;
            slot = m_produced % ring;
        }
        Item& it = m_slots[static_cast<std::size_t>(slot)];
        try {
            const double t0 = nowSeconds();
            const bool got = m_source.read(it.frame);
            const double t1 = nowSeconds();
            it.inputMs = (t1 - t0) * 1e3;
            if (got) {
                it.result = m_tracker.track(it.frame); // copy-assign: reuses the vector's storage
                it.projection = m_tracker.projectionMatrix();
                it.trackMs = (nowSeconds() - t1) * 1e3;
            } else {
                it.end = true;
                if (m_source.state() == SourceState::Failed)
                    it.error = "input: " + m_source.info().name + ": " + m_source.error();
            }
        } catch (const std::exception& e) {
            it.end = true;
            it.error = e.what();
        }
        {
            std::lock_guard lock(m_mutex);
            ++m_produced;
        }
        m_changed.notify_all();
        if (it.end)
            return;
    }
}

const FramePipeline::Item* FramePipeline::tryNext() {
    {
        std::lock_guard lock(m_mutex);
        if (!m_ended && m_produced == m_consumed)
            return nullptr;
    }
    return &next(); // one is ready (or the end item): next() does not wait
}

const FramePipeline::Item& FramePipeline::next() {
    const auto ring = static_cast<std::int64_t>(m_slots.size());
    std::unique_lock lock(m_mutex);
    if (m_ended) // the end item stays where it was: every later call returns it
        return m_slots[static_cast<std::size_t>((m_consumed - 1) % ring)];
    m_changed.wait(lock, [&] { return m_produced > m_consumed; });
    const Item& it = m_slots[static_cast<std::size_t>(m_consumed % ring)];
    ++m_consumed;
    m_ended = it.end;
    lock.unlock();
    m_changed.notify_all();
    return it;
}

} // namespace te
