// The white frame of the fast whole-frame search (src/tracking/ArucoBackend):
// its width puts the frame's pixel grid on whole pixels of ArUco3's search
// image. A 2 px frame at 1280x720 (search scale 0.75) put it half a search
// pixel off and widened the accuracy sweep's tails (rotation p95 0.29 ->
// 0.40 deg; bench_tracking_accuracy).
#include "ArucoBackend.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace te {
namespace {

// How far the frame's grid is from whole search pixels, in search pixels.
double offGrid(int frame, cv::Size size, const ArucoOptions& o) {
    cv::Ptr<cv::aruco::DetectorParameters> p = arucoParameters(o);
    const cv::Size framed(size.width + 2 * frame, size.height + 2 * frame);
    aruco3Scale(*p, o.minMarkerSize * std::max(size.width, size.height),
                std::max(framed.width, framed.height), o.minSideLengthCanonical);
    const cv::Size s = aruco3SearchSize(*p, framed);
    const double x = frame * static_cast<double>(s.width) / framed.width,
                 y = frame * static_cast<double>(s.height) / framed.height;
    return std::max(std::abs(x - std::round(x)), std::abs(y - std::round(y)));
}

int frameFor(cv::Size size, const ArucoOptions& o, int minFrame) {
    cv::Ptr<cv::aruco::DetectorParameters> p = arucoParameters(o);
    return aruco3FrameWidth(minFrame, size, *p, o.minMarkerSize * std::max(size.width, size.height),
                            o.minSideLengthCanonical);
}

TEST(SearchGrid, FrameFallsOnWholeSearchPixels) {
    ArucoOptions o; // the defaults: fast, minmarkersize 0.025, tau_c 24
    ASSERT_TRUE(o.fast);
    for (const cv::Size size : {cv::Size(640, 480), cv::Size(1280, 720), cv::Size(1920, 1080),
                                cv::Size(1024, 768), cv::Size(2560, 1440), cv::Size(3840, 2160)}) {
        for (int minFrame : {2, 8}) {
            const int f = frameFor(size, o, minFrame);
            EXPECT_GE(f, minFrame) << size;
            EXPECT_LE(f, minFrame + 15) << size;
            EXPECT_LT(offGrid(f, size, o), 0.05) << size << ": frame " << f;
        }
    }
    // The case that was off: 2 px at 1280x720 is 1.5 search px.
    EXPECT_NEAR(offGrid(2, {1280, 720}, o), 0.5, 0.01);
    EXPECT_EQ(frameFor({1280, 720}, o, 2), 4);
    // At 1080p the search is halved, and 2 px stay (1 search px).
    EXPECT_EQ(frameFor({1920, 1080}, o, 2), 2);
}

} // namespace
} // namespace te
