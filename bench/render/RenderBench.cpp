// thirdeye-bench-render: what the render path costs at 1920x1080 on this
// machine — background draw per path, texture upload plain vs streaming,
// frame read-back, and frames per second with 1, 10, 100 and 1000 instanced
// objects. Every figure is a median over repeated runs with glFinish() (or a
// read-back) so GPU work is inside the measurement; ratios are against a
// baseline measured in the same run.
//
//   thirdeye-bench-render            # full run
//   thirdeye-bench-render --quick    # a few iterations at 640x360 (CI: checks it runs)
#include <cstdio>
#include <cstring>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <span>
#include <string>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Stats.hpp>
#include <thirdeye/platform/EglContext.hpp>
#include <thirdeye/render/Background.hpp>
#include <thirdeye/render/Framebuffer.hpp>
#include <thirdeye/render/GlState.hpp>
#include <thirdeye/render/Mesh.hpp>
#include <thirdeye/render/Shader.hpp>
#include <thirdeye/render/Texture.hpp>
#include <thirdeye/render/TextureStreamer.hpp>
#include <vector>

namespace {

int g_iterations = 40;

// Median milliseconds of `fn` (each run followed by glFinish), after warm-up.
double medianMs(const std::function<void()>& fn) {
    for (int i = 0; i < 3; ++i) {
        fn();
        te::gl::finish();
    }
    std::vector<double> samples;
    for (int i = 0; i < g_iterations; ++i) {
        const double t0 = te::nowSeconds();
        fn();
        te::gl::finish();
        samples.push_back((te::nowSeconds() - t0) * 1e3);
    }
    return te::percentile(samples, 50);
}

void row(const char* name, double ms, double baseline) {
    std::printf("  %-46s %8.3f ms   %6.2fx\n", name, ms, baseline > 0 ? ms / baseline : 1.0);
}

cv::Mat cameraLikeFrame(cv::Size size) {
    cv::Mat img(size, CV_8UC3);
    cv::randu(img, cv::Scalar::all(0), cv::Scalar::all(255));
    cv::GaussianBlur(img, img, {0, 0}, 3);
    return img;
}

} // namespace

int main(int argc, char** argv) {
    bool quick = false;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--quick") == 0) {
            quick = true;
        } else {
            std::fprintf(stderr, "usage: thirdeye-bench-render [--quick]\n");
            return 2;
        }
    }
    const cv::Size size = quick ? cv::Size(640, 360) : cv::Size(1920, 1080);
    if (quick)
        g_iterations = 3;

    try {
        te::EglContext gl;
        std::printf("thirdeye-bench-render: %dx%d, %s, %s (median of %d)\n", size.width,
                    size.height, gl.info().renderer.c_str(), gl.info().platform.c_str(),
                    g_iterations);
        te::Framebuffer target({.size = size});
        target.bind();
        const cv::Mat bgr = cameraLikeFrame(size);

        // --- background draw, per path --------------------------------------------------------
        std::printf("\nbackground draw (frame already uploaded), baseline = blit 1:1\n");
        te::Background blit({.path = te::BackgroundPath::Blit});
        blit.upload(bgr, te::PixelFormat::BGR);
        const double blitMs = medianMs([&] { blit.draw(size); });
        row("blit 1:1 (CPU-flipped RGBA, plain copy)", blitMs, blitMs);
        for (bool linear : {false, true}) {
            te::Background s({.path = te::BackgroundPath::Shader, .linear = linear});
            s.upload(bgr, te::PixelFormat::BGR);
            row(linear ? "shader, BGR frame, bilinear" : "shader, BGR frame, texelFetch",
                medianMs([&] { s.draw(size); }), blitMs);
        }
        cv::Mat i420, nv21(size.height * 3 / 2, size.width, CV_8UC1);
        cv::cvtColor(bgr, i420, cv::COLOR_BGR2YUV_I420);
        i420.copyTo(nv21); // the layout matches; chroma order does not matter for timing
        for (bool linear : {false, true}) {
            te::Background s({.linear = linear});
            s.upload(nv21, te::PixelFormat::NV21);
            row(linear ? "shader, NV21 (Y + UV) to RGB, bilinear"
                       : "shader, NV21 to RGB, texelFetch",
                medianMs([&] { s.draw(size); }), blitMs);
        }
        {
            cv::Mat mx, my;
            const double f = size.width * 0.8;
            const cv::Mat dist = (cv::Mat_<double>(1, 5) << -0.2, 0.05, 0, 0, 0);
            cv::initUndistortRectifyMap(
                cv::Matx33d(f, 0, size.width / 2.0, 0, f, size.height / 2.0, 0, 0, 1), dist,
                cv::noArray(),
                cv::Matx33d(f, 0, size.width / 2.0, 0, f, size.height / 2.0, 0, 0, 1), size,
                CV_32FC2, mx, my);
            te::Background s({.linear = false});
            s.setUndistortion(mx);
            s.upload(bgr, te::PixelFormat::BGR);
            row("shader, BGR + undistortion map, texelFetch", medianMs([&] { s.draw(size); }),
                blitMs);
        }
        {
            te::Background small({.path = te::BackgroundPath::Blit});
            small.upload(cameraLikeFrame({size.width * 2 / 3, size.height * 2 / 3}),
                         te::PixelFormat::BGR);
            row("blit scaled 2/3 -> full (linear)", medianMs([&] { small.draw(size); }), blitMs);
        }

        // --- uploads ----------------------------------------------------------------------------
        std::printf("\nframe upload, baseline = plain RGBA upload\n");
        cv::Mat rgba, rgbaOut;
        cv::cvtColor(bgr, rgba, cv::COLOR_BGR2RGBA);
        te::Texture rgbaTex(size, te::TextureFormat::RGBA8);
        const double plainMs = medianMs([&] { rgbaTex.upload(rgba); });
        row("plain glTexSubImage2D, RGBA8", plainMs, plainMs);
        te::TextureStreamer streamer;
        row("streaming through 2 PBOs, RGBA8", medianMs([&] { streamer.upload(rgbaTex, rgba); }),
            plainMs);
        te::Texture rgbTex(size, te::TextureFormat::RGB8);
        row("3-channel BGR into an RGB8 texture (avoided)", medianMs([&] { rgbTex.upload(bgr); }),
            plainMs);
        row("CPU cvtColor BGR->RGBA (SIMD) alone",
            medianMs([&] { cv::cvtColor(bgr, rgbaOut, cv::COLOR_BGR2RGBA); }), plainMs);
        {
            te::Background bp({.path = te::BackgroundPath::Blit});
            row("Background::upload BGR, blit path (convert+flip+upload)",
                medianMs([&] { bp.upload(bgr, te::PixelFormat::BGR); }), plainMs);
            te::Background bs({.path = te::BackgroundPath::Blit, .streaming = true});
            row("  the same, streaming", medianMs([&] { bs.upload(bgr, te::PixelFormat::BGR); }),
                plainMs);
            te::Background yuv;
            row("Background::upload NV21 (Y + UV planes)",
                medianMs([&] { yuv.upload(nv21, te::PixelFormat::NV21); }), plainMs);
            te::Background yuvs({.streaming = true});
            row("  the same, streaming",
                medianMs([&] { yuvs.upload(nv21, te::PixelFormat::NV21); }), plainMs);
        }
        std::printf("\nread-back\n");
        cv::Mat readBack;
        const double readMs = medianMs([&] { target.read(readBack); });
        row("Framebuffer::read -> BGR (flip + swizzle)", readMs, plainMs);

        // --- instancing -------------------------------------------------------------------------
        std::printf("\nframe (clear + background + N lit cubes in one instanced draw + finish), "
                    "baseline = 1 object\n");
        te::Shader lit = te::Shader::load("model.vert", "model.frag");
        te::Mesh cube(te::MeshData::cube(1.0f));
        te::gl::setDepthTest(true);
        te::gl::setCull(te::gl::Cull::Back); // closed meshes, as an app would draw them
        const float aspect = static_cast<float>(size.width) / size.height;
        auto setUp = [&] {
            lit.use();
            lit.set("uProjection", glm::perspective(glm::radians(40.f), aspect, 0.1f, 10.f));
            lit.set("uView", glm::translate(glm::mat4(1), {0, 0, -1.3f}));
            lit.set("uModel", glm::mat4(1));
            lit.set("uLightDirection", glm::normalize(glm::vec3(-0.4f, 0.6f, 0.7f)));
            lit.set("uLightColor", glm::vec3(0.9f));
            lit.set("uAmbient", glm::vec3(0.2f));
            lit.set("uDiffuse", glm::vec4(0.8f, 0.6f, 0.3f, 1));
            lit.set("uSpecular", glm::vec3(0.2f));
            lit.set("uShininess", 32.0f);
            lit.set("uUseTexture", false);
        };
        // Marker-sized objects (2 cm) on a 40 x 25 grid filling the view, so
        // every count draws objects of the same size.
        std::vector<glm::mat4> grid;
        for (int i = 0; i < 1000; ++i) {
            const float x = (static_cast<float>(i % 40) + 0.5f) / 40.f - 0.5f;
            const float y = (static_cast<float>(i / 40) + 0.5f) / 25.f - 0.5f;
            grid.push_back(glm::scale(
                glm::rotate(glm::translate(glm::mat4(1), {x * 1.5f, y * 0.9f, 0}),
                            0.7f + 0.01f * static_cast<float>(i), glm::vec3(0.3f, 1, 0.2f)),
                glm::vec3(0.02f)));
        }
        double base = 0;
        for (int n : {1, 10, 100, 1000}) {
            cube.setInstances(std::span<const glm::mat4>(grid.data(), static_cast<std::size_t>(n)));
            const double ms = medianMs([&] {
                te::gl::clear({0, 0, 0, 1});
                blit.draw(size);
                setUp();
                cube.drawInstanced();
            });
            if (n == 1)
                base = ms;
            char name[64];
            std::snprintf(name, sizeof name, "%4d objects, instanced", n);
            std::printf("  %-46s %8.3f ms   %6.1f fps   %5.2fx the fps of 1\n", name, ms, 1e3 / ms,
                        base / ms);
        }
        const double separate = medianMs([&] {
            te::gl::clear({0, 0, 0, 1});
            blit.draw(size);
            setUp();
            for (const auto& m : grid) {
                lit.set("uModel", m);
                cube.draw();
            }
        });
        std::printf("  %-46s %8.3f ms   %6.1f fps   %5.2fx the fps of 1\n",
                    "1000 objects, 1000 separate draws", separate, 1e3 / separate, base / separate);
        te::gl::setDepthTest(false);
        te::gl::setCull(te::gl::Cull::None);
        return 0;
    } catch (const te::Error& e) {
        std::fprintf(stderr, "thirdeye-bench-render: %s\n", e.what());
        return 1;
    }
}
