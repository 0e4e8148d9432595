#include <gtest/gtest.h>
#include <string>
#include <thirdeye/core/Log.hpp>
#include <vector>

TEST(Log, CaptureSeesWarningsAndHidesDebug) {
    te::LogCapture cap;
    te::logWarning("tracker: no calibration file");
    te::logDebug("hidden at default level");
    EXPECT_TRUE(cap.contains("no calibration", te::LogLevel::Warning));
    EXPECT_FALSE(cap.contains("hidden"));
    ASSERT_EQ(cap.entries().size(), 1u);
    EXPECT_EQ(cap.entries()[0].level, te::LogLevel::Warning);
}

TEST(Log, CaptureRestoresThePreviousSink) {
    // An outer sink (what an application or the UI installs) gets messages
    // again once a capture ends, and none of those sent during the capture.
    std::vector<std::string> outer;
    const te::LogSink before =
        te::setLogSink([&outer](te::LogLevel, std::string_view m) { outer.emplace_back(m); });
    te::logInfo("one");
    {
        te::LogCapture cap;
        te::logInfo("two");
        {
            te::LogCapture inner;
            te::logInfo("three");
            EXPECT_TRUE(inner.contains("three"));
        }
        te::logInfo("four"); // back to the first capture, not the outer sink
        EXPECT_TRUE(cap.contains("two"));
        EXPECT_FALSE(cap.contains("three"));
        EXPECT_TRUE(cap.contains("four"));
    }
    te::logInfo("five");
    EXPECT_EQ(outer, (std::vector<std::string>{"one", "five"}));
    te::setLogSink(before);
}

TEST(Log, AnEmptySinkIsStandardErrorAgain) {
#if defined(__EMSCRIPTEN__)
    // GoogleTest captures stderr by redirecting file descriptor 2; emcc's
    // stderr is node's, which that does not reach.
    GTEST_SKIP() << "CaptureStderr cannot capture stderr under emscripten";
#endif
    const te::LogSink before = te::setLogSink({});
    {
        te::LogCapture cap;
        te::logInfo("captured, not printed");
    }
    ::testing::internal::CaptureStderr();
    te::logInfo("back on stderr");
    const std::string err = ::testing::internal::GetCapturedStderr();
    te::setLogSink(before);
    EXPECT_EQ(err, "thirdeye info: back on stderr\n");
}
