// te_check_outputs: reads back what a `thirdeye run` wrote, for the e2e
// scripts (expect-run.sh). A file that exists is not yet a result: every PNG
// must decode (a truncated one does not), have the frame size and not be
// blank; every video must open and decode exactly the expected number of
// frames of that size; when a run wrote one video and a still of its last
// frame, the two must show the same picture (up to the video codec's loss).
//
//   te_check_outputs DIR --size 320x240 --images 1 --video-frames 4
//
// Prints what it checked; exits non-zero with "FAIL: ..." on the first problem.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

int fail(const std::string& why) {
    std::printf("FAIL: %s\n", why.c_str());
    return 1;
}

std::string sizeText(cv::Size s) {
    return std::to_string(s.width) + "x" + std::to_string(s.height);
}

// A uniform frame (a blank render) has no spread; a rendered scene has plenty.
double spread(const cv::Mat& bgr) {
    cv::Mat grey;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    cv::Scalar mean, dev;
    cv::meanStdDev(grey, mean, dev);
    return dev[0];
}

constexpr double kMinSpread = 8.0;     // grey levels
constexpr double kMinStillPsnr = 28.0; // dB, still vs the video's last frame (mp4v)

} // namespace

int main(int argc, char** argv) {
    if (argc < 2)
        return fail("usage: te_check_outputs DIR [--size WxH] [--images N] [--video-frames N]");
    const fs::path dir = argv[1];
    cv::Size size;
    int images = -1, videoFrames = -1;
    for (int i = 2; i + 1 < argc; i += 2) {
        const std::string key = argv[i], value = argv[i + 1];
        if (key == "--size") {
            if (std::sscanf(value.c_str(), "%dx%d", &size.width, &size.height) != 2)
                return fail("--size: '" + value + "' is not WxH");
        } else if (key == "--images") {
            images = std::stoi(value);
        } else if (key == "--video-frames") {
            videoFrames = std::stoi(value);
        } else {
            return fail("unknown option " + key);
        }
    }

    std::vector<fs::path> pngs, videos;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        if (!e.is_regular_file())
            continue;
        const std::string ext = e.path().extension().string();
        if (ext == ".png")
            pngs.push_back(e.path());
        else if (ext == ".mp4" || ext == ".avi" || ext == ".mkv")
            videos.push_back(e.path());
    }
    std::sort(pngs.begin(), pngs.end());
    if (images >= 0 && static_cast<int>(pngs.size()) != images)
        return fail("expected " + std::to_string(images) + " PNG files in " + dir.string() +
                    ", found " + std::to_string(pngs.size()));
    if (videoFrames >= 0 && videos.size() != 1)
        return fail("expected one video in " + dir.string() + ", found " +
                    std::to_string(videos.size()));
    if (videoFrames < 0 && !videos.empty())
        return fail("unexpected video " + videos[0].string());

    cv::Mat still;
    for (const fs::path& p : pngs) {
        const cv::Mat img = cv::imread(p.string(), cv::IMREAD_COLOR);
        if (img.empty())
            return fail(p.string() + " does not decode (truncated or not a PNG)");
        if (size.width > 0 && img.size() != size)
            return fail(p.string() + " is " + sizeText(img.size()) + ", expected " +
                        sizeText(size));
        const double s = spread(img);
        if (s < kMinSpread)
            return fail(p.string() + " looks blank (grey-level spread " + std::to_string(s) + ")");
        std::printf("decoded %s: %s, grey-level spread %.1f\n", p.string().c_str(),
                    sizeText(img.size()).c_str(), s);
        still = img;
    }

    for (const fs::path& v : videos) {
        cv::VideoCapture cap(v.string());
        if (!cap.isOpened())
            return fail(v.string() + " does not open");
        int n = 0;
        cv::Mat frame, last;
        while (cap.read(frame)) {
            if (size.width > 0 && frame.size() != size)
                return fail(v.string() + " frame " + std::to_string(n) + " is " +
                            sizeText(frame.size()) + ", expected " + sizeText(size));
            last = frame.clone();
            ++n;
        }
        std::printf("decoded %s: %d frames\n", v.string().c_str(), n);
        if (n != videoFrames)
            return fail(v.string() + " has " + std::to_string(n) + " frames, expected " +
                        std::to_string(videoFrames));
        if (spread(last) < kMinSpread)
            return fail(v.string() + ": the last frame looks blank");
        // A still beside a video is the run's last frame.
        if (pngs.size() == 1) {
            const double psnr = cv::PSNR(still, last);
            std::printf("still %s vs the video's last frame: PSNR %.1f dB\n",
                        pngs[0].string().c_str(), psnr);
            if (psnr < kMinStillPsnr)
                return fail("the still is not the video's last frame (PSNR " +
                            std::to_string(psnr) + " dB < " + std::to_string(kMinStillPsnr) + ")");
        }
    }
    std::printf("ok: %zu PNG file(s), %zu video(s) read back\n", pngs.size(), videos.size());
    return 0;
}
