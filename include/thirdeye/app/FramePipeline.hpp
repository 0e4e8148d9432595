// FramePipeline: reads and tracks the next frames on a worker thread while
// the caller renders the current one (app.pipeline = true).
//
// The worker owns the source and the tracker for as long as the pipeline
// runs: one thread tracks every frame, in order, so the tracker's temporal
// state (previous poses, filters, fast-path ROIs) evolves exactly as in the
// sequential loop and the poses are identical. Frames are never reordered
// or dropped. The queue is bounded (`depth` frames ready ahead); slots are
// reused, so the steady state allocates nothing in the pipeline itself.
//
//   te::FramePipeline p(source, tracker, 2);
//   while (const auto* item = p.next()) { if (item->end) break; draw(item->frame, item->result); }
#pragma once

#include <condition_variable>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <mutex>
#include <string>
#include <thirdeye/input/Frame.hpp>
#include <thirdeye/input/FrameSource.hpp>
#include <thirdeye/tracking/MarkerInfo.hpp>
#include <thirdeye/tracking/Tracker.hpp>
#include <thread>
#include <vector>

namespace te {

class FramePipeline {
public:
    /// One frame as the worker left it.
    struct Item {
        Frame frame;
        TrackingResult result;           // a copy of the tracker's result for this frame
        glm::mat4 projection{1.0f};      // the tracker's projection for this frame
        double inputMs = 0, trackMs = 0; // worker time reading, tracking
        bool end = false;                // the source ended (or failed: error set)
        std::string error;               // why the worker stopped, when it failed
    };

    /// Starts the worker. `depth` >= 1: frames it may have ready ahead.
    FramePipeline(FrameSource& source, Tracker& tracker, int depth = 2);
    /// Stops the worker (it finishes the read it is in) and joins it.
    ~FramePipeline();
    FramePipeline(const FramePipeline&) = delete;
    FramePipeline& operator=(const FramePipeline&) = delete;

    /// The next frame in order, blocking until the worker has it. The item
    /// stays valid (and untouched by the worker) until the next call. After
    /// an item with `end` set, every call returns that item again.
    const Item& next();
    /// The same without waiting: nullptr when the worker has not finished
    /// the next frame yet (the item from the last call stays valid then).
    const Item* tryNext();

private:
    void work();

    FrameSource& m_source;
    Tracker& m_tracker;
    const std::int64_t m_depth;
    std::vector<Item> m_slots; // ring of depth + 1: `depth` ahead plus the one held
    std::mutex m_mutex;
    std::condition_variable m_changed;
    std::int64_t m_produced = 0, m_consumed = 0; // monotonic counts, guarded by m_mutex
    bool m_stop = false, m_ended = false;
    std::thread m_worker; // last: starts after everything above exists
};

} // namespace te
