#include <chrono>
#include <gtest/gtest.h>
#include <thirdeye/core/Stats.hpp>

TEST(Stats, MedianAndP95OverSamples) {
    te::Stats stats;
    auto id = stats.stage("tracking");
    for (int i = 1; i <= 100; ++i)
        stats.add(id, i);
    auto s = stats.summary();
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(s[0].name, "tracking");
    EXPECT_EQ(s[0].count, 100u);
    EXPECT_DOUBLE_EQ(s[0].median, 50.5);
    EXPECT_NEAR(s[0].p95, 95.05, 1e-9);
    EXPECT_DOUBLE_EQ(s[0].min, 1);
    EXPECT_DOUBLE_EQ(s[0].max, 100);
}

TEST(Stats, StagesKeepOrderAndRingDropsOldSamples) {
    te::Stats stats(4);
    auto a = stats.stage("input");
    auto b = stats.stage("render");
    EXPECT_EQ(stats.stage("input"), a);
    for (int i = 0; i < 10; ++i)
        stats.add(a, i < 6 ? 1000.0 : 1.0);
    stats.add(b, 2.0);
    auto s = stats.summary();
    ASSERT_EQ(s.size(), 2u);
    EXPECT_EQ(s[0].name, "input");
    EXPECT_EQ(s[0].count, 10u);
    EXPECT_DOUBLE_EQ(s[0].max, 1.0); // only the last 4 samples are kept
    EXPECT_EQ(s[1].name, "render");
    EXPECT_NE(stats.report().find("render"), std::string::npos);
}

namespace {

// A clock the test moves by hand: ScopedTimer's reading is exact.
std::chrono::steady_clock::time_point g_fakeNow{};
std::chrono::steady_clock::time_point fakeNow() {
    return g_fakeNow;
}

} // namespace

TEST(Stats, ScopedTimerRecordsTheElapsedTimeInMilliseconds) {
    te::Stats stats;
    auto id = stats.stage("work");
    g_fakeNow = std::chrono::steady_clock::time_point{} + std::chrono::seconds(100);
    {
        te::ScopedTimer t(stats, id, &fakeNow);
        g_fakeNow += std::chrono::microseconds(20500);
    }
    {
        te::ScopedTimer t(stats, id, &fakeNow);
        g_fakeNow += std::chrono::nanoseconds(1500);
    }
    const auto s = stats.summary();
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(s[0].count, 2u);
    EXPECT_DOUBLE_EQ(s[0].max, 20.5);   // 20.5 ms, not 0.0205 s or 20500 us
    EXPECT_DOUBLE_EQ(s[0].min, 0.0015); // sub-millisecond times are kept, not rounded
}

TEST(Stats, ScopedTimerReadsTheSteadyClockByDefault) {
    // Behaviour only (no timing): one sample, not negative.
    te::Stats stats;
    auto id = stats.stage("now");
    { te::ScopedTimer t(stats, id); }
    const auto s = stats.summary();
    ASSERT_EQ(s[0].count, 1u);
    EXPECT_GE(s[0].median, 0.0);
}

TEST(Stats, PercentileOfEmptyIsZero) {
    EXPECT_EQ(te::percentile({}, 50), 0.0);
}
