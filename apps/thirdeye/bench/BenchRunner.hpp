// BenchRunner: runs `thirdeye bench` — each case for each object count
// (the streaming case sequential and pipelined), the colour-conversion and
// tracking comparisons — and returns every figure as one JSON document
// (docs/benchmarks.md describes its fields). Warm-up frames are excluded;
// each run measures a fixed number of frames or a fixed duration.
#pragma once

#include <bench/BenchApp.hpp>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <opencv2/core/types.hpp>
#include <string>
#include <vector>

namespace te::bench {

struct BenchOptions {
    std::vector<BenchCase> cases{BenchCase::Still, BenchCase::Tracking, BenchCase::Streaming};
    std::vector<int> objects{1, 10, 100, 1000};
    int frames = 60;    // measured frames per run (a cap when seconds > 0; 0: no cap)
    double seconds = 0; // > 0: measure each run for this long
    int warmup = 5;     // frames run before measuring, excluded
    cv::Size size{1920, 1080};
    bool headless = true;
    bool pipeline = true;      // the streaming case also pipelined (app.pipeline)
    bool conversion = true;    // colour-conversion comparison
    bool tracking = true;      // tracking backends against detectMarkers
    int comparisonFrames = 24; // frames (iterations) of each comparison
    std::vector<std::filesystem::path> configFiles; // .plf files, merged in order
    std::vector<std::string> overrides;             // --set k=v, after the files
    bool quick = false;                             // recorded in the results
    /// Called after every frame: overall fraction done and what runs.
    std::function<void(double fraction, const std::string& what)> progress;
};

/// Runs everything `options` asks for. Throws te::Error (bad configuration,
/// no GL, an input that fails).
nlohmann::json runBenchmark(const BenchOptions& options);

/// Colour conversion of one 4:2:0 frame: scalar reference, fast single
/// thread, ParallelConverter, cv::cvtColor, and the GPU shader path
/// (upload of the planes plus the converting draw). Needs no context; makes
/// its own headless one for the GPU row.
nlohmann::json conversionBenchmark(cv::Size size, int iterations);

/// Tracking backends and settings against OpenCV's default
/// cv::aruco::detectMarkers (+ one IPPE pose per marker), interleaved frame
/// by frame on the same synthetic frames, ratios from the same run.
nlohmann::json trackingBenchmark(cv::Size size, int frames);

} // namespace te::bench
