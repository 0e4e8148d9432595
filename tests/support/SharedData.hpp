// Where the tests find ../shared/data (real photos, calibration, models).
//
// The folder sits beside the project root; THIRDEYE_SHARED_DATA overrides it.
// When it is absent a test skips with a message, unless
// THIRDEYE_REQUIRE_SHARED_DATA=1 (set by .ci/run), which turns the absence
// into a failure.
#pragma once

#include <filesystem>
#include <gtest/gtest.h>
#include <optional>

namespace te::test {

/// The shared data folder, or nullopt when it is missing.
std::optional<std::filesystem::path> findSharedData();
bool sharedDataRequired();

} // namespace te::test

/// Declares `std::filesystem::path var` = shared data dir / rel, or skips
/// (fails when required) the current test.
#define TE_REQUIRE_SHARED(var, rel)                                                                \
    std::filesystem::path var;                                                                     \
    do {                                                                                           \
        auto te_dir_ = ::te::test::findSharedData();                                               \
        if (!te_dir_ || !std::filesystem::exists(*te_dir_ / (rel))) {                              \
            if (::te::test::sharedDataRequired())                                                  \
                FAIL() << "shared data '" << (rel)                                                 \
                       << "' missing and THIRDEYE_REQUIRE_SHARED_DATA=1";                          \
            GTEST_SKIP() << "shared data '" << (rel) << "' not found beside the project";          \
        }                                                                                          \
        var = *te_dir_ / (rel);                                                                    \
    } while (0)
