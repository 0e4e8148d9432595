#include <gtest/gtest.h>
#include <thirdeye/core/Log.hpp>

TEST(Log, CaptureSeesWarningsAndRestoresSink) {
    {
        te::LogCapture cap;
        te::logWarning("tracker: no calibration file");
        te::logDebug("hidden at default level");
        EXPECT_TRUE(cap.contains("no calibration", te::LogLevel::Warning));
        EXPECT_FALSE(cap.contains("hidden"));
        ASSERT_EQ(cap.entries().size(), 1u);
        EXPECT_EQ(cap.entries()[0].level, te::LogLevel::Warning);
    }
    // After the capture ends the previous (stderr) sink is back: this must not crash.
    te::logInfo("back on stderr");
}
