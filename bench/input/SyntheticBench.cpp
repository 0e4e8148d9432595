// Rendering cost of the synthetic scene at 1920x1080: ms per frame (median)
// per stage, with the default degradations, with none, and with all of them.
// `--quick` for a short run (the CTest check); `--save FILE` also writes the
// README picture (frame 40 of a four-marker orbit, 1920x1080 rendered,
// shown at 960x540): how docs/images/synthetic-frame.png was made.
#include <cstdio>
#include <ctime>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <thirdeye/core/Stats.hpp>
#include <thirdeye/input/SyntheticScene.hpp>
#include <vector>

int main(int argc, char** argv) {
    bool quick = false;
    std::string save;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--quick") {
            quick = true;
        } else if (a == "--save" && i + 1 < argc) {
            save = argv[++i];
        } else {
            std::fprintf(stderr, "usage: %s [--quick] [--save FILE]\n", argv[0]);
            return 2;
        }
    }
    if (!save.empty()) {
        te::SyntheticOptions o;
        o.ids = {0, 1, 2, 3};
        o.degrade.jpegQuality = 80;
        te::SyntheticScene scene(o);
        te::Frame f;
        scene.render(40, f);
        cv::Mat small;
        cv::resize(f.pixels, small, {960, 540}, 0, 0, cv::INTER_AREA);
        if (!cv::imwrite(save, small, {cv::IMWRITE_PNG_COMPRESSION, 9})) {
            std::fprintf(stderr, "cannot write %s\n", save.c_str());
            return 1;
        }
        std::printf("wrote %s\n", save.c_str());
    }
    const int frames = quick ? 3 : 60;
    struct Case {
        const char* name;
        te::SyntheticOptions options;
    };
    std::vector<Case> cases;
    cases.push_back({"default (noise 2, gradient 0.25)", {}});
    te::SyntheticOptions clean;
    clean.degrade.noise = 0;
    clean.degrade.gradient = 0;
    cases.push_back({"no degradations", clean});
    te::SyntheticOptions all;
    all.distortion = {-0.2, 0.05, 0.001, 0.001, 0};
    all.degrade.motionBlur = 4;
    all.degrade.defocus = 1.5;
    all.degrade.exposure = 0.3;
    all.degrade.jpegQuality = 85;
    cases.push_back({"all (distortion, blur, defocus, jpeg 85)", all});
    te::SyntheticOptions sweep = clean;
    sweep.trajectory.mode = te::SyntheticTrajectory::Mode::Sweep;
    sweep.ids = {0};
    cases.push_back({"sweep, one marker, clean", sweep});
    te::SyntheticOptions nv21;
    nv21.pixelFormat = te::PixelFormat::NV21;
    cases.push_back({"default, NV21 output", nv21});

    std::printf("synthetic 1920x1080, ms per frame (median of %d frames); wall time per stage, "
                "and the process CPU time per frame (all threads; what load on a shared machine "
                "does not inflate)\n",
                frames);
    std::printf("%-42s %8s %8s %8s %8s %8s %8s %8s\n", "case", "setup", "table", "markers",
                "degrade", "output", "total", "cpu");
    for (auto& c : cases) {
        const double t0 = te::nowSeconds();
        te::SyntheticScene scene(c.options);
        const double setup = 1e3 * (te::nowSeconds() - t0);
        te::Frame f;
        scene.render(0, f); // builds the marker bitmaps it needs
        std::vector<double> table, markers, degrade, output, total, cpu;
        for (int i = 1; i <= frames; ++i) {
            const std::clock_t c0 = std::clock();
            scene.render(i, f);
            cpu.push_back(1e3 * double(std::clock() - c0) / CLOCKS_PER_SEC);
            const auto t = scene.lastTimings();
            table.push_back(t.table);
            markers.push_back(t.markers);
            degrade.push_back(t.degrade);
            output.push_back(t.output);
            total.push_back(t.total);
        }
        std::printf("%-42s %8.1f %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f\n", c.name, setup,
                    te::percentile(table, 50), te::percentile(markers, 50),
                    te::percentile(degrade, 50), te::percentile(output, 50),
                    te::percentile(total, 50), te::percentile(cpu, 50));
    }
    return 0;
}
