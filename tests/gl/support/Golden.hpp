// Golden images: compare a render with tests/golden/<name>.png.
//
// Tolerance (stated once for all GL tests): with per-pixel difference = the
// largest absolute channel difference (0..255), the mean difference must be
// ≤ 1.0 and at most 0.5 % of the pixels may differ by more than 24 — room
// for rasteriser and driver rounding, not for a moved edge or a wrong colour.
//
// THIRDEYE_UPDATE_GOLDEN=1 (scripts/update-golden) writes the references
// instead of comparing. A failed comparison saves the render and a diff image
// under <build>/golden-failures/.
#pragma once

#include <gtest/gtest.h>
#include <opencv2/core/mat.hpp>
#include <string>

namespace te::test {

struct GoldenTolerance {
    double meanDiff = 1.0;        // mean of per-pixel max channel difference
    int largeDiff = 24;           // a pixel "differs" above this
    double largeFraction = 0.005; // allowed fraction of such pixels
};

struct ImageDiff {
    double mean = 0;
    double largeFraction = 0;
    int max = 0;
};
ImageDiff diffImages(const cv::Mat& a, const cv::Mat& b, int largeDiff = 24);

/// Compares `image` (BGR) with the golden `name`; a gtest assertion result.
::testing::AssertionResult matchesGolden(const cv::Mat& image, const std::string& name,
                                         const GoldenTolerance& tolerance = {});

} // namespace te::test
