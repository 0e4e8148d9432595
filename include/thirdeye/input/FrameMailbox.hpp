// FrameMailbox: hands whole frames from one producer thread to a consumer,
// latest frame wins — a bounded queue of one where a frame not taken in time
// is dropped (and counted) when a newer one arrives.
//
// Frames move by swapping buffers, never by copying pixels and never by
// sharing a buffer that someone still writes: the producer fills its own
// Frame completely and publish() swaps it in, getting back buffers nobody
// references to fill next; take() swaps the newest frame out and gives the
// consumer's previous buffers back for reuse. A buffer still referenced
// elsewhere (a shallow cv::Mat copy the consumer kept) is not recycled, so a
// frame the consumer holds is never overwritten. A half-written frame is
// therefore impossible by construction. Thread-safe.
//
//   // producer                          // consumer
//   te::Frame work;                      te::Frame frame;
//   fill(work);                          while (box.take(frame, 1.0)) use(frame);
//   box.publish(work);
#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thirdeye/input/Frame.hpp>

namespace te {

/// A one-frame mailbox between a capture thread and its reader: the newest
/// frame wins (see the top of this file).
class FrameMailbox {
public:
    /// Swaps the complete `frame` in; `frame` receives reusable buffers (or
    /// is emptied). Returns false once the mailbox is closed.
    bool publish(Frame& frame);
    /// Waits up to `timeoutSeconds` for a frame published since the last
    /// take and swaps it into `frame`. False on timeout, or when the mailbox
    /// is closed and holds no new frame.
    bool take(Frame& frame, double timeoutSeconds);
    bool tryTake(Frame& frame) { return take(frame, 0.0); } ///< take() without waiting

    /// Wakes every waiting take(); later publishes are refused.
    void close();
    bool closed() const; ///< close() was called
    /// Frames published / replaced before anyone took them.
    std::uint64_t published() const;
    std::uint64_t dropped() const; ///< see published()

private:
    mutable std::mutex m_mutex;
    std::condition_variable m_ready;
    Frame m_slot;
    bool m_full = false;
    bool m_closed = false;
    std::uint64_t m_published = 0, m_dropped = 0;
};

/// True when `frame.pixels` may be written without another Mat seeing it:
/// it owns no buffer, or it is the only reference to its buffer.
bool ownsPixelsExclusively(const Frame& frame);

} // namespace te
