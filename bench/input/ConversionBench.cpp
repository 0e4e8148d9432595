// NV21 -> RGBA / RGB / GRAY at 1920x1080: ms per frame (median) for the
// scalar reference, the fast single-thread path (AVX2 and portable), the
// parallel converter and OpenCV's cvtColor, next to a memcpy of the output
// size measured in the same run. `--quick` for a short run (the CTest check).
// `--cpu` times the single-thread paths in thread CPU time instead of wall
// time, which a machine shared with other work disturbs much less (the
// multi-threaded columns are then n/a).
#include <cstdio>
#include <cstring>
#include <ctime>
#include <functional>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <thirdeye/core/Stats.hpp>
#include <thirdeye/input/ParallelConverter.hpp>
#include <thirdeye/input/PixelConversion.hpp>
#include <thread>
#include <vector>

namespace {

bool g_cpuTime = false;

double seconds() {
    if (!g_cpuTime)
        return te::nowSeconds();
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

double medianMs(int runs, const std::function<void()>& fn) {
    fn(); // warm caches and buffers
    std::vector<double> ms;
    for (int i = 0; i < runs; ++i) {
        const double t = seconds();
        fn();
        ms.push_back(1e3 * (seconds() - t));
    }
    return te::percentile(ms, 50);
}

} // namespace

int main(int argc, char** argv) {
    bool quick = false;
    for (int i = 1; i < argc; ++i) {
        if (std::string(argv[i]) == "--quick")
            quick = true;
        else if (std::string(argv[i]) == "--cpu")
            g_cpuTime = true;
        else {
            std::fprintf(stderr, "usage: %s [--quick] [--cpu]\n", argv[0]);
            return 2;
        }
    }
    const int runs = quick ? 3 : 200;
    const int slowRuns = quick ? 1 : 9;
    const cv::Size size(1920, 1080);
    te::Frame src = te::makeFrame(te::PixelFormat::NV21, size);
    cv::RNG(1).fill(src.pixels, cv::RNG::UNIFORM, 0, 256);
    const int hw = std::max(1, int(std::thread::hardware_concurrency()));
    te::ParallelConverter parallel(hw);
    const int cvThreads = cv::getNumThreads();

    std::printf("NV21 1920x1080 -> X, ms per frame (median of %d runs; reference: %d), %s\n", runs,
                slowRuns, g_cpuTime ? "thread CPU time" : "wall time");
    std::printf("fast path on this CPU: %s; parallel: %d threads; OpenCV threads: %d\n",
                te::conversionBackend(), hw, cvThreads);
    std::printf("fast = the best kernel this CPU has; avx2 / portable = forced (n/a: not on this "
                "CPU); parallel = fast on %d threads\n",
                hw);
    std::printf("%-5s %8s %9s %8s %8s %9s %9s %8s %8s\n", "to", "memcpy", "reference", "fast",
                "avx2", "portable", "parallel", "cv 1thr", "cv");

    struct Target {
        const char* name;
        te::PixelFormat format;
        int code;
    };
    for (const Target& t : {Target{"rgba", te::PixelFormat::RGBA, cv::COLOR_YUV2RGBA_NV21},
                            Target{"rgb", te::PixelFormat::RGB, cv::COLOR_YUV2RGB_NV21},
                            Target{"gray", te::PixelFormat::GRAY, cv::COLOR_YUV2GRAY_NV21}}) {
        te::Frame dst;
        te::convertFrame(src, t.format, dst);
        const std::size_t bytes = dst.pixels.total() * dst.pixels.elemSize();
        std::vector<unsigned char> a(bytes, 1), b(bytes);
        const double mcp = medianMs(runs, [&] { std::memcpy(b.data(), a.data(), bytes); });
        const double ref =
            medianMs(slowRuns, [&] { te::convertFrameReference(src, t.format, dst); });
        const double fast = medianMs(runs, [&] { te::convertFrame(src, t.format, dst); });
        using K = te::detail::ConversionKernel;
        auto with = [&](K k) {
            if (!te::detail::conversionKernelAvailable(k))
                return -1.0;
            const K was = te::detail::setConversionKernel(k);
            const double ms = medianMs(runs, [&] { te::convertFrame(src, t.format, dst); });
            te::detail::setConversionKernel(was);
            return ms;
        };
        const double avx2 = with(K::Avx2);
        const double portable = with(K::Portable);
        const double par =
            g_cpuTime ? -1 : medianMs(runs, [&] { parallel.convert(src, t.format, dst); });
        cv::Mat out;
        cv::setNumThreads(1);
        const double cv1 = medianMs(runs, [&] { cv::cvtColor(src.pixels, out, t.code); });
        cv::setNumThreads(cvThreads);
        const double cvn =
            g_cpuTime ? -1 : medianMs(runs, [&] { cv::cvtColor(src.pixels, out, t.code); });
        auto ms = [](double v) {
            char b[32];
            std::snprintf(b, sizeof b, v < 0 ? "n/a" : "%.3f", v);
            return std::string(b);
        };
        auto ratio = [&](double v) {
            char b[32];
            std::snprintf(b, sizeof b, v < 0 ? "n/a" : "%.2fx", v / mcp);
            return std::string(b);
        };
        std::printf("%-5s %8.3f %9.2f %8.3f %8s %9.3f %9s %8.3f %8s  ms\n", t.name, mcp, ref, fast,
                    ms(avx2).c_str(), portable, ms(par).c_str(), cv1, ms(cvn).c_str());
        std::printf("%-5s %8s %9s %8s %8s %9s %9s %8s %8s  / memcpy\n", "", "1x",
                    ratio(ref).c_str(), ratio(fast).c_str(), ratio(avx2).c_str(),
                    ratio(portable).c_str(), ratio(par).c_str(), ratio(cv1).c_str(),
                    ratio(cvn).c_str());
    }
    return 0;
}
