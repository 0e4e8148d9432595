// Marker-free images for false-id checks (issue 12): the desk photo of
// ../shared/data/photos with its six markers painted over (its desk, box
// and stone), the ChArUco photo with its markers painted over (a
// chessboard, a hand), and generated noise, blurred noise, overlapping
// rectangles and text. Shared by tests/unit/tracking/FalsePositiveTest.cpp
// and bench/tracking/MarginBench.cpp.
//
//   for (const auto& [name, img] : te::markerfree::images(dataDir)) ...
#pragma once

#include <filesystem>
#include <opencv2/aruco.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace te::markerfree {

/// Paints the DICT_6X6_250 markers of `grey` over (their quads grown by
/// half a side, filled with grey 150).
inline cv::Mat masked(const cv::Mat& grey) {
    cv::Mat out = grey.clone();
    std::vector<std::vector<cv::Point2f>> corners;
    std::vector<int> ids;
    cv::aruco::detectMarkers(grey, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_6X6_250),
                             corners, ids);
    for (const auto& c : corners) {
        const cv::Point2f m = (c[0] + c[1] + c[2] + c[3]) * 0.25f;
        std::vector<cv::Point> poly;
        for (const auto& p : c)
            poly.push_back(m + (p - m) * 1.5f);
        cv::fillConvexPoly(out, poly, cv::Scalar(150));
    }
    return out;
}

/// The images, named; the photos only when `dataDir` (../shared/data) is given.
inline std::vector<std::pair<std::string, cv::Mat>>
images(const std::optional<std::filesystem::path>& dataDir) {
    std::vector<std::pair<std::string, cv::Mat>> out;
    if (dataDir) {
        for (const char* f : {"photos/singlemarkersoriginal.jpg", "photos/choriginal.jpg"}) {
            const cv::Mat g = cv::imread((*dataDir / f).string(), cv::IMREAD_GRAYSCALE);
            if (!g.empty())
                out.emplace_back(std::string(f) + " (markers masked)", masked(g));
        }
    }
    cv::RNG rng(12);
    cv::Mat noise(480, 640, CV_8UC1);
    rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
    out.emplace_back("uniform noise", noise.clone());
    for (double sigma : {1.5, 3.0, 6.0}) {
        cv::Mat b;
        cv::GaussianBlur(noise, b, cv::Size(0, 0), sigma);
        cv::normalize(b, b, 0, 255, cv::NORM_MINMAX);
        out.emplace_back("blurred noise sigma " + std::to_string(sigma), b);
    }
    // Overlapping rectangles of random greys: many square-ish candidates.
    cv::Mat rects(720, 1280, CV_8UC1, cv::Scalar(180));
    for (int i = 0; i < 400; ++i) {
        const int x = rng.uniform(0, 1200), y = rng.uniform(0, 680);
        const int w = rng.uniform(10, 120), h = rng.uniform(10, 120);
        cv::rectangle(rects, cv::Rect(x, y, w, h), cv::Scalar(rng.uniform(0, 256)), cv::FILLED);
    }
    out.emplace_back("random rectangles", rects);
    // Text-like strokes.
    cv::Mat text(480, 640, CV_8UC1, cv::Scalar(235));
    for (int i = 0; i < 60; ++i)
        cv::putText(text, "ThirdEye 0123 #[]", {rng.uniform(0, 500), rng.uniform(20, 470)},
                    cv::FONT_HERSHEY_SIMPLEX, rng.uniform(0.4, 1.5), cv::Scalar(20), 2);
    out.emplace_back("text", text);
    return out;
}

} // namespace te::markerfree
