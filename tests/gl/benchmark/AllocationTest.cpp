// The per-frame loop allocates nothing in steady state. Global operator
// new/delete are replaced by counting versions; each thread counts its own
// allocations, so with app.pipeline the main thread (ThirdEye's frame loop:
// conversion, upload, background, shadow and main pass, read-back, stats)
// is counted apart from the worker (the source and the tracker, whose
// OpenCV / AprilTag detectors still allocate inside). Those paths have a
// per-frame budget, lowered as allocations are removed, and each doubles as
// a control: it must count more than zero, so a broken counter cannot pass
// "allocates nothing". malloc() calls made by C libraries (Mesa,
// libapriltag) are not operator new and are not counted.
#include <atomic>
#include <bench/BenchApp.hpp>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <gtest/gtest.h>
#include <new>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/core/Stats.hpp>
#include <thirdeye/input/FrameSource.hpp>
#include <thirdeye/input/InputOptions.hpp>
#include <thirdeye/tracking/Tracker.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>
#include <thread>

namespace {

std::atomic<bool> g_counting{false};
std::atomic<long long> g_all{0};
thread_local long long t_mine = 0;

void* counted(std::size_t n) {
    if (g_counting.load(std::memory_order_relaxed)) {
        ++t_mine;
        g_all.fetch_add(1, std::memory_order_relaxed);
    }
    if (void* p = std::malloc(n ? n : 1))
        return p;
    throw std::bad_alloc();
}

void* countedAligned(std::size_t n, std::align_val_t a) {
    if (g_counting.load(std::memory_order_relaxed)) {
        ++t_mine;
        g_all.fetch_add(1, std::memory_order_relaxed);
    }
    const auto align = static_cast<std::size_t>(a);
    if (void* p = std::aligned_alloc(align, (n + align - 1) / align * align))
        return p;
    throw std::bad_alloc();
}

} // namespace

void* operator new(std::size_t n) {
    return counted(n);
}
void* operator new[](std::size_t n) {
    return counted(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
    return countedAligned(n, a);
}
void* operator new[](std::size_t n, std::align_val_t a) {
    return countedAligned(n, a);
}
// The nothrow forms too: a library calling one must not get the default
// (under ASan: its allocator) while delete comes here.
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
    try {
        return counted(n);
    } catch (...) {
        return nullptr;
    }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
    try {
        return counted(n);
    } catch (...) {
        return nullptr;
    }
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    try {
        return countedAligned(n, a);
    } catch (...) {
        return nullptr;
    }
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    try {
        return countedAligned(n, a);
    } catch (...) {
        return nullptr;
    }
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
    std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
    std::free(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
    std::free(p);
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete[](void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
    std::free(p);
}

using namespace te;

namespace {

struct Counts {
    long long mainThread = 0, allThreads = 0;
};

// Runs the bench app headless, warms up, then counts over `frames` frames
// (the driver's read-back included, as thirdeye bench does it).
Counts count(BenchCase c, bool pipeline, int frames) {
    BenchApp app(c, 10);
    for (const char* o : {"screen.mode=headless", "app.printstats=false", "input.mode=synthetic",
                          "input.size.width=640", "input.size.height=360"})
        app.addOverride(o);
    app.addOverride(std::string("app.pipeline=") + (pipeline ? "true" : "false"));
    app.setup();
    auto frame = [&] {
        EXPECT_TRUE(app.step());
        app.lastOutput();
    };
    frame();
    if (c != BenchCase::Streaming)
        app.setPaused(true);
    for (int i = 0; i < 20; ++i) // warm-up: buffers reach their steady sizes
        frame();
    t_mine = 0;
    g_all = 0;
    g_counting = true;
    for (int i = 0; i < frames; ++i)
        frame();
    g_counting = false;
    const Counts out{t_mine, g_all.load()};
    app.finish();
    return out;
}

} // namespace

// Allocations per frame the paths that still allocate may make: about 1.5x
// what they make today (measured figure beside each), so a new allocation
// per frame fails. Lower them as issue work removes allocations. The 640x360
// frames here are too small for the fast search to downscale, so it
// thresholds with OpenCV's three windows, and OpenCV's contour code
// allocates per contour (one window: 3340, 3303 and 2464).
constexpr double kSequentialStreamingBudget = 11000; // measured 7241 per frame
constexpr double kPipelinedWorkerBudget = 11000;     // measured 7245 per frame
constexpr double kSyntheticReadBudget = 800;         // measured 521-656 per frame
constexpr double kTrackerBudget = 10000;             // measured 6591 per frame

namespace {

long long countFor(int frames, const std::function<void()>& fn) {
    t_mine = 0;
    g_counting = true;
    for (int i = 0; i < frames; ++i)
        fn();
    g_counting = false;
    return t_mine;
}

} // namespace

TEST(Allocations, TheCounterCountsOnThisThreadAndOnOthers) {
    // The control behind every "allocates nothing": ThirdEye code known to
    // allocate (a summary builds a vector and sorts copies of the samples),
    // compiled in another translation unit so nothing can be elided.
    Stats stats;
    const auto id = stats.stage("a stage name longer than any short-string buffer");
    stats.add(id, 1.0);
    const long long here = countFor(10, [&] { EXPECT_EQ(stats.summary().size(), 1u); });
    EXPECT_GE(here, 10 * 3);

    g_all = 0;
    t_mine = 0;
    g_counting = true;
    std::thread worker([&] { EXPECT_EQ(stats.summary().size(), 1u); });
    worker.join();
    g_counting = false;
    EXPECT_GE(g_all.load() - t_mine, 3); // the worker's own, counted apart
}

TEST(Allocations, StillImageLoopAllocatesNothing) {
    // Background draw, shadow pass, main pass, read-back: ThirdEye's own code.
    const Counts n = count(BenchCase::Still, false, 100);
    EXPECT_EQ(n.allThreads, 0);
}

TEST(Allocations, PipelinedMainThreadAllocatesNothing) {
    // New frames every step: conversion, upload, rendering and read-back on
    // the main thread; input and tracking on the worker.
    const Counts n = count(BenchCase::Streaming, true, 100);
    EXPECT_EQ(n.mainThread, 0);
    const long long worker = n.allThreads - n.mainThread;
    std::printf("worker thread (synthetic input + ArUco tracking): %lld allocations in 100 frames "
                "(%.1f per frame)\n",
                worker, static_cast<double>(worker) / 100.0);
    RecordProperty("worker_allocations_per_100_frames", std::to_string(worker));
    EXPECT_GT(worker, 0); // control: the same harness counts the worker's
    EXPECT_LE(static_cast<double>(worker) / 100.0, kPipelinedWorkerBudget);
}

TEST(Allocations, SequentialStreamingStaysWithinItsBudget) {
    const Counts n = count(BenchCase::Streaming, false, 100);
    std::printf("sequential streaming loop (input + tracking included): %lld allocations in 100 "
                "frames (%.1f per frame)\n",
                n.allThreads, static_cast<double>(n.allThreads) / 100.0);
    RecordProperty("sequential_allocations_per_100_frames", std::to_string(n.allThreads));
    EXPECT_GT(n.allThreads, 0); // control: the still loop's 0 is a real zero
    EXPECT_LE(static_cast<double>(n.allThreads) / 100.0, kSequentialStreamingBudget);
}

TEST(Allocations, InputAndTrackerStayWithinTheirBudgets) {
    // What the worker's count is made of: the synthetic source's read() and
    // the tracker's track(), each counted alone on the same frames.
    Schema schema;
    declareInputParameters(schema);
    declareTrackerParameters(schema);
    ParameterList pl;
    for (const char* o : {"input.mode=synthetic", "input.size.width=640", "input.size.height=360"})
        pl.applyOverride(o);
    schema.validate(pl);
    schema.applyDefaults(pl);
    auto source = makeFrameSource(inputOptions(pl));
    Frame frame;
    ASSERT_TRUE(source->read(frame));
    auto tracker = makeTracker(trackerOptions(pl), CameraModel(frame.truth->camera, "synthetic"));
    for (int i = 0; i < 20; ++i) {
        source->read(frame);
        tracker->track(frame);
    }
    const long long input = countFor(100, [&] { source->read(frame); });
    const long long tracking = countFor(100, [&] { tracker->track(frame); });
    std::printf("synthetic source read(): %.1f allocations per frame; ArUco tracker track(): %.1f "
                "per frame\n",
                static_cast<double>(input) / 100.0, static_cast<double>(tracking) / 100.0);
    RecordProperty("input_allocations_per_100_frames", std::to_string(input));
    RecordProperty("tracker_allocations_per_100_frames", std::to_string(tracking));
    EXPECT_LE(static_cast<double>(input) / 100.0, kSyntheticReadBudget);
    EXPECT_GT(tracking, 0); // control: OpenCV's ArUco detector allocates inside
    EXPECT_LE(static_cast<double>(tracking) / 100.0, kTrackerBudget);
}
