// The App's hooks the browser build uses for its camera: a source factory,
// a background supplier (Background::showTexture, no upload) and a pipeline
// that does not wait for a live source.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <gmock/gmock.h>
#include <mutex>
#include <thirdeye/app/App.hpp>
#include <thirdeye/input/InputOptions.hpp>
#include <thirdeye/render/Texture.hpp>
#include <thread>

using namespace te;

namespace {

class DrawingApp : public App {
public:
    using App::frame;

protected:
    void render(double) override { drawBackground(); }
};

// A live source: the first frame at once, each later one only when the test
// lets it (as the browser camera's frames come only from the page's thread).
class GatedSource : public FrameSource {
public:
    SourceInfo info() const override {
        SourceInfo i;
        i.mode = "camera";
        i.name = "gated test source";
        i.size = {64, 48};
        i.live = true;
        return i;
    }
    std::int64_t position() const override { return m_next; }
    void release() {
        {
            std::lock_guard lock(m_mutex);
            m_open = true;
        }
        m_changed.notify_all();
    }

protected:
    bool readFrame(Frame& frame) override {
        if (m_next > 0) {
            std::unique_lock lock(m_mutex);
            m_changed.wait(lock, [&] { return m_open; });
        }
        frame.pixels = cv::Mat(48, 64, CV_8UC3, cv::Scalar(40, 80, 120));
        frame.format = PixelFormat::BGR;
        frame.size = {64, 48};
        frame.index = m_next++;
        return true;
    }

private:
    std::mutex m_mutex;
    std::condition_variable m_changed;
    bool m_open = false;
    std::atomic<std::int64_t> m_next{0};
};

void headless(App& app) {
    for (const char* o : {"screen.mode=headless", "app.printstats=false", "input.mode=synthetic",
                          "input.size.width=64", "input.size.height=48"})
        app.addOverride(o);
}

} // namespace

TEST(InputHooksTest, SourceFactoryReplacesTheSourceAndNullKeepsTheUsualOne) {
    DrawingApp usual;
    headless(usual);
    usual.setSourceFactory([](const InputOptions&) { return nullptr; });
    usual.setup();
    EXPECT_EQ(usual.input().info().mode, "synthetic");

    DrawingApp app;
    headless(app);
    GatedSource* made = nullptr;
    app.setSourceFactory([&](const InputOptions& o) -> std::unique_ptr<FrameSource> {
        EXPECT_EQ(o.mode, InputOptions::Mode::Synthetic); // the configuration's options
        auto s = std::make_unique<GatedSource>();
        made = s.get();
        return s;
    });
    app.setup();
    ASSERT_NE(made, nullptr);
    EXPECT_EQ(&app.input(), made);
    EXPECT_EQ(app.input().info().name, "gated test source");
    made->release();
}

TEST(InputHooksTest, BackgroundSupplierShowsATextureWithoutUploadingTheFrame) {
    DrawingApp app;
    headless(app);
    std::unique_ptr<Texture> green;
    int calls = 0;
    app.setBackgroundSupplier([&](const Frame& frame, Background& bg) {
        ++calls;
        if (!green) // bottom-up RGBA, as Background::showTexture takes it
            green = std::make_unique<Texture>(Texture::fromMat(
                cv::Mat(frame.size, CV_8UC4, cv::Scalar(0, 200, 0, 255)), {.bgr = false}));
        bg.showTexture(green->id(), frame.size);
        return true;
    });
    app.setup();
    ASSERT_TRUE(app.step());
    EXPECT_EQ(calls, 1);
    const cv::Mat out = app.lastOutput();
    ASSERT_FALSE(out.empty());
    // The synthetic table is not green anywhere: every pixel is the texture's.
    EXPECT_EQ(out.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 200, 0));
    EXPECT_EQ(out.at<cv::Vec3b>(out.rows / 2, out.cols / 2), cv::Vec3b(0, 200, 0));
    EXPECT_EQ(app.background().lastPath(), BackgroundPath::Blit);
}

TEST(InputHooksTest, PipelineDoesNotWaitForALiveSource) {
    DrawingApp app;
    headless(app);
    app.addOverride("app.pipeline=true");
    GatedSource* source = nullptr;
    app.setSourceFactory([&](const InputOptions&) -> std::unique_ptr<FrameSource> {
        auto s = std::make_unique<GatedSource>();
        source = s.get();
        return s;
    });
    app.setup();
    ASSERT_TRUE(app.step()); // the first frame, read in setup()
    EXPECT_EQ(app.frame().index, 0);
    // The worker now waits in the source: steps go on with the frame shown.
    for (int i = 0; i < 3; ++i) {
        ASSERT_TRUE(app.step());
        EXPECT_EQ(app.frame().index, 0);
    }
    source->release();
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (app.frame().index == 0 && std::chrono::steady_clock::now() < until)
        ASSERT_TRUE(app.step());
    EXPECT_GT(app.frame().index, 0);
    app.finish();
}
