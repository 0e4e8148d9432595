// Pins the synthetic scene's output bytes: a few frames of every trajectory
// mode and of every degradation, on both render paths (pinhole homography
// and lens-distorted ray maps), hashed and compared with hashes recorded
// from the renderer as it was before SyntheticScene.cpp was split into
// trajectory, degradations and marker rasteriser. A refactoring of the
// scene must leave them all unchanged; a change that is meant to alter the
// frames updates them here, in the same commit, and says why.
//
// OpenCV picks SIMD paths by CPU at run time, and some differ in the last
// bit (the distorted and defocused frames here change with AVX2 on or off), so the frames are
// hashed with OpenCV's dispatched optimisations off: the same bytes on every x86-64 CPU. The hashes
// still depend on the Debian OpenCV and libjpeg that scripts/install-deps installs; after an
// upgrade of those, check the frames with the other SyntheticScene tests before recording new
// values.
#include <cstdint>
#include <cstdio>
#include <gtest/gtest.h>
#include <opencv2/core/utility.hpp>
#include <string>
#include <thirdeye/input/SyntheticScene.hpp>
#include <vector>

namespace {

/// FNV-1a, 64 bits: small, fixed, and enough to tell frames apart.
struct Fnv {
    std::uint64_t h = 0xcbf29ce484222325ull;
    void add(const void* data, std::size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < n; ++i)
            h = (h ^ p[i]) * 0x100000001b3ull;
    }
    std::string hex() const {
        char s[17];
        std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(h));
        return s;
    }
};

/// Hash of a frame's pixels, its camera pose and its ground-truth corners.
std::string frameHash(te::SyntheticScene& scene, std::int64_t index) {
    te::Frame f;
    scene.render(index, f);
    Fnv h;
    const cv::Mat& px = f.pixels;
    for (int y = 0; y < px.rows; ++y)
        h.add(px.ptr(y), px.cols * px.elemSize());
    const cv::Matx44d pose = scene.cameraPose(index);
    h.add(pose.val, sizeof pose.val);
    if (f.truth)
        for (const auto& m : f.truth->markers)
            h.add(m.corners.data(), sizeof(m.corners[0]) * m.corners.size());
    return h.hex();
}

te::SyntheticOptions base() {
    te::SyntheticOptions o;
    o.size = {320, 240};
    o.seed = 7;
    o.degrade.noise = 0;
    o.degrade.gradient = 0;
    o.degrade.exposure = 0;
    o.degrade.motionBlur = 0;
    o.degrade.defocus = 0;
    o.degrade.jpegQuality = 0;
    return o;
}

struct Case {
    const char* name;
    te::SyntheticOptions options;
    std::vector<std::int64_t> frames;
    std::vector<std::string> expected; // one per frame
};

std::vector<Case> cases() {
    std::vector<Case> c;
    {
        // Static pinhole view of the wood table, noise and lighting gradient.
        auto o = base();
        o.trajectory.mode = te::SyntheticTrajectory::Mode::Static;
        o.trajectory.distance = 0.3;
        o.trajectory.elevation = 60;
        o.trajectory.roll = 12;
        o.degrade.noise = 2.5;
        o.degrade.gradient = 0.3;
        o.degrade.gradientAngle = 40;
        c.push_back({"static-noise-gradient", o, {0, 3}, {"3fe9c3260611e2e3", "76ff68560f967228"}});
    }
    {
        // Orbit through a distorting lens (ray maps), plain table, defocus
        // and exposure, 3x3 supersampling.
        auto o = base();
        o.trajectory.mode = te::SyntheticTrajectory::Mode::Orbit;
        o.trajectory.distance = 0.35;
        o.trajectory.period = 40;
        o.texture = te::SyntheticOptions::Texture::Plain;
        o.distortion = {-0.25, 0.07, 0.001, -0.001, 0};
        o.supersample = 3;
        o.degrade.defocus = 1.3;
        o.degrade.exposure = -0.4;
        c.push_back({"orbit-distorted-defocus-exposure",
                     o,
                     {0, 11, 27},
                     {"5b11b2f63ec11e21", "1ef2f30010e48cd5", "778d551c60a73f24"}});
    }
    {
        // Sweep over four placed markers: motion blur, noise and a JPEG
        // round trip, no supersampling.
        auto o = base();
        o.trajectory.mode = te::SyntheticTrajectory::Mode::Sweep;
        o.ids = {4, 9, 30, 77};
        o.layout = te::SyntheticOptions::Layout::Positions;
        o.positions = {-0.2, 0.1, 15, 0.15, 0.12, -40, -0.1, -0.15, 90, 0.2, -0.1, 0};
        o.supersample = 1;
        o.degrade.motionBlur = 4.5;
        o.degrade.motionBlurAngle = 25;
        o.degrade.noise = 1.5;
        o.degrade.jpegQuality = 70;
        c.push_back(
            {"sweep-blur-jpeg",
             o,
             {0, 1, 2, 3},
             {"a6216dba53d258b3", "2526e7b3374290ea", "cdf8d072612fc776", "32c7f1efd1864791"}});
    }
    {
        // Sweep through a distorting lens (rays interpolated for the
        // poses), grid of markers, every lighting degradation at once.
        auto o = base();
        o.trajectory.mode = te::SyntheticTrajectory::Mode::Sweep;
        o.trajectory.angleMin = 30;
        o.trajectory.angleMax = 70;
        o.ids = {1, 2, 3};
        o.columns = 3;
        o.distortion = {-0.1, 0.02, 0, 0, 0};
        o.degrade.noise = 3;
        o.degrade.gradient = 0.2;
        o.degrade.exposure = 0.5;
        o.degrade.motionBlur = 2;
        o.degrade.defocus = 0.8;
        o.degrade.jpegQuality = 90;
        c.push_back({"sweep-distorted-all", o, {5, 6}, {"7f14d1da7efef3b5", "647c22bdce6bf75f"}});
    }
    return c;
}

/// Turns OpenCV's CPU-dispatched code paths off for its lifetime.
struct BaselineOpenCv {
    bool was = cv::useOptimized();
    BaselineOpenCv() { cv::setUseOptimized(false); }
    ~BaselineOpenCv() { cv::setUseOptimized(was); }
};

TEST(SyntheticFrameHash, FramesAreUnchanged) {
#if defined(__EMSCRIPTEN__)
    // The hashes are the desktop's bytes (glibc's libm, Debian's OpenCV and
    // libjpeg); the browser build's musl libm and its own OpenCV differ in
    // last bits. SyntheticSceneTest checks the web frames' geometry.
    GTEST_SKIP() << "frame hashes are recorded for the x86-64 desktop build";
#endif
    const BaselineOpenCv baseline;
    for (const Case& c : cases()) {
        te::SyntheticScene scene(c.options);
        for (std::size_t i = 0; i < c.frames.size(); ++i) {
            const std::string h = frameHash(scene, c.frames[i]);
            std::printf("%s frame %lld: %s\n", c.name, static_cast<long long>(c.frames[i]),
                        h.c_str());
            if (i < c.expected.size())
                EXPECT_EQ(h, c.expected[i]) << c.name << " frame " << c.frames[i];
            else
                ADD_FAILURE() << c.name << " frame " << c.frames[i] << ": no expected hash";
        }
    }
}

} // namespace
