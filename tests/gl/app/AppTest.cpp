#include <filesystem>
#include <fstream>
#include <gmock/gmock.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <thirdeye/app/App.hpp>
#include <thirdeye/core/Error.hpp>

using namespace te;
using ::testing::HasSubstr;

namespace {

// Draws the background and counts; throws at frame `failAt` when asked.
class CountingApp : public App {
public:
    using App::frame;
    using App::onKey;
    int initialized = 0, rendered = 0, failAt = -1;

protected:
    void initialize() override { ++initialized; }
    void render(double) override {
        if (rendered == failAt)
            throw Error("test: failing on purpose");
        ++rendered;
        overlay().text("frame " + std::to_string(frame().index), {10, 10});
        drawBackground();
    }
};

class AppTest : public ::testing::Test {
protected:
    void SetUp() override {
        m_dir = std::filesystem::temp_directory_path() /
                ("thirdeye-app-" + std::to_string(::getpid()) + "-" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::remove_all(m_dir);
        std::filesystem::create_directories(m_dir);
    }
    void TearDown() override { std::filesystem::remove_all(m_dir); }

    // A small synthetic input, headless.
    static void small(App& app) {
        for (const char* o :
             {"screen.mode=headless", "app.printstats=false", "input.mode=synthetic",
              "input.size.width=320", "input.size.height=240"})
            app.addOverride(o);
    }
    std::vector<std::string> partialFiles() const {
        std::vector<std::string> out;
        for (const auto& e : std::filesystem::recursive_directory_iterator(m_dir))
            if (e.path().filename().string().find(".partial") != std::string::npos)
                out.push_back(e.path().string());
        return out;
    }
    std::string q(const std::filesystem::path& p) const { return "\"" + p.string() + "\""; }

    std::filesystem::path m_dir;
};

} // namespace

TEST_F(AppTest, RunsHeadlessWritingVideoImagesAndStillWithTimings) {
    CountingApp app;
    app.setArguments({.configFiles = {},
                      .overrides = {"output.images=" + q(m_dir / "seq" / "f_%03d.png"),
                                    "output.still=" + q(m_dir / "still.png")},
                      .frames = 5,
                      .headless = true,
                      .output = m_dir / "video" / "out.mp4"});
    small(app); // after setArguments(), which replaces every earlier override
    EXPECT_EQ(app.run(), 0);
    EXPECT_EQ(app.initialized, 1);
    EXPECT_EQ(app.rendered, 5);
    EXPECT_EQ(app.framesRendered(), 5);
    // Every file reads back: each PNG decodes at the frame size (a truncated
    // one does not), the last one and the still are the last rendered frame
    // bit for bit, and the video decodes its five frames.
    const cv::Mat last = app.lastOutput().clone();
    ASSERT_EQ(last.size(), cv::Size(320, 240));
    cv::Mat previous;
    for (int i = 0; i < 5; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "f_%03d.png", i);
        const cv::Mat png = cv::imread((m_dir / "seq" / name).string());
        ASSERT_EQ(png.size(), cv::Size(320, 240)) << name;
        if (!previous.empty()) { // "frame <n>" is written on each
            EXPECT_GT(cv::norm(png, previous, cv::NORM_INF), 0) << name;
        }
        previous = png;
    }
    EXPECT_EQ(cv::norm(previous, last, cv::NORM_INF), 0);
    const cv::Mat still = cv::imread((m_dir / "still.png").string());
    ASSERT_EQ(still.size(), last.size());
    EXPECT_EQ(cv::norm(still, last, cv::NORM_INF), 0);
    cv::VideoCapture video((m_dir / "video" / "out.mp4").string());
    ASSERT_TRUE(video.isOpened());
    int frames = 0;
    cv::Mat lastVideo;
    for (cv::Mat f; video.read(f);) {
        EXPECT_EQ(f.size(), cv::Size(320, 240));
        lastVideo = f.clone();
        ++frames;
    }
    EXPECT_EQ(frames, 5);
    ASSERT_FALSE(lastVideo.empty());
    EXPECT_GT(cv::PSNR(lastVideo, last), 28.0); // the same picture, through a lossy codec
    EXPECT_THAT(partialFiles(), ::testing::IsEmpty());
    // Every stage that ran has one sample per frame.
    for (const auto& s : app.stats().summary()) {
        if (s.name == "input" || s.name == "tracking" || s.name == "upload" || s.name == "render" ||
            s.name == "readback" || s.name == "output") {
            EXPECT_EQ(s.count, 5u) << s.name;
        }
    }
}

TEST_F(AppTest, EachImageOfTheSequenceIsTheFrameRenderedThen) {
    CountingApp app;
    small(app);
    app.addOverride("output.images=" + q(m_dir / "f_%02d.png"));
    app.setup();
    std::vector<cv::Mat> rendered;
    for (int i = 0; i < 3; ++i) {
        ASSERT_TRUE(app.step());
        rendered.push_back(app.lastOutput().clone());
    }
    app.finish();
    for (int i = 0; i < 3; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "f_%02d.png", i);
        const cv::Mat png = cv::imread((m_dir / name).string());
        ASSERT_EQ(png.size(), rendered[static_cast<std::size_t>(i)].size()) << name;
        EXPECT_EQ(cv::norm(png, rendered[static_cast<std::size_t>(i)], cv::NORM_INF), 0) << name;
    }
}

TEST_F(AppTest, AFailedRunLeavesNoFilePosingAsAResult) {
    {
        CountingApp app;
        small(app);
        app.failAt = 2;
        app.addOverride("output.video=" + q(m_dir / "out.mp4"));
        try {
            app.run();
            FAIL() << "no error";
        } catch (const Error& e) {
            EXPECT_THAT(e.what(), HasSubstr("failing on purpose"));
        }
    } // the app goes away with its video sink never closed, as after an exception
    EXPECT_FALSE(std::filesystem::exists(m_dir / "out.mp4"));
    EXPECT_THAT(partialFiles(), ::testing::IsEmpty());
}

TEST_F(AppTest, AStopFlagEndsTheRunAndCompletesTheFiles) {
    CountingApp app;
    small(app);
    app.addOverride("output.video=" + q(m_dir / "out.mp4"));
    std::atomic<bool> stop{false};
    app.setStopFlag(&stop);
    app.setup();
    EXPECT_TRUE(app.step());
    EXPECT_TRUE(app.step());
    stop = true; // what Ctrl-C does through runApp()
    EXPECT_FALSE(app.step());
    app.finish();
    EXPECT_TRUE(std::filesystem::exists(m_dir / "out.mp4"));
    EXPECT_THAT(partialFiles(), ::testing::IsEmpty());
}

TEST_F(AppTest, AnUnwritableOutputPathIsAClearErrorBeforeAnyFrame) {
    std::ofstream(m_dir / "file") << "x";
    CountingApp app;
    small(app);
    app.addOverride("output.video=" + q(m_dir / "file" / "out.mp4"));
    try {
        app.setup();
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_THAT(e.what(), HasSubstr("output.video: cannot write"));
        EXPECT_THAT(e.what(), HasSubstr("cannot create directory"));
    }
    EXPECT_EQ(app.rendered, 0);
}

TEST_F(AppTest, PauseKeepsTheFrameAndRightArrowStepsWhilePaused) {
    CountingApp app;
    small(app);
    app.setup();
    ASSERT_TRUE(app.step());
    const auto first = app.frame().index;
    app.onKey(Key::Space, KeyAction::Press, 0);
    ASSERT_TRUE(app.step());
    ASSERT_TRUE(app.step());
    EXPECT_EQ(app.frame().index, first);
    EXPECT_TRUE(app.paused());
    app.onKey(Key::Right, KeyAction::Press, 0);
    ASSERT_TRUE(app.step());
    EXPECT_EQ(app.frame().index, first + 1);
    app.onKey(keyFromChar('q'), KeyAction::Press, 0);
    EXPECT_FALSE(app.step());
    app.finish();
}

TEST(AppArguments, OutputFlagPicksTheKindOfFile) {
    AppArguments a;
    a.output = "out/demo.mp4";
    EXPECT_THAT(a.allOverrides().back(), HasSubstr("output.video="));
    a.output = "out/demo.png";
    EXPECT_THAT(a.allOverrides().back(), HasSubstr("output.still="));
    a.output = "out/f_%04d.png";
    EXPECT_THAT(a.allOverrides().back(), HasSubstr("output.images="));
    a.output = "out/demo.xyz";
    EXPECT_THROW(a.allOverrides(), Error);
}
