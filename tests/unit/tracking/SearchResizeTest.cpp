// The fast search's downscale (src/tracking/SearchResize) must give the
// bytes cv::resize gives: the search's candidates, and so every figure in
// docs/tracking.md, would move otherwise. Natively this checks the plain
// C++ of own(); in the WASM SIMD build (make web-test) the shuffle.
#include "SearchResize.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>

namespace te {
namespace {

// Noise: every pixel differs from its neighbours, so a wrong weight or a
// pixel taken from the wrong column shows.
cv::Mat noise(cv::Size size, unsigned seed) {
    cv::Mat m(size, CV_8UC1);
    cv::theRNG().state = seed;
    cv::randu(m, 0, 256);
    return m;
}

// How many pixels of own() differ from cv::resize (0 when equal).
int differences(LinearResize& r, const cv::Mat& src, cv::Size to) {
    cv::Mat want, got;
    cv::resize(src, want, to);
    r.own(src, got, to);
    if (got.size() != want.size() || got.type() != want.type())
        return -1;
    cv::Mat diff;
    cv::compare(got, want, diff, cv::CMP_NE);
    return cv::countNonZero(diff);
}

std::string label(cv::Size from, cv::Size to) {
    return std::to_string(from.width) + "x" + std::to_string(from.height) + " -> " +
           std::to_string(to.width) + "x" + std::to_string(to.height);
}

TEST(SearchResize, TheTrackersSearchSizesGiveOpenCvsBytes) {
    // The framed frames and search sizes of the fast search at 1280x720
    // (scale about 0.75), 640x480 and 1080p regions, and odd sizes near them.
    LinearResize r;
    const std::pair<cv::Size, cv::Size> cases[] = {
        {{1296, 736}, {972, 552}}, {{1288, 728}, {966, 546}},   {{1280, 720}, {960, 540}},
        {{656, 496}, {492, 372}},  {{1937, 1097}, {1291, 731}}, {{301, 187}, {226, 140}},
        {{333, 250}, {200, 150}},  {{1000, 600}, {501, 301}},   {{97, 61}, {73, 46}},
    };
    unsigned seed = 1;
    for (const auto& [from, to] : cases) {
        const cv::Mat src = noise(from, seed++);
        EXPECT_EQ(differences(r, src, to), 0) << label(from, to);
    }
}

TEST(SearchResize, AnyScaleAndSizeGivesOpenCvsBytes) {
    // Down and up, narrower than one group of eight, scales near 1/2 where a
    // group's pairs no longer fit one load, and a reused object whose tables
    // must follow the size.
    LinearResize r;
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> side(1, 260);
    for (int i = 0; i < 300; ++i) {
        const cv::Size from(side(rng), side(rng)), to(side(rng), side(rng));
        if (!LinearResize::handles(cv::Mat(from, CV_8UC1), to))
            continue;
        const cv::Mat src = noise(from, static_cast<unsigned>(100 + i));
        ASSERT_EQ(differences(r, src, to), 0) << label(from, to);
    }
    for (int w = 200; w <= 232; ++w) {
        const cv::Mat src = noise({w, 40}, static_cast<unsigned>(w));
        ASSERT_EQ(differences(r, src, {101, 21}), 0) << label({w, 40}, {101, 21});
    }
}

TEST(SearchResize, ARegionOfALargerImageIsReadThroughItsStep) {
    // The fast path searches regions: rows are `step` apart, and the last
    // 16-byte load of a row must stay inside it.
    const cv::Mat big = noise({700, 400}, 3);
    const cv::Mat roi = big(cv::Rect(13, 7, 517, 301));
    LinearResize r;
    EXPECT_EQ(differences(r, roi, {388, 226}), 0);
    const cv::Mat right = big(cv::Rect(700 - 45, 0, 45, 30));
    EXPECT_EQ(differences(r, right, {34, 23}), 0);
}

TEST(SearchResize, TheSourceMayBeTheDestination) {
    cv::Mat img = noise({301, 187}, 5), want;
    cv::resize(img, want, {226, 140});
    LinearResize r;
    r.own(img, img, {226, 140});
    ASSERT_EQ(img.size(), want.size());
    EXPECT_EQ(cv::norm(img, want, cv::NORM_INF), 0);
}

TEST(SearchResize, TheCallGivesOpenCvsBytesWhereOwnDoesNot) {
    // Exactly halved (OpenCV's area path), colour, or the same size: the
    // call is cv::resize itself.
    EXPECT_FALSE(LinearResize::handles(cv::Mat(720, 1280, CV_8UC1), {640, 360}));
    EXPECT_FALSE(LinearResize::handles(cv::Mat(720, 1280, CV_8UC3), {960, 540}));
    EXPECT_FALSE(LinearResize::handles(cv::Mat(720, 1280, CV_8UC1), {1280, 720}));
    EXPECT_TRUE(LinearResize::handles(cv::Mat(720, 1280, CV_8UC1), {960, 540}));
    LinearResize r;
    for (const cv::Size to : {cv::Size(640, 360), cv::Size(960, 540), cv::Size(1280, 720)}) {
        const cv::Mat src = noise({1280, 720}, 11);
        cv::Mat want, got;
        cv::resize(src, want, to);
        r(src, got, to);
        ASSERT_EQ(got.size(), want.size());
        EXPECT_EQ(cv::norm(got, want, cv::NORM_INF), 0) << label({1280, 720}, to);
    }
}

} // namespace
} // namespace te
