#include <atomic>
#include <gtest/gtest.h>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/input/FrameMailbox.hpp>
#include <thirdeye/input/ParallelConverter.hpp>
#include <thirdeye/input/PixelConversion.hpp>
#include <thread>

namespace {

using te::PixelFormat;

const std::vector<PixelFormat> kAll = {PixelFormat::BGR,  PixelFormat::RGB,  PixelFormat::BGRA,
                                       PixelFormat::RGBA, PixelFormat::GRAY, PixelFormat::NV21,
                                       PixelFormat::NV12, PixelFormat::I420, PixelFormat::YUYV};
const std::vector<PixelFormat> kPacked = {PixelFormat::BGR, PixelFormat::RGB, PixelFormat::BGRA,
                                          PixelFormat::RGBA, PixelFormat::GRAY};

bool fits(PixelFormat f, cv::Size s) {
    if (f == PixelFormat::NV21 || f == PixelFormat::NV12 || f == PixelFormat::I420)
        return s.width % 2 == 0 && s.height % 2 == 0;
    if (f == PixelFormat::YUYV)
        return s.width % 2 == 0;
    return true;
}

te::Frame randomFrame(PixelFormat f, cv::Size s, std::uint64_t seed) {
    te::Frame frame = te::makeFrame(f, s);
    cv::RNG rng(seed);
    rng.fill(frame.pixels, cv::RNG::UNIFORM, 0, 256);
    frame.origin = "random";
    return frame;
}

std::string name(PixelFormat a, PixelFormat b, cv::Size s) {
    return std::string(te::toString(a)) + "->" + te::toString(b) + " " + std::to_string(s.width) +
           "x" + std::to_string(s.height);
}

using Kernel = te::detail::ConversionKernel;

/// The 4:2:0 kernels this CPU can run (the portable one always).
std::vector<Kernel> kernels() {
    std::vector<Kernel> k;
    for (Kernel c : {Kernel::Avx512, Kernel::Avx2, Kernel::Portable})
        if (te::detail::conversionKernelAvailable(c))
            k.push_back(c);
    return k;
}
const char* kernelName(Kernel k) {
    return k == Kernel::Avx512 ? "avx512" : k == Kernel::Avx2 ? "avx2" : "portable";
}

bool same(const te::Frame& a, const te::Frame& b) {
    return a.format == b.format && a.size == b.size && a.pixels.size() == b.pixels.size() &&
           a.pixels.type() == b.pixels.type() && cv::norm(a.pixels, b.pixels, cv::NORM_INF) == 0;
}

// ---------------------------------------------------------------- formats

TEST(PixelFormat, NamesRoundTripAndUnknownNamesAreListed) {
    for (PixelFormat f : kAll)
        EXPECT_EQ(te::pixelFormatFromString(te::toString(f)), f);
    EXPECT_EQ(te::pixelFormatFromString("NV21"), PixelFormat::NV21);
    try {
        te::pixelFormatFromString("nv42");
        FAIL();
    } catch (const te::Error& e) {
        EXPECT_STREQ(e.what(), "unknown pixel format 'nv42'; valid formats: bgr, rgb, bgra, rgba, "
                               "gray, nv21, nv12, i420, yuyv");
    }
}

TEST(PixelFormat, StorageShapes) {
    const cv::Size s(640, 480);
    EXPECT_EQ(te::storageSize(PixelFormat::NV21, s), cv::Size(640, 720));
    EXPECT_EQ(te::storageSize(PixelFormat::I420, s), cv::Size(640, 720));
    EXPECT_EQ(te::storageSize(PixelFormat::YUYV, s), s);
    EXPECT_EQ(te::storageSize(PixelFormat::RGBA, s), s);
    EXPECT_EQ(te::storageType(PixelFormat::YUYV), CV_8UC2);
    EXPECT_EQ(te::storageType(PixelFormat::BGR), CV_8UC3);
    EXPECT_EQ(te::storageType(PixelFormat::RGBA), CV_8UC4);
    EXPECT_EQ(te::storageType(PixelFormat::NV12), CV_8UC1);
    EXPECT_TRUE(te::isYuv(PixelFormat::YUYV));
    EXPECT_FALSE(te::isYuv(PixelFormat::GRAY));
    EXPECT_THROW(te::storageSize(PixelFormat::NV21, {641, 480}), te::Error);
    EXPECT_THROW(te::storageSize(PixelFormat::YUYV, {641, 480}), te::Error);
    EXPECT_EQ(te::storageSize(PixelFormat::YUYV, {640, 481}), cv::Size(640, 481));
    EXPECT_THROW(te::storageSize(PixelFormat::BGR, {0, 480}), te::Error);
}

TEST(PixelFormat, CheckFrameNamesTheOrigin) {
    te::Frame f = te::makeFrame(PixelFormat::NV21, {64, 48});
    f.origin = "clip.mp4";
    f.size = {64, 50};
    try {
        te::checkFrame(f);
        FAIL();
    } catch (const te::Error& e) {
        EXPECT_NE(std::string(e.what()).find("'clip.mp4': pixel storage 64x72"), std::string::npos)
            << e.what();
    }
    te::Frame empty;
    empty.origin = "camera 0";
    try {
        te::checkFrame(empty);
        FAIL();
    } catch (const te::Error& e) {
        EXPECT_STREQ(e.what(), "'camera 0' is empty (0x0 pixels)");
    }
}

// ------------------------------------------------- reference against OpenCV

struct CvCase {
    PixelFormat from, to;
    int code;
};

TEST(Conversion, ReferenceEqualsOpenCvBitForBit) {
    const std::vector<CvCase> cases = {
        {PixelFormat::NV21, PixelFormat::RGB, cv::COLOR_YUV2RGB_NV21},
        {PixelFormat::NV21, PixelFormat::BGR, cv::COLOR_YUV2BGR_NV21},
        {PixelFormat::NV21, PixelFormat::RGBA, cv::COLOR_YUV2RGBA_NV21},
        {PixelFormat::NV21, PixelFormat::BGRA, cv::COLOR_YUV2BGRA_NV21},
        {PixelFormat::NV21, PixelFormat::GRAY, cv::COLOR_YUV2GRAY_NV21},
        {PixelFormat::NV12, PixelFormat::RGB, cv::COLOR_YUV2RGB_NV12},
        {PixelFormat::NV12, PixelFormat::BGRA, cv::COLOR_YUV2BGRA_NV12},
        {PixelFormat::NV12, PixelFormat::GRAY, cv::COLOR_YUV2GRAY_NV12},
        {PixelFormat::I420, PixelFormat::RGB, cv::COLOR_YUV2RGB_I420},
        {PixelFormat::I420, PixelFormat::RGBA, cv::COLOR_YUV2RGBA_I420},
        {PixelFormat::I420, PixelFormat::BGR, cv::COLOR_YUV2BGR_I420},
        {PixelFormat::I420, PixelFormat::GRAY, cv::COLOR_YUV2GRAY_I420},
        {PixelFormat::YUYV, PixelFormat::RGB, cv::COLOR_YUV2RGB_YUYV},
        {PixelFormat::YUYV, PixelFormat::BGRA, cv::COLOR_YUV2BGRA_YUYV},
        {PixelFormat::YUYV, PixelFormat::GRAY, cv::COLOR_YUV2GRAY_YUYV},
        {PixelFormat::BGR, PixelFormat::GRAY, cv::COLOR_BGR2GRAY},
        {PixelFormat::RGB, PixelFormat::GRAY, cv::COLOR_RGB2GRAY},
        {PixelFormat::BGRA, PixelFormat::GRAY, cv::COLOR_BGRA2GRAY},
        {PixelFormat::RGBA, PixelFormat::GRAY, cv::COLOR_RGBA2GRAY},
        {PixelFormat::BGR, PixelFormat::RGBA, cv::COLOR_BGR2RGBA},
        {PixelFormat::BGRA, PixelFormat::RGB, cv::COLOR_BGRA2RGB},
        {PixelFormat::GRAY, PixelFormat::RGBA, cv::COLOR_GRAY2RGBA},
        {PixelFormat::GRAY, PixelFormat::BGR, cv::COLOR_GRAY2BGR},
    };
    for (const cv::Size s : {cv::Size(64, 48), cv::Size(98, 30)}) {
        for (const auto& c : cases) {
            const te::Frame src = randomFrame(c.from, s, 7);
            te::Frame ours;
            te::convertFrameReference(src, c.to, ours);
            cv::Mat theirs;
            cv::cvtColor(src.pixels, theirs, c.code);
            ASSERT_EQ(theirs.size(), ours.pixels.size()) << name(c.from, c.to, s);
            EXPECT_EQ(cv::norm(theirs, ours.pixels, cv::NORM_INF), 0) << name(c.from, c.to, s);
        }
    }
}

TEST(Conversion, EncodingRoundTripsApproximately) {
    // RGB -> YUV -> RGB on a smooth picture: limited-range 4:2:0 keeps it
    // within a few grey levels.
    te::Frame bgr = te::makeFrame(PixelFormat::BGR, {64, 32});
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 64; ++x)
            bgr.pixels.at<cv::Vec3b>(y, x) = cv::Vec3b(uchar(4 * x), uchar(8 * y), uchar(100 + x));
    for (PixelFormat f :
         {PixelFormat::NV21, PixelFormat::NV12, PixelFormat::I420, PixelFormat::YUYV}) {
        te::Frame yuv, back;
        te::convertFrameReference(bgr, f, yuv);
        te::convertFrameReference(yuv, PixelFormat::BGR, back);
        EXPECT_LE(cv::norm(back.pixels, bgr.pixels, cv::NORM_INF), 6) << te::toString(f);
    }
}

// ---------------------------------------------- fast and parallel = reference

const std::vector<cv::Size> kEven = {{2, 2}, {16, 2}, {18, 4}, {34, 6}, {50, 38}, {322, 242}};
const std::vector<cv::Size> kOdd = {{1, 1}, {3, 5}, {31, 17}, {33, 8}, {2, 3}, {66, 7}};

TEST(Conversion, FastEqualsReferenceForEveryFormatPair) {
    for (Kernel kernel : kernels()) {
        const Kernel before = te::detail::setConversionKernel(kernel);
        for (const auto& sizes : {kEven, kOdd})
            for (const cv::Size s : sizes)
                for (PixelFormat from : kAll) {
                    if (!fits(from, s))
                        continue;
                    const te::Frame src = randomFrame(from, s, 11 + s.area());
                    for (PixelFormat to : kAll) {
                        if (!fits(to, s))
                            continue;
                        te::Frame ref, fast;
                        te::convertFrameReference(src, to, ref);
                        te::convertFrame(src, to, fast);
                        ASSERT_TRUE(same(ref, fast))
                            << name(from, to, s) << " " << kernelName(kernel);
                    }
                }
        te::detail::setConversionKernel(before);
    }
}

TEST(Conversion, FastPathsAreExactForEveryYuvTriple) {
    // Every (U, V) pair with every Y value: 4096x4096 NV21 where each chroma
    // sample's 2x2 block holds four consecutive Y values and the 65536 (U, V)
    // pairs repeat 64 times with Y shifted by 4. cv::cvtColor (equal to the
    // reference, tested above) is the oracle.
    constexpr int kSide = 4096;
    te::Frame src = te::makeFrame(PixelFormat::NV21, {kSide, kSide});
    for (int y = 0; y < kSide; ++y) {
        uchar* row = src.pixels.ptr<uchar>(y);
        const int rep = y / 64, base = 4 * rep + 2 * (y % 2);
        for (int x = 0; x < kSide; ++x)
            row[x] = uchar(base + x % 2);
    }
    for (int by = 0; by < kSide / 2; ++by) {
        uchar* vu = src.pixels.ptr<uchar>(kSide + by);
        for (int bx = 0; bx < kSide / 2; ++bx) {
            const int pair = (by % 32) * (kSide / 2) + bx;
            vu[2 * bx] = uchar(pair >> 8);      // V
            vu[2 * bx + 1] = uchar(pair & 255); // U
        }
    }
    for (auto [to, code] : {std::pair{PixelFormat::RGBA, int(cv::COLOR_YUV2RGBA_NV21)},
                            std::pair{PixelFormat::BGR, int(cv::COLOR_YUV2BGR_NV21)}}) {
        cv::Mat oracle;
        cv::cvtColor(src.pixels, oracle, code);
        for (Kernel kernel : kernels()) {
            const Kernel before = te::detail::setConversionKernel(kernel);
            te::Frame fast;
            te::convertFrame(src, to, fast);
            te::detail::setConversionKernel(before);
            EXPECT_EQ(cv::norm(fast.pixels, oracle, cv::NORM_INF), 0)
                << te::toString(to) << " " << kernelName(kernel);
        }
    }
}

TEST(Conversion, ParallelEqualsReferenceForEveryThreadCount) {
    std::vector<std::unique_ptr<te::ParallelConverter>> converters;
    for (int threads : {1, 2, 3, 5}) {
        converters.push_back(std::make_unique<te::ParallelConverter>(threads));
        EXPECT_EQ(converters.back()->threads(), threads);
    }
    for (const cv::Size s : {cv::Size(2, 2), cv::Size(34, 6), cv::Size(31, 17), cv::Size(322, 242)})
        for (PixelFormat from : kAll) {
            if (!fits(from, s))
                continue;
            const te::Frame src = randomFrame(from, s, 5);
            for (PixelFormat to : kAll) {
                if (!fits(to, s))
                    continue;
                te::Frame ref;
                te::convertFrameReference(src, to, ref);
                for (auto& conv : converters) {
                    te::Frame par;
                    conv->convert(src, to, par);
                    ASSERT_TRUE(same(ref, par))
                        << name(from, to, s) << " threads " << conv->threads();
                }
            }
        }
}

TEST(Conversion, RegionsOfLargerImagesConvertToo) {
    // Row steps larger than the width (a cv::Mat ROI).
    cv::RNG rng(3);
    for (PixelFormat from :
         {PixelFormat::BGR, PixelFormat::RGBA, PixelFormat::GRAY, PixelFormat::YUYV}) {
        te::Frame big = randomFrame(from, {80, 40}, 9);
        te::Frame roi = big;
        roi.pixels = big.pixels(cv::Rect(6, 3, 50, 30));
        roi.size = {50, 30};
        te::ParallelConverter conv(3);
        for (PixelFormat to : kPacked) {
            te::Frame ref, fast, par;
            te::convertFrameReference(roi, to, ref);
            te::convertFrame(roi, to, fast);
            conv.convert(roi, to, par);
            EXPECT_TRUE(same(ref, fast)) << name(from, to, roi.size);
            EXPECT_TRUE(same(ref, par)) << name(from, to, roi.size);
        }
    }
}

TEST(Conversion, ReusesTheDestinationBuffer) {
    const te::Frame src = randomFrame(PixelFormat::NV21, {64, 48}, 1);
    te::Frame dst;
    te::convertFrame(src, PixelFormat::RGBA, dst);
    const uchar* data = dst.pixels.data;
    te::convertFrame(src, PixelFormat::RGBA, dst);
    EXPECT_EQ(dst.pixels.data, data);
    te::ParallelConverter conv(2);
    conv.convert(src, PixelFormat::RGBA, dst);
    EXPECT_EQ(dst.pixels.data, data);
    // Converting a frame onto itself works (through a temporary).
    te::Frame self = src;
    te::convertFrame(self, PixelFormat::GRAY, self);
    EXPECT_EQ(self.format, PixelFormat::GRAY);
    EXPECT_EQ(self.pixels.size(), cv::Size(64, 48));
}

TEST(Conversion, MetadataFollowsThePixels) {
    te::Frame src = randomFrame(PixelFormat::YUYV, {8, 4}, 1);
    src.index = 42;
    src.timestamp = 1.5;
    src.mediaTime = 0.25;
    src.origin = "camera 0";
    te::Frame dst;
    te::convertFrame(src, PixelFormat::RGB, dst);
    EXPECT_EQ(dst.index, 42);
    EXPECT_EQ(dst.timestamp, 1.5);
    EXPECT_EQ(dst.mediaTime, 0.25);
    EXPECT_EQ(dst.origin, "camera 0");
    EXPECT_EQ(dst.format, PixelFormat::RGB);
}

// ------------------------------------------------------------------ tearing

/// True when every pixel of `f` equals its first pixel.
bool uniform(const te::Frame& f) {
    const cv::Vec4b first = f.pixels.at<cv::Vec4b>(0, 0);
    for (int y = 0; y < f.pixels.rows; ++y) {
        const cv::Vec4b* p = f.pixels.ptr<cv::Vec4b>(y);
        for (int x = 0; x < f.pixels.cols; ++x)
            if (p[x] != first)
                return false;
    }
    return true;
}

TEST(Conversion, ParallelConverterNeverPublishesAHalfConvertedFrame) {
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
    GTEST_SKIP() << "the web build without threads (web-plain) cannot start a thread";
#endif
    // A writer converts solid-colour NV21 frames of alternating colours with
    // four threads and publishes each; a reader checks that every frame it
    // receives is one colour throughout (a torn frame would mix two).
    const cv::Size size(320, 240);
    std::vector<te::Frame> sources;
    for (int c = 0; c < 2; ++c) {
        te::Frame bgr = te::makeFrame(PixelFormat::BGR, size);
        bgr.pixels.setTo(c ? cv::Scalar(240, 30, 20) : cv::Scalar(20, 200, 250));
        te::Frame nv21;
        te::convertFrame(bgr, PixelFormat::NV21, nv21);
        sources.push_back(nv21);
    }
    te::FrameMailbox box;
    std::atomic<int> checked{0}, torn{0};
    std::thread reader([&] {
        te::Frame f;
        while (box.take(f, 5.0)) {
            if (!uniform(f))
                ++torn;
            ++checked;
        }
    });
    te::ParallelConverter conv(4);
    constexpr int kFrames = 400;
    for (int i = 0; i < kFrames; ++i) {
        te::Frame src = sources[i % 2];
        src.index = i;
        ASSERT_TRUE(conv.convertAndPublish(src, PixelFormat::RGBA, box));
    }
    box.close();
    reader.join();
    EXPECT_EQ(torn.load(), 0);
    EXPECT_GT(checked.load(), 0);
    EXPECT_EQ(box.published(), std::uint64_t(kFrames));
    EXPECT_EQ(box.published(), std::uint64_t(checked.load()) + box.dropped());
}

// ------------------------------------------------------------------ mailbox

TEST(FrameMailbox, LatestFrameWinsAndStaleFramesAreCounted) {
    te::FrameMailbox box;
    for (int i = 0; i < 3; ++i) {
        te::Frame f = te::makeFrame(PixelFormat::GRAY, {4, 4});
        f.index = i;
        box.publish(f);
    }
    te::Frame got;
    ASSERT_TRUE(box.tryTake(got));
    EXPECT_EQ(got.index, 2);
    EXPECT_EQ(box.dropped(), 2u);
    EXPECT_FALSE(box.tryTake(got)); // nothing new
    EXPECT_FALSE(box.take(got, 0.01));
}

TEST(FrameMailbox, CloseWakesAWaitingReader) {
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
    GTEST_SKIP() << "the web build without threads (web-plain) cannot start a thread";
#endif
    te::FrameMailbox box;
    std::thread closer([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        box.close();
    });
    te::Frame f;
    EXPECT_FALSE(box.take(f, 10.0));
    closer.join();
    EXPECT_TRUE(box.closed());
    te::Frame g = te::makeFrame(PixelFormat::GRAY, {4, 4});
    EXPECT_FALSE(box.publish(g));
}

TEST(FrameMailbox, NeverRecyclesABufferStillInUse) {
    te::FrameMailbox box;
    te::Frame a = te::makeFrame(PixelFormat::GRAY, {4, 4});
    box.publish(a);
    te::Frame got;
    ASSERT_TRUE(box.tryTake(got));
    const cv::Mat kept = got.pixels; // the consumer keeps a shallow copy
    te::Frame b = te::makeFrame(PixelFormat::GRAY, {4, 4});
    box.publish(b);
    ASSERT_TRUE(box.tryTake(got)); // hands back the buffer `kept` shares
    te::Frame c = te::makeFrame(PixelFormat::GRAY, {4, 4});
    box.publish(c);                      // the producer gets reusable buffers back in `c` ...
    EXPECT_NE(c.pixels.data, kept.data); // ... but never the one still referenced
}

} // namespace
