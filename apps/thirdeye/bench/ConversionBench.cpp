// Colour conversion of one NV21 frame (what Android-style cameras deliver)
// to RGBA (what the background uploads), each path timed the same way.
#include <bench/BenchRunner.hpp>
#include <functional>
#include <opencv2/imgproc.hpp>
#include <thirdeye/core/Stats.hpp>
#include <thirdeye/input/ParallelConverter.hpp>
#include <thirdeye/input/PixelConversion.hpp>
#include <thirdeye/platform/EglContext.hpp>
#include <thirdeye/render/Background.hpp>
#include <thirdeye/render/Framebuffer.hpp>
#include <thirdeye/render/GlState.hpp>
#include <vector>

namespace te::bench {

namespace {

struct Timing {
    double median = 0, p95 = 0;
};

// After two warm-up calls, `iterations` timed ones.
Timing time(int iterations, const std::function<void()>& fn) {
    fn();
    fn();
    std::vector<double> ms;
    for (int i = 0; i < iterations; ++i) {
        const double t0 = nowSeconds();
        fn();
        ms.push_back((nowSeconds() - t0) * 1e3);
    }
    return {percentile(ms, 50), percentile(ms, 95)};
}

// A camera-like picture: smooth noise, so no path profits from flat areas.
Frame cameraLikeNv21(cv::Size size) {
    cv::Mat bgr(size, CV_8UC3);
    cv::randu(bgr, cv::Scalar::all(0), cv::Scalar::all(255));
    cv::GaussianBlur(bgr, bgr, {0, 0}, 3);
    Frame src;
    src.pixels = bgr;
    src.format = PixelFormat::BGR;
    src.size = size;
    Frame nv21;
    convertFrame(src, PixelFormat::NV21, nv21);
    return nv21;
}

} // namespace

nlohmann::json conversionBenchmark(cv::Size size, int iterations) {
    size.width &= ~1; // 4:2:0 needs even sizes
    size.height &= ~1;
    const Frame nv21 = cameraLikeNv21(size);
    Frame out;
    cv::Mat cvOut;
    ParallelConverter parallel;
    struct Row {
        std::string name;
        Timing t;
    };
    std::vector<Row> rows;
    rows.push_back({"scalar reference (convertFrameReference)",
                    time(std::max(1, iterations / 4),
                         [&] { convertFrameReference(nv21, PixelFormat::RGBA, out); })});
    rows.push_back({std::string("fast, one thread (convertFrame, ") + conversionBackend() + ")",
                    time(iterations, [&] { convertFrame(nv21, PixelFormat::RGBA, out); })});
    rows.push_back(
        {"multi-threaded (ParallelConverter, " + std::to_string(parallel.threads()) + " threads)",
         time(iterations, [&] { parallel.convert(nv21, PixelFormat::RGBA, out); })});
    rows.push_back({"OpenCV cv::cvtColor(COLOR_YUV2RGBA_NV21)", time(iterations, [&] {
                        cv::cvtColor(nv21.pixels, cvOut, cv::COLOR_YUV2RGBA_NV21);
                    })});
    {
        // The GPU path converts while drawing: upload the planes, draw, finish.
        EglContext gl;
        Framebuffer target({.size = size});
        target.bind();
        Background shader({.path = BackgroundPath::Shader, .linear = false});
        rows.push_back({"GPU shader (upload Y + UV planes, convert in the background draw; " +
                            gl.info().renderer + ")",
                        time(iterations, [&] {
                            shader.upload(nv21);
                            shader.draw(size);
                            gl::finish();
                        })});
    }
    nlohmann::json results = nlohmann::json::array();
    const double scalar = rows.front().t.median;
    for (const Row& r : rows)
        results.push_back({{"name", r.name},
                           {"median_ms", r.t.median},
                           {"p95_ms", r.t.p95},
                           {"speedup_vs_scalar", r.t.median > 0 ? scalar / r.t.median : 0.0}});
    return {{"from", "nv21"},
            {"to", "rgba"},
            {"size", {size.width, size.height}},
            {"iterations", iterations},
            {"results", results}};
}

} // namespace te::bench
