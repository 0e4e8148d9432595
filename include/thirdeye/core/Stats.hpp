// Stats: per-stage timings (input, conversion, tracking, upload, render, ...)
// recorded every frame and summarised as median and 95th percentile.
//
// Each stage keeps its last `capacity` samples in a ring buffer allocated
// when the stage is first registered, so recording on the per-frame path
// allocates nothing. Summaries sort a copy and are for the end of a run, the
// UI and the bench. Not thread-safe: one Stats per thread or loop.
//
//   te::Stats stats;
//   auto track = stats.stage("tracking");
//   { te::ScopedTimer t(stats, track); tracker.findMarkers(frame); }
//   std::cout << stats.report();
#pragma once

#include <chrono>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace te {

/// Seconds on the monotonic clock (frame timestamps, timers).
double nowSeconds();

/// Per-stage timings: each stage keeps its last `capacity` samples (ms) for
/// the median, 95th percentile and mean shown in the table and the bench.
class Stats {
public:
    using StageId = std::size_t; ///< a stage's index, from stage()

    /// Keeps up to `capacity` samples per stage (older ones are overwritten).
    explicit Stats(std::size_t capacity = 8192);

    /// Registers a stage (or finds it); stages keep registration order.
    StageId stage(std::string_view name);
    /// Records one sample, in milliseconds.
    void add(StageId id, double ms);
    /// Records one sample for the stage called `name` (registered if new).
    void add(std::string_view name, double ms) { add(stage(name), ms); }

    /// One stage's figures.
    struct Summary {
        std::string name;      ///< as registered
        std::size_t count = 0; ///< samples recorded in total
        ///@{
        /// ms, over the kept samples
        double median = 0, p95 = 0, mean = 0, min = 0, max = 0;
        ///@}
    };
    std::vector<Summary> summary() const; ///< every stage, in registration order
    /// The summary as an aligned text table.
    std::string report() const;
    void clear(); ///< forgets every stage and sample
    /// Stages registered.
    std::size_t stageCount() const { return m_stages.size(); }

private:
    struct Stage {
        std::string name;
        std::vector<double> ring;
        std::size_t next = 0;
        std::size_t total = 0;
    };
    std::size_t m_capacity;
    std::vector<Stage> m_stages;
};

/// The clock ScopedTimer reads by default (std::chrono::steady_clock).
inline std::chrono::steady_clock::time_point steadyNow() {
    return std::chrono::steady_clock::now();
}

/// Adds the time between construction and destruction to a stage. `now`
/// reads the clock: the steady clock, or a fake one in tests.
class ScopedTimer {
public:
    using Now = std::chrono::steady_clock::time_point (*)(); ///< a clock to read
    /// Starts timing stage `id` of `stats`.
    ScopedTimer(Stats& stats, Stats::StageId id, Now now = &steadyNow)
        : m_stats(stats), m_id(id), m_now(now), m_start(now()) {}
    ~ScopedTimer() {
        const auto end = m_now();
        m_stats.add(m_id, std::chrono::duration<double, std::milli>(end - m_start).count());
    }
    ScopedTimer(const ScopedTimer&) = delete;
    ScopedTimer& operator=(const ScopedTimer&) = delete;

private:
    Stats& m_stats;
    Stats::StageId m_id;
    Now m_now;
    std::chrono::steady_clock::time_point m_start;
};

/// Median and percentile of a sample (copied; `p` in [0, 100], nearest-rank
/// with linear interpolation). Empty input gives 0.
double percentile(std::vector<double> samples, double p);

} // namespace te
