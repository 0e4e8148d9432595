// The .y4m sink: the header Chromium's fake camera and ffmpeg parse, the
// plane layout and size, the colour mapping (BT.709 limited range, what
// Chromium decodes), and the failure rules every sink follows.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <iterator>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <thirdeye/app/AppArguments.hpp>
#include <thirdeye/app/Sink.hpp>
#include <thirdeye/core/Error.hpp>
#include <unistd.h>

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

struct Dir {
    fs::path path = fs::temp_directory_path() / ("te-y4m-" + std::to_string(::getpid()));
    Dir() {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~Dir() { fs::remove_all(path); }
};

std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

// A BGR test card: a horizontal grey ramp on top, colour bars below.
cv::Mat card(int w, int h) {
    cv::Mat m(h, w, CV_8UC3);
    for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c) {
            const auto v = static_cast<unsigned char>(c * 255 / std::max(1, w - 1));
            m.at<cv::Vec3b>(r, c) = r < h / 2
                                        ? cv::Vec3b(v, v, v)
                                        : cv::Vec3b(static_cast<unsigned char>((c * 37) % 256),
                                                    static_cast<unsigned char>((r * 53) % 256), v);
        }
    return m;
}

} // namespace

TEST(Y4mSink, HeaderNamesSizeRateColourSpaceAndRange) {
    EXPECT_EQ(te::Y4mSink::header({640, 480}, 30),
              "YUV4MPEG2 W640 H480 F30:1 Ip A1:1 C420jpeg XCOLORRANGE=LIMITED\n");
    EXPECT_EQ(te::Y4mSink::header({1280, 720}, 29.97),
              "YUV4MPEG2 W1280 H720 F30000:1001 Ip A1:1 C420jpeg XCOLORRANGE=LIMITED\n");
    EXPECT_EQ(te::Y4mSink::header({8, 6}, 12.5),
              "YUV4MPEG2 W8 H6 F12500:1000 Ip A1:1 C420jpeg XCOLORRANGE=LIMITED\n");
    EXPECT_EQ(te::Y4mSink::header({8, 6}, 0), // unknown rate: 30, as the video sink
              "YUV4MPEG2 W8 H6 F30:1 Ip A1:1 C420jpeg XCOLORRANGE=LIMITED\n");
}

TEST(Y4mSink, FileIsHeaderThenFramesOfYAndQuarterSizeChroma) {
    Dir d;
    const fs::path file = d.path / "sub" / "cam.y4m"; // the folder is made
    const cv::Mat a = card(64, 48), b = card(64, 48) / 2;
    {
        te::Y4mSink sink(file, 25);
        sink.write(a);
        sink.write(b);
        sink.write(a);
        EXPECT_FALSE(fs::exists(file)); // not before close()
        sink.close();
        EXPECT_EQ(sink.framesWritten(), 3);
    }
    const std::string bytes = read(file);
    const std::string head = te::Y4mSink::header({64, 48}, 25);
    const std::size_t frame = 6 + 64 * 48 + 2 * 32 * 24;
    ASSERT_EQ(bytes.size(), head.size() + 3 * frame);
    EXPECT_EQ(bytes.substr(0, head.size()), head);
    for (int i = 0; i < 3; ++i)
        EXPECT_EQ(bytes.substr(head.size() + i * frame, 6), "FRAME\n") << i;
    EXPECT_EQ(bytes.substr(head.size() + 6, frame - 6), te::Y4mSink::planes(a));
    EXPECT_EQ(bytes.substr(head.size() + frame + 6, frame - 6), te::Y4mSink::planes(b));
    EXPECT_NE(te::Y4mSink::planes(a), te::Y4mSink::planes(b));
    EXPECT_EQ(fs::directory_iterator(file.parent_path())->path(), file); // no temporary left
}

TEST(Y4mSink, KnownColoursGiveBt709LimitedRangeValues) {
    // Reference values of BT.709 studio swing (ITU-R BT.709 / SMPTE bars).
    struct Case {
        cv::Vec3b bgr;
        int y, cb, cr;
    } cases[] = {{{0, 0, 0}, 16, 128, 128},   {{255, 255, 255}, 235, 128, 128},
                 {{0, 0, 255}, 63, 102, 240}, {{0, 255, 0}, 173, 42, 26},
                 {{255, 0, 0}, 32, 240, 118}, {{128, 128, 128}, 126, 128, 128}};
    for (const Case& c : cases) {
        const cv::Mat m(2, 2, CV_8UC3, cv::Scalar(c.bgr[0], c.bgr[1], c.bgr[2]));
        const std::string p = te::Y4mSink::planes(m);
        ASSERT_EQ(p.size(), 6u);
        for (int i = 0; i < 4; ++i)
            EXPECT_EQ(static_cast<unsigned char>(p[i]), c.y) << c.bgr;
        EXPECT_EQ(static_cast<unsigned char>(p[4]), c.cb) << c.bgr;
        EXPECT_EQ(static_cast<unsigned char>(p[5]), c.cr) << c.bgr;
    }
}

TEST(Y4mSink, GreyRoundTripsThroughLimitedRangeWithinOneLevel) {
    // What a reader that expands limited range (Chromium) recovers: every
    // grey level 0..255 to within one level, and Y keeps the ramp's order.
    cv::Mat ramp(2, 256, CV_8UC3);
    for (int c = 0; c < 256; ++c)
        ramp.at<cv::Vec3b>(0, c) = ramp.at<cv::Vec3b>(1, c) =
            cv::Vec3b(static_cast<unsigned char>(c), static_cast<unsigned char>(c),
                      static_cast<unsigned char>(c));
    const std::string p = te::Y4mSink::planes(ramp);
    int previous = -1;
    for (int c = 0; c < 256; ++c) {
        const int y = static_cast<unsigned char>(p[c]);
        EXPECT_GE(y, 16);
        EXPECT_LE(y, 235);
        EXPECT_GE(y, previous);
        previous = y;
        const double back = (y - 16) * 255.0 / 219.0;
        EXPECT_LE(std::abs(back - c), 1.0) << "grey " << c << " -> Y " << y;
        EXPECT_EQ(static_cast<unsigned char>(p[256 + c]), y) << "second row";
    }
    for (std::size_t i = 512; i < p.size(); ++i) // no colour
        EXPECT_EQ(static_cast<unsigned char>(p[i]), 128) << i;
}

TEST(Y4mSink, OddSizesRoundTheChromaPlanesUp) {
    const cv::Mat m(5, 7, CV_8UC3, cv::Scalar(0, 0, 255));
    const std::string p = te::Y4mSink::planes(m);
    ASSERT_EQ(p.size(), 7u * 5 + 2u * 4 * 3);
    EXPECT_EQ(static_cast<unsigned char>(p.back()), 240); // the lone last block: red's Cr
}

TEST(Y4mSink, ChromaIsTheMeanOfEachTwoByTwoBlock) {
    // Left block: a red and a blue column; right block: white. Centred
    // (jpeg) siting: the left chroma is the mean colour's.
    cv::Mat m(2, 4, CV_8UC3, cv::Scalar(255, 255, 255));
    m.at<cv::Vec3b>(0, 0) = m.at<cv::Vec3b>(1, 0) = cv::Vec3b(0, 0, 255);
    m.at<cv::Vec3b>(0, 1) = m.at<cv::Vec3b>(1, 1) = cv::Vec3b(255, 0, 0);
    const std::string p = te::Y4mSink::planes(m);
    ASSERT_EQ(p.size(), 8u + 2 * 2);
    // Mean of red and blue: (127.5, 0, 127.5) -> Cb and Cr between the two.
    const int cb = static_cast<unsigned char>(p[8]), cr = static_cast<unsigned char>(p[10]);
    // Co-sited (mpeg2) chroma would be red's 102 and 240 instead.
    EXPECT_EQ(cb, 171);
    EXPECT_EQ(cr, 179);
    EXPECT_EQ(static_cast<unsigned char>(p[9]), 128); // white block
    EXPECT_EQ(static_cast<unsigned char>(p[11]), 128);
}

TEST(Y4mSink, FailureKeepsTheExistingFile) {
    Dir d;
    const fs::path file = d.path / "cam.y4m";
    std::ofstream(file) << "previous";
    {
        te::Y4mSink sink(file, 30);
        sink.write(card(16, 16));
        try {
            sink.write(card(32, 16));
            FAIL() << "a frame of another size was accepted";
        } catch (const te::Error& e) {
            EXPECT_THAT(e.what(), HasSubstr("output.video: frame 1 is 32x16, the video 16x16"));
        }
    } // destroyed without close(): an interrupted run
    EXPECT_EQ(read(file), "previous");
    EXPECT_EQ(std::distance(fs::directory_iterator(d.path), fs::directory_iterator{}), 1);
}

TEST(Y4mSink, AFullDiskIsAnErrorWithTheSystemsReason) {
    if (!fs::exists("/dev/full"))
        GTEST_SKIP() << "no /dev/full";
    te::Y4mSink sink("/dev/full", 30); // a device: written in place
    try {
        sink.write(card(640, 480)); // larger than any stdio buffer
        sink.close();
        FAIL() << "writing to /dev/full succeeded";
    } catch (const te::Error& e) {
        EXPECT_THAT(e.what(), HasSubstr("output.video: cannot write '/dev/full': No space left"));
    }
}

TEST(Y4mSink, RefusesUnwritablePlacesAtOnce) {
    try {
        te::Y4mSink sink("/dev/null/x.y4m", 30);
        FAIL() << "accepted a path under a device";
    } catch (const te::Error& e) {
        EXPECT_THAT(e.what(), HasSubstr("output.video: cannot write '/dev/null/x.y4m'"));
    }
}

TEST(Y4mSink, ChosenForOutputVideoAndDashDashOutputByExtension) {
    Dir d;
    auto sink = te::openVideoSink(d.path / "a.Y4M", 30, "mp4v");
    EXPECT_NE(dynamic_cast<te::Y4mSink*>(sink.get()), nullptr);
    EXPECT_EQ(sink->describe(), "video " + (d.path / "a.Y4M").string());
    auto mp4 = te::openVideoSink(d.path / "a.mp4", 30, "mp4v");
    EXPECT_NE(dynamic_cast<te::VideoSink*>(mp4.get()), nullptr);

    te::AppArguments a;
    a.output = "out/cam.y4m";
    EXPECT_EQ(a.allOverrides().back(), "output.video=\"out/cam.y4m\"");
}

TEST(Y4mSink, FfmpegReadsItBackAsTheFramesWritten) {
    // An independent reader (OpenCV's FFmpeg backend, yuv4mpegpipe): the
    // header parses, the frame count and size are right, and grey comes back
    // to within 2 levels (its converter reads limited range, as Chromium).
    Dir d;
    const fs::path file = d.path / "grey.y4m";
    cv::Mat ramp(48, 256, CV_8UC3);
    for (int r = 0; r < ramp.rows; ++r)
        for (int c = 0; c < 256; ++c)
            ramp.at<cv::Vec3b>(r, c) = cv::Vec3b::all(static_cast<unsigned char>(c));
    {
        te::Y4mSink sink(file, 30);
        for (int i = 0; i < 3; ++i)
            sink.write(ramp);
        sink.close();
    }
    cv::VideoCapture in;
    if (!in.open(file.string(), cv::CAP_FFMPEG))
        GTEST_SKIP() << "this OpenCV has no FFmpeg backend";
    int n = 0;
    cv::Mat got;
    while (in.read(got)) {
        ASSERT_EQ(got.size(), ramp.size());
        ASSERT_EQ(got.type(), CV_8UC3);
        cv::Mat d8;
        cv::absdiff(got, ramp, d8);
        double worst = 0;
        cv::minMaxLoc(d8.reshape(1), nullptr, &worst);
        EXPECT_LE(worst, 2) << "frame " << n;
        ++n;
    }
    EXPECT_EQ(n, 3);
}
