// The `input` configuration group: declared defaults, the thesis's Program 6,
// overrides, validation messages, and the factory choosing a source.
#include <SharedData.hpp>
#include <filesystem>
#include <functional>
#include <gtest/gtest.h>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/core/Error.hpp>
#if !defined(__EMSCRIPTEN__)
#include <thirdeye/input/CameraSource.hpp>
#endif
#include <thirdeye/input/ImageListSource.hpp>
#include <thirdeye/input/InputOptions.hpp>
#include <thirdeye/input/PrefetchSource.hpp>
#include <thirdeye/input/SyntheticSource.hpp>

namespace {

te::Schema inputSchema() {
    te::Schema s;
    te::declareInputParameters(s);
    return s;
}

te::ParameterList configure(const std::string& text,
                            const std::vector<std::string>& overrides = {}) {
    te::ParameterList pl = te::ParameterList::fromString(text, "test.plf");
    for (const auto& o : overrides)
        pl.applyOverride(o);
    const te::Schema s = inputSchema();
    s.validate(pl);
    s.applyDefaults(pl);
    return pl;
}

std::string errorOf(const std::function<void()>& fn) {
    try {
        fn();
    } catch (const te::Error& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(InputOptions, DefaultsMatchTheOptionsStructs) {
    const te::InputOptions o = te::inputOptions(configure(""));
    const te::InputOptions d;
    EXPECT_EQ(o.mode, te::InputOptions::Mode::Synthetic);
    EXPECT_EQ(o.size, d.size);
    EXPECT_EQ(o.fps, d.fps);
    EXPECT_EQ(o.loop, d.loop);
    EXPECT_EQ(o.onError, te::OnError::Error);
    EXPECT_EQ(o.pixelFormat, te::PixelFormat::BGR);
    EXPECT_EQ(o.cameraTimeout, d.cameraTimeout);
    const te::SyntheticOptions& s = o.synthetic;
    const te::SyntheticOptions& ds = d.synthetic;
    EXPECT_EQ(s.ids, ds.ids);
    EXPECT_EQ(s.dictionary, ds.dictionary);
    EXPECT_EQ(s.markerSize, ds.markerSize);
    EXPECT_EQ(s.quietZone, ds.quietZone);
    EXPECT_EQ(s.seed, ds.seed);
    EXPECT_EQ(s.trajectory.mode, ds.trajectory.mode);
    EXPECT_EQ(s.trajectory.distance, ds.trajectory.distance);
    EXPECT_EQ(s.trajectory.angleMin, ds.trajectory.angleMin);
    EXPECT_EQ(s.trajectory.widthMax, ds.trajectory.widthMax);
    EXPECT_EQ(s.trajectory.period, ds.trajectory.period);
    EXPECT_EQ(s.degrade.noise, ds.degrade.noise);
    EXPECT_EQ(s.degrade.gradient, ds.degrade.gradient);
    EXPECT_EQ(s.degrade.jpegQuality, ds.degrade.jpegQuality);
    EXPECT_EQ(s.supersample, ds.supersample);
    EXPECT_TRUE(s.distortion.empty());
}

TEST(InputOptions, ReadsTheThesisProgram6) {
    const te::InputOptions o = te::inputOptions(configure(R"(
input = {
    mode = camera;
    cameraindex = 0;
    size = { width = 1920; height = 1080; }
    videofile = video_fhd_01.mp4;
    imagelist = an_image.jpg, image_hd.png, image_fhd.jpg;
}
)"));
    EXPECT_EQ(o.mode, te::InputOptions::Mode::Camera);
    EXPECT_EQ(o.cameraIndex, 0);
    EXPECT_EQ(o.size, cv::Size(1920, 1080));
    EXPECT_EQ(o.videoFile, "video_fhd_01.mp4");
    EXPECT_EQ(o.imageList,
              (std::vector<std::string>{"an_image.jpg", "image_hd.png", "image_fhd.jpg"}));
}

TEST(InputOptions, SyntheticSceneSettings) {
    const te::InputOptions o = te::inputOptions(configure(R"(
input = {
    size = { width = 1280; height = 720; }
    pixelformat = nv21;
    onerror = skip;
    synthetic = {
        seed = 7; frames = 50; ids = 3, 4, 5; dictionary = DICT_4X4_50; markersize = 0.08;
        layout = positions; positions = 0, 0, 0, 0.15, 0, 45, -0.15, 0, 90;
        camera = { fov = 70; distortion = -0.2, 0.05, 0, 0, 0.01; }
        trajectory = { mode = sweep; anglemin = 20; anglemax = 50; widthmin = 80; widthmax = 300; }
        degrade = { noise = 0; motionblur = 3.5; jpegquality = 70; }
    }
}
)"));
    EXPECT_EQ(o.pixelFormat, te::PixelFormat::NV21);
    EXPECT_EQ(o.onError, te::OnError::Skip);
    EXPECT_EQ(o.syntheticFrames, 50);
    const te::SyntheticOptions& s = o.synthetic;
    EXPECT_EQ(s.size, cv::Size(1280, 720));
    EXPECT_EQ(s.pixelFormat, te::PixelFormat::NV21);
    EXPECT_EQ(s.seed, 7u);
    EXPECT_EQ(s.ids, (std::vector<int>{3, 4, 5}));
    EXPECT_EQ(s.dictionary, "DICT_4X4_50");
    EXPECT_EQ(s.markerSize, 0.08);
    EXPECT_EQ(s.layout, te::SyntheticOptions::Layout::Positions);
    EXPECT_EQ(s.positions.size(), 9u);
    EXPECT_EQ(s.fov, 70);
    EXPECT_EQ(s.distortion, (std::vector<double>{-0.2, 0.05, 0, 0, 0.01}));
    EXPECT_EQ(s.trajectory.mode, te::SyntheticTrajectory::Mode::Sweep);
    EXPECT_EQ(s.trajectory.angleMin, 20);
    EXPECT_EQ(s.trajectory.widthMax, 300);
    EXPECT_EQ(s.degrade.noise, 0);
    EXPECT_EQ(s.degrade.motionBlur, 3.5);
    EXPECT_EQ(s.degrade.jpegQuality, 70);
    // And the factory builds that scene.
    auto source = te::makeFrameSource(o);
    te::Frame f;
    ASSERT_TRUE(source->read(f));
    EXPECT_EQ(f.format, te::PixelFormat::NV21);
    EXPECT_EQ(f.truth->markers.size(), 3u);
    EXPECT_EQ(source->info().frameCount, 50);
}

TEST(InputOptions, UnknownPixelFormatIsRejectedWithTheChoices) {
    const std::string e = errorOf([] { configure("", {"input.pixelformat=nv42"}); });
    EXPECT_NE(e.find("input.pixelformat"), std::string::npos) << e;
    EXPECT_NE(e.find("nv42"), std::string::npos) << e;
    EXPECT_NE(e.find("nv21"), std::string::npos) << e;
}

TEST(InputOptions, BadValuesAreRejectedNamingTheKey) {
    std::string e = errorOf([] { configure("input = { mode = webcam; }"); });
    EXPECT_NE(e.find("test.plf:1"), std::string::npos) << e;
    EXPECT_NE(e.find("input.mode"), std::string::npos) << e;
    e = errorOf(
        [] { configure("input = { synthetic = { camera = { distortion = 0.1, 0.2; } } }"); });
    EXPECT_NE(e.find("input.synthetic.camera.distortion"), std::string::npos) << e;
    EXPECT_NE(e.find("needs 4, 5 or 8 coefficients, got 2"), std::string::npos) << e;
    e = errorOf([] { configure("", {"input.synthetic.dictionary=DICT_3X3"}); });
    EXPECT_NE(e.find("DICT_6X6_250"), std::string::npos) << e;
}

TEST(InputOptions, FactoryChoosesTheSourceByMode) {
    te::InputOptions o;
    o.size = {320, 240};
    o.prefetch = true;
    auto synthetic = te::makeFrameSource(o);
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
    // No threads to read ahead on (web-plain): input.prefetch is ignored there.
    EXPECT_EQ(dynamic_cast<te::PrefetchSource*>(synthetic.get()), nullptr);
#else
    EXPECT_NE(dynamic_cast<te::PrefetchSource*>(synthetic.get()), nullptr);
#endif
    EXPECT_EQ(synthetic->info().mode, "synthetic");

    o.mode = te::InputOptions::Mode::Video;
    o.videoFile = "/nonexistent/clip.mp4";
#if defined(__EMSCRIPTEN__)
    // The browser build has no videoio: both modes say so.
    EXPECT_EQ(errorOf([&] { te::makeFrameSource(o); }),
              "input.mode = video: the browser build cannot read video files "
              "('/nonexistent/clip.mp4'); use input.mode = image or synthetic");
    o.mode = te::InputOptions::Mode::Camera;
    EXPECT_EQ(errorOf([&] { te::makeFrameSource(o); }),
              "input.mode = camera: this build has no camera source (the browser's camera is "
              "not available here); use input.mode = synthetic or image");
#else
    EXPECT_EQ(errorOf([&] { te::makeFrameSource(o); }),
              "input.videofile: cannot open '/nonexistent/clip.mp4': no such file");

    o.mode = te::InputOptions::Mode::Camera;
    o.cameraIndex = 9;
    if (!std::filesystem::exists(te::cameraDevicePath(9))) {
        EXPECT_EQ(errorOf([&] { te::makeFrameSource(o); }),
                  "no camera at index 9: /dev/video9 does not exist");
    }
#endif
}

TEST(InputOptions, FactoryOpensTheImageListInTheRequestedFormat) {
    TE_REQUIRE_SHARED(photos, "photos");
    te::InputOptions o;
    o.mode = te::InputOptions::Mode::Image;
    o.imageList = {(photos / "choriginal.jpg").string(),
                   (photos / "singlemarkersoriginal.jpg").string()};
    o.pixelFormat = te::PixelFormat::GRAY;
    auto source = te::makeFrameSource(o);
    EXPECT_NE(dynamic_cast<te::ImageListSource*>(source.get()), nullptr);
    te::Frame f;
    int n = 0;
    while (source->read(f)) {
        EXPECT_EQ(f.format, te::PixelFormat::GRAY);
        EXPECT_EQ(f.pixels.type(), CV_8UC1);
        ++n;
    }
    EXPECT_EQ(n, 2);
}

} // namespace
