// Every source end to end (image list on the shared photos, a video written
// here first, the camera's absence, a live source with a fake device, the
// synthetic scene, prefetching), and the bad-input cases with their messages.
#include <SharedData.hpp>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <iostream>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/input/CameraSource.hpp>
#include <thirdeye/input/ImageListSource.hpp>
#include <thirdeye/input/LiveSource.hpp>
#include <thirdeye/input/PrefetchSource.hpp>
#include <thirdeye/input/SyntheticSource.hpp>
#include <thirdeye/input/VideoSource.hpp>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

/// A fresh temporary folder per test, removed afterwards.
class TempDir {
public:
    TempDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_path =
            fs::temp_directory_path() / ("te_input_" + std::string(info->test_suite_name()) + "_" +
                                         info->name() + "_" + std::to_string(::getpid()));
        fs::remove_all(m_path);
        fs::create_directories(m_path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(m_path, ec);
    }
    std::string file(const std::string& name) const { return (m_path / name).string(); }

private:
    fs::path m_path;
};

void writeBytes(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

std::string errorOf(const std::function<void()>& fn) {
    try {
        fn();
    } catch (const te::Error& e) {
        return e.what();
    }
    return "(no error)";
}

/// A grey image whose level encodes `i` (survives lossy video codecs).
cv::Mat levelImage(int i, cv::Size size = {160, 120}) {
    return cv::Mat(size, CV_8UC3, cv::Scalar::all(20 + 10 * i));
}
int levelOf(const cv::Mat& bgr) {
    return int(std::lround((cv::mean(bgr)[0] - 20) / 10));
}

/// Writes `frames` level images to an MJPEG AVI (OpenCV's own writer: always there).
std::string writeVideo(const TempDir& dir, const std::string& name, int frames, double fps = 25) {
    const std::string path = dir.file(name);
    cv::VideoWriter w(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, {160, 120});
    if (!w.isOpened())
        return {};
    for (int i = 0; i < frames; ++i)
        w.write(levelImage(i));
    return path;
}

// ------------------------------------------------------------- image list

TEST(ImageListSource, ReadsTheSharedPhotosInOrder) {
    TE_REQUIRE_SHARED(photos, "photos");
    const std::vector<std::string> files = {(photos / "singlemarkersoriginal.jpg").string(),
                                            (photos / "choriginal.jpg").string(),
                                            (photos / "gboriginal.png").string()};
    te::ImageListSource src({files});
    EXPECT_EQ(src.info().mode, "image");
    EXPECT_EQ(src.info().frameCount, 3);
    te::Frame f;
    for (int i = 0; i < 3; ++i) {
        ASSERT_TRUE(src.read(f)) << i;
        EXPECT_EQ(f.index, i);
        EXPECT_EQ(f.origin, files[i]);
        EXPECT_EQ(f.format, te::PixelFormat::BGR);
        EXPECT_EQ(f.size, f.pixels.size());
        EXPECT_FALSE(f.truth);
        // The same pixels OpenCV decodes from the file.
        EXPECT_EQ(cv::norm(f.pixels, cv::imread(files[i]), cv::NORM_INF), 0);
    }
    EXPECT_FALSE(src.read(f));
    EXPECT_EQ(src.state(), te::SourceState::Ended);
}

TEST(ImageListSource, LoopsAndSwitchesImagesAtRunTime) {
    TE_REQUIRE_SHARED(photos, "photos");
    const std::vector<std::string> files = {(photos / "choriginal.jpg").string(),
                                            (photos / "chocclusion_original.jpg").string(),
                                            (photos / "gboriginal.png").string()};
    te::ImageListOptions o{files};
    o.loop = true;
    te::ImageListSource looping(o);
    te::Frame f;
    for (int i = 0; i < 7; ++i) {
        ASSERT_TRUE(looping.read(f));
        EXPECT_EQ(f.index, i % 3);
    }
    // Still-image mode: the same image until switched, as the thesis does.
    o.repeat = true;
    te::ImageListSource still(o);
    for (int i = 0; i < 3; ++i) {
        ASSERT_TRUE(still.read(f));
        EXPECT_EQ(f.index, 0);
    }
    still.next();
    ASSERT_TRUE(still.read(f));
    EXPECT_EQ(f.index, 1);
    ASSERT_TRUE(still.read(f));
    EXPECT_EQ(f.index, 1);
    still.previous();
    still.previous(); // wraps to the last image
    ASSERT_TRUE(still.read(f));
    EXPECT_EQ(f.index, 2);
    still.seek(1);
    ASSERT_TRUE(still.read(f));
    EXPECT_EQ(f.origin, files[1]);
    EXPECT_EQ(errorOf([&] { still.seek(3); }),
              "input.imagelist: image index 3 is out of range 0..2");
}

TEST(ImageListSource, DeliversTheRequestedPixelFormat) {
    TE_REQUIRE_SHARED(photo, "photos/choriginal.jpg");
    te::ImageListSource src({{photo.string()}});
    src.setOutputFormat(te::PixelFormat::NV21);
    te::Frame f;
    ASSERT_TRUE(src.read(f));
    EXPECT_EQ(f.format, te::PixelFormat::NV21);
    EXPECT_EQ(f.size, cv::Size(640, 480));
    EXPECT_EQ(f.pixels.size(), cv::Size(640, 720));
}

TEST(ImageListSource, MissingFileIsAnErrorNamingIt) {
    TempDir dir;
    const std::string missing = dir.file("nope.jpg");
    EXPECT_EQ(errorOf([&] { te::ImageListSource s({{missing}}); }),
              "input.imagelist: cannot open '" + missing + "': no such file");
    EXPECT_EQ(errorOf([&] { te::ImageListSource s(te::ImageListOptions{}); }),
              "input.imagelist is empty: give one or more image files");
}

TEST(ImageListSource, CorruptImageIsAnErrorNamingIt) {
    TempDir dir;
    const std::string bad = dir.file("bad.jpg");
    writeBytes(bad, "this is not a JPEG at all");
    te::ImageListSource s({{bad}});
    te::Frame f;
    EXPECT_EQ(errorOf([&] { s.read(f); }),
              "input.imagelist: cannot read image '" + bad +
                  "': it is not an image OpenCV can decode (corrupt, truncated or an unsupported "
                  "format)");
}

TEST(ImageListSource, EmptyFileIsAnErrorNamingIt) {
    TempDir dir;
    const std::string empty = dir.file("empty.png");
    writeBytes(empty, "");
    te::ImageListSource s({{empty}});
    te::Frame f;
    EXPECT_EQ(errorOf([&] { s.read(f); }),
              "input.imagelist: cannot read image '" + empty + "': the file is empty (0 bytes)");
}

TEST(ImageListSource, TruncatedPngIsAnErrorNamingIt) {
    TempDir dir;
    const std::string good = dir.file("good.png"), cut = dir.file("cut.png");
    cv::imwrite(good, levelImage(3));
    std::ifstream in(good, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    writeBytes(cut, bytes.substr(0, bytes.size() / 3));
    te::ImageListSource s({{cut}});
    te::Frame f;
    const std::string e = errorOf([&] { s.read(f); });
    EXPECT_NE(e.find("input.imagelist: cannot read image '" + cut + "'"), std::string::npos) << e;
}

TEST(ImageListSource, ADirectoryIsAnErrorNamingIt) {
    TempDir dir;
    const std::string folder = dir.file("photos.jpg");
    fs::create_directories(folder);
    EXPECT_EQ(errorOf([&] { te::ImageListSource s({{folder}}); }),
              "input.imagelist: cannot open '" + folder + "': it is a directory");
}

// Files nobody can read, root included (CI runs as root, where permission
// bits do not apply): one gone between listing and reading, a symlink to
// nowhere, a path through a regular file. Permission bits are checked too
// where they apply.
TEST(ImageListSource, UnreadableFileIsAnErrorNamingIt) {
    TempDir dir;
    const std::string gone = dir.file("gone.png");
    cv::imwrite(gone, levelImage(1));
    te::ImageListSource s({{gone}});
    fs::remove(gone); // listed while it was there, deleted before the read
    te::Frame f;
    EXPECT_EQ(errorOf([&] { s.read(f); }),
              "input.imagelist: cannot read image '" + gone + "': No such file or directory");

    const std::string dangling = dir.file("dangling.png");
    fs::create_symlink(dir.file("missing") + "/target.png", dangling);
    EXPECT_EQ(errorOf([&] { te::ImageListSource d({{dangling}}); }),
              "input.imagelist: cannot open '" + dangling + "': no such file");

    const std::string plain = dir.file("plain.png");
    cv::imwrite(plain, levelImage(2));
    const std::string through = plain + "/inner.png";
    EXPECT_EQ(errorOf([&] { te::ImageListSource t({{through}}); }),
              "input.imagelist: cannot open '" + through + "': no such file");

    if (::geteuid() != 0) {
        const std::string locked = dir.file("locked.png");
        cv::imwrite(locked, levelImage(1));
        fs::permissions(locked, fs::perms::none);
        te::ImageListSource l({{locked}});
        EXPECT_EQ(errorOf([&] { l.read(f); }),
                  "input.imagelist: cannot read image '" + locked + "': Permission denied");
    }
}

TEST(ImageListSource, OneBadEntryIsSkippedWithAWarning) {
    TempDir dir;
    const std::string a = dir.file("a.png"), bad = dir.file("bad.jpg"),
                      missing = dir.file("gone.png"), c = dir.file("c.png");
    cv::imwrite(a, levelImage(1));
    writeBytes(bad, "garbage");
    cv::imwrite(c, levelImage(3));
    // Without skip, the list stops at the bad entry with its name.
    {
        te::ImageListSource s({{a, bad, c}});
        te::Frame f;
        ASSERT_TRUE(s.read(f));
        EXPECT_NE(errorOf([&] { s.read(f); }).find("'" + bad + "'"), std::string::npos);
    }
    te::LogCapture log;
    te::ImageListOptions o{{a, bad, missing, c}};
    o.onError = te::OnError::Skip;
    te::ImageListSource s(o);
    EXPECT_TRUE(log.contains("input.imagelist: cannot open '" + missing +
                                 "': no such file; skipping it (input.onerror = skip)",
                             te::LogLevel::Warning));
    te::Frame f;
    std::vector<int> levels;
    while (s.read(f))
        levels.push_back(levelOf(f.pixels));
    EXPECT_EQ(levels, (std::vector<int>{1, 3}));
    EXPECT_TRUE(
        log.contains("input.imagelist: cannot read image '" + bad + "'", te::LogLevel::Warning));
    EXPECT_EQ(s.state(), te::SourceState::Ended);
}

// ------------------------------------------------------------------ video

TEST(VideoSource, ReadsBackAVideoWrittenWithOpenCv) {
    TempDir dir;
    const std::string path = writeVideo(dir, "clip.avi", 12, 25);
    ASSERT_FALSE(path.empty()) << "cv::VideoWriter cannot write MJPG here";
    te::VideoSource v({path});
    const te::SourceInfo info = v.info();
    EXPECT_EQ(info.mode, "video");
    EXPECT_NEAR(info.fps, 25, 1e-6);
    EXPECT_EQ(info.size, cv::Size(160, 120));
    EXPECT_EQ(info.frameCount, 12);
    te::Frame f;
    int n = 0;
    while (v.read(f)) {
        EXPECT_EQ(f.index, n);
        EXPECT_EQ(levelOf(f.pixels), n);
        EXPECT_NEAR(f.mediaTime, n / 25.0, 1e-9);
        ++n;
    }
    EXPECT_EQ(n, 12);
    EXPECT_EQ(v.state(), te::SourceState::Ended);
    EXPECT_FALSE(v.read(f)); // stays ended
}

TEST(VideoSource, SeeksAndLoops) {
    TempDir dir;
    const std::string path = writeVideo(dir, "clip.avi", 10);
    ASSERT_FALSE(path.empty());
    te::VideoFileOptions o{path};
    o.loop = true;
    te::VideoSource v(o);
    te::Frame f;
    v.seek(6);
    ASSERT_TRUE(v.read(f));
    EXPECT_EQ(f.index, 6);
    EXPECT_EQ(levelOf(f.pixels), 6);
    for (int i = 7; i < 10; ++i)
        ASSERT_TRUE(v.read(f));
    ASSERT_TRUE(v.read(f)); // looped
    EXPECT_EQ(f.index, 0);
    EXPECT_EQ(levelOf(f.pixels), 0);
    v.seek(0);
    ASSERT_TRUE(v.read(f));
    EXPECT_EQ(levelOf(f.pixels), 0);
    EXPECT_EQ(errorOf([&] { v.seek(10); }),
              "input.videofile: frame 10 is out of range 0..9 of '" + path + "'");
}

TEST(VideoSource, ReadsMp4ThroughFfmpeg) {
    TempDir dir;
    const std::string path = dir.file("clip.mp4");
    cv::VideoWriter w(path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 30,
                      {160, 120});
    if (!w.isOpened())
        GTEST_SKIP() << "no FFmpeg MPEG-4 encoder here";
    for (int i = 0; i < 8; ++i)
        w.write(levelImage(i));
    w.release();
    te::VideoSource v({path});
    EXPECT_NEAR(v.info().fps, 30, 1e-6);
    te::Frame f;
    int n = 0;
    while (v.read(f))
        EXPECT_EQ(levelOf(f.pixels), n++);
    EXPECT_EQ(n, 8);
}

TEST(VideoSource, MissingFileIsAnErrorNamingIt) {
    TempDir dir;
    const std::string p = dir.file("none.mp4");
    EXPECT_EQ(errorOf([&] { te::VideoSource v({p}); }),
              "input.videofile: cannot open '" + p + "': no such file");
    EXPECT_EQ(errorOf([&] { te::VideoSource v({""}); }),
              "input.videofile is empty: give the video file to read");
}

TEST(VideoSource, EmptyFileIsAnErrorNamingIt) {
    TempDir dir;
    const std::string p = dir.file("empty.mp4");
    writeBytes(p, "");
    EXPECT_EQ(errorOf([&] { te::VideoSource v({p}); }),
              "input.videofile: cannot open '" + p + "': the file is empty (0 bytes)");
}

TEST(VideoSource, CorruptFileIsAnErrorNamingIt) {
    TempDir dir;
    const std::string p = dir.file("junk.avi");
    writeBytes(p, std::string(4096, 'x'));
    const std::string e = errorOf([&] { te::VideoSource v({p}); });
    EXPECT_NE(e.find("input.videofile: cannot open '" + p + "'"), std::string::npos) << e;
}

TEST(VideoSource, VideoWithoutFramesIsAnErrorNamingIt) {
    TempDir dir;
    const std::string p = dir.file("noframes.avi");
    { cv::VideoWriter w(p, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25, {160, 120}); }
    ASSERT_TRUE(fs::exists(p));
    const std::string e = errorOf([&] { te::VideoSource v({p}); });
    EXPECT_NE(e.find("input.videofile: cannot open '" + p + "'"), std::string::npos) << e;
}

TEST(VideoSource, TruncatedVideoEndsCleanlyWithAWarning) {
    TempDir dir;
    const std::string full = writeVideo(dir, "full.avi", 40);
    ASSERT_FALSE(full.empty());
    std::ifstream in(full, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    const std::string cut = dir.file("cut.avi");
    writeBytes(cut, bytes.substr(0, bytes.size() / 2));
    // OpenCV's AVI demuxer reads the frames before the cut: the source ends
    // (no error) and says the file is shorter than its header claims.
    te::LogCapture log;
    te::VideoSource v({cut});
    te::Frame f;
    int n = 0;
    while (v.read(f) && n < 100) {
        EXPECT_EQ(levelOf(f.pixels), n);
        ++n;
    }
    std::cout << "truncated video: " << n << " of 40 frames decoded\n";
    EXPECT_EQ(v.state(), te::SourceState::Ended);
    EXPECT_GT(n, 0);
    EXPECT_LT(n, 40);
    EXPECT_TRUE(log.contains("input.videofile: '" + cut + "' ended after " + std::to_string(n) +
                                 " frames although it reports 40",
                             te::LogLevel::Warning));
}

// ----------------------------------------------------------------- camera

TEST(CameraSource, AMissingCameraIsReportedBeforeOpeningAnything) {
    // Indices whose device node is absent on this machine (a real camera
    // may sit at 0): the first free one and a far one. The message comes
    // from the device check, before OpenCV's V4L2 open is tried.
    int firstFree = 0;
    while (fs::exists(te::cameraDevicePath(firstFree)))
        ++firstFree;
    ASSERT_FALSE(fs::exists(te::cameraDevicePath(999)));
    for (int index : {firstFree, 999}) {
        EXPECT_EQ(errorOf([&] { te::CameraSource c({index}); }),
                  "no camera at index " + std::to_string(index) + ": /dev/video" +
                      std::to_string(index) + " does not exist");
    }
}

// ------------------------------------------------- live source (fake device)

/// What the test lets a GatedGrabber do: each frame comes only when the
/// test releases it, so the order of events is the test's, never a ratio of
/// sleeps. grabs counts grab() calls begun: grab n + 1 begins only after
/// frame n was published.
struct Gate {
    std::mutex mutex;
    std::condition_variable changed;
    int released = 0, grabs = 0;
    bool unplugged = false;

    void release(int n) {
        std::lock_guard lock(mutex);
        released += n;
        changed.notify_all();
    }
    void unplug() {
        std::lock_guard lock(mutex);
        unplugged = true;
        changed.notify_all();
    }
    /// Waits until `n` grab() calls have begun (frame n - 1 is published).
    void waitForGrab(int n) {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return grabs >= n; });
    }
};

/// Unplugs the device when the test ends, before the source joins its thread.
struct Unplug {
    Gate& gate;
    ~Unplug() { gate.unplug(); }
};

/// Solid 8x8 frames whose level is the frame number; frame `emptyAt` is empty.
class GatedGrabber : public te::FrameGrabber {
public:
    explicit GatedGrabber(Gate& gate, int emptyAt = -1) : m_gate(gate), m_emptyAt(emptyAt) {}
    bool grab(te::Frame& f) override {
        std::unique_lock lock(m_gate.mutex);
        ++m_gate.grabs;
        m_gate.changed.notify_all();
        m_gate.changed.wait(lock, [&] { return m_gate.unplugged || m_gate.released > m_n; });
        if (m_gate.released <= m_n)
            return false; // unplugged
        const int n = m_n++;
        if (n == m_emptyAt) {
            f.pixels.release();
            f.size = {};
            return true;
        }
        f.pixels.create(8, 8, CV_8UC3);
        f.pixels.setTo(cv::Scalar::all(n));
        f.size = {8, 8};
        f.format = te::PixelFormat::BGR;
        return true;
    }
    std::string lastError() const override { return "unplugged"; }

private:
    Gate& m_gate;
    int m_emptyAt;
    int m_n = 0;
};

TEST(LiveSource, ReportsWhenTheDeviceStopsMidRun) {
    Gate gate;
    te::LiveSource live(std::make_unique<GatedGrabber>(gate), {"test camera", "camera", 2.0});
    Unplug unplug{gate};
    EXPECT_TRUE(live.info().live);
    te::Frame f;
    for (int i = 0; i < 2; ++i) {
        gate.release(1);
        gate.waitForGrab(i + 2);
        ASSERT_TRUE(live.read(f));
        EXPECT_EQ(f.index, i);
    }
    gate.unplug();
    EXPECT_FALSE(live.read(f));
    EXPECT_EQ(live.state(), te::SourceState::Failed);
    EXPECT_EQ(live.error(), "test camera stopped delivering frames: unplugged");
    EXPECT_EQ(live.dropped(), 0u);
}

TEST(LiveSource, ASlowReaderGetsTheNewestFrameAndStaleOnesAreDropped) {
    Gate gate;
    te::LiveSource live(std::make_unique<GatedGrabber>(gate), {"fast camera", "camera", 2.0});
    Unplug unplug{gate};
    te::Frame f;
    // Frames 0-2 arrive while the reader is busy: it gets frame 2.
    gate.release(3);
    gate.waitForGrab(4);
    ASSERT_TRUE(live.read(f));
    EXPECT_EQ(f.index, 2);
    EXPECT_EQ(int(f.pixels.at<cv::Vec3b>(0, 0)[0]), 2);
    EXPECT_EQ(live.dropped(), 2u);
    // One new frame: nothing is dropped.
    gate.release(1);
    gate.waitForGrab(5);
    ASSERT_TRUE(live.read(f));
    EXPECT_EQ(f.index, 3);
    EXPECT_EQ(live.dropped(), 2u);
    // Frames 4-7: only the newest is read, never an older one.
    gate.release(4);
    gate.waitForGrab(9);
    ASSERT_TRUE(live.read(f));
    EXPECT_EQ(f.index, 7);
    EXPECT_EQ(int(f.pixels.at<cv::Vec3b>(0, 0)[0]), 7);
    EXPECT_EQ(live.dropped(), 5u);
    EXPECT_EQ(live.position(), 8);
}

TEST(LiveSource, NoFrameWithinTheTimeoutFails) {
    Gate gate; // never releases a frame
    te::LiveSource live(std::make_unique<GatedGrabber>(gate), {"slow camera", "camera", 0.1});
    Unplug unplug{gate};
    te::Frame f;
    EXPECT_FALSE(live.read(f));
    EXPECT_EQ(live.state(), te::SourceState::Failed);
    EXPECT_EQ(live.error(), "slow camera delivered no frame for 0.1 s");
}

TEST(LiveSource, ZeroSizeFrameIsAnError) {
    Gate gate;
    te::LiveSource live(std::make_unique<GatedGrabber>(gate, 0), {"camera 3", "camera", 2.0});
    Unplug unplug{gate};
    gate.release(1);
    te::Frame f;
    EXPECT_EQ(errorOf([&] { live.read(f); }), "'camera 3': frame 0 is empty (0x0 pixels)");
}

TEST(LiveSource, ZeroSizeFrameIsSkippedWithAWarning) {
    Gate gate;
    // The next frame is released only once the empty one was read and
    // skipped (its warning logged), so the empty frame is never dropped
    // unseen.
    std::vector<std::string> warnings;
    const te::LogSink before = te::setLogSink([&](te::LogLevel level, std::string_view m) {
        if (level != te::LogLevel::Warning)
            return;
        warnings.emplace_back(m);
        gate.release(1);
    });
    te::LiveOptions o{"camera 3", "camera", 2.0};
    o.onError = te::OnError::Skip;
    {
        te::LiveSource live(std::make_unique<GatedGrabber>(gate, 0), o);
        Unplug unplug{gate};
        gate.release(1);
        te::Frame f;
        ASSERT_TRUE(live.read(f));
        EXPECT_EQ(f.index, 1);
        EXPECT_FALSE(f.pixels.empty());
    }
    te::setLogSink(before);
    EXPECT_EQ(warnings,
              (std::vector<std::string>{"'camera 3': frame 0 is empty (0x0 pixels); skipping it "
                                        "(input.onerror = skip)"}));
}

// -------------------------------------------------------------- synthetic

te::SyntheticOptions smallScene() {
    te::SyntheticOptions o;
    o.size = {320, 240};
    return o;
}

TEST(SyntheticSource, DeliversCountedFramesThatCanBeSought) {
    te::SyntheticSource src(smallScene(), 4);
    EXPECT_EQ(src.info().frameCount, 4);
    EXPECT_EQ(src.info().mode, "synthetic");
    te::Frame f;
    std::vector<te::Frame> frames;
    while (src.read(f))
        frames.push_back(f.clone());
    ASSERT_EQ(frames.size(), 4u);
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(frames[i].index, i);
        ASSERT_TRUE(frames[i].truth);
        EXPECT_EQ(frames[i].truth->markers.size(), 2u);
    }
    EXPECT_EQ(src.state(), te::SourceState::Ended);
    src.seek(2);
    ASSERT_TRUE(src.read(f));
    EXPECT_EQ(cv::norm(f.pixels, frames[2].pixels, cv::NORM_INF), 0);
    EXPECT_NE(errorOf([&] { src.seek(4); }).find("out of range"), std::string::npos);
}

TEST(SyntheticSource, KeptFramesAreNeverOverwritten) {
    te::SyntheticSource src(smallScene(), 0);
    te::Frame f;
    ASSERT_TRUE(src.read(f));
    const te::Frame kept = f; // a shallow copy
    const cv::Mat snapshot = f.pixels.clone();
    ASSERT_TRUE(src.read(f));
    EXPECT_EQ(cv::norm(kept.pixels, snapshot, cv::NORM_INF), 0);
}

// --------------------------------------------------------------- prefetch

TEST(PrefetchSource, DeliversTheSameFramesInTheSameOrder) {
    te::SyntheticSource plain(smallScene(), 5);
    te::PrefetchSource ahead(std::make_unique<te::SyntheticSource>(smallScene(), 5));
    te::Frame a, b;
    int n = 0;
    while (plain.read(a)) {
        ASSERT_TRUE(ahead.read(b));
        EXPECT_EQ(a.index, b.index);
        EXPECT_EQ(cv::norm(a.pixels, b.pixels, cv::NORM_INF), 0);
        ++n;
    }
    EXPECT_EQ(n, 5);
    EXPECT_FALSE(ahead.read(b));
    EXPECT_EQ(ahead.state(), te::SourceState::Ended);
    ahead.seek(1);
    EXPECT_EQ(ahead.state(), te::SourceState::Running);
    ASSERT_TRUE(ahead.read(b));
    EXPECT_EQ(b.index, 1);
}

TEST(PrefetchSource, PassesErrorsOnToTheReader) {
    TempDir dir;
    const std::string a = dir.file("a.png"), bad = dir.file("bad.jpg");
    cv::imwrite(a, levelImage(1));
    writeBytes(bad, "garbage");
    te::PrefetchSource ahead(std::make_unique<te::ImageListSource>(te::ImageListOptions{{a, bad}}));
    te::Frame f;
    ASSERT_TRUE(ahead.read(f));
    EXPECT_EQ(levelOf(f.pixels), 1);
    EXPECT_NE(errorOf([&] { ahead.read(f); }).find("cannot read image '" + bad + "'"),
              std::string::npos);
}

} // namespace
