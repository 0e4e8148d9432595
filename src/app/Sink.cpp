#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#if !defined(__EMSCRIPTEN__)
#include <opencv2/videoio.hpp>
#endif
#include <thirdeye/app/Sink.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>

namespace te {

void prepareOutputFile(const std::filesystem::path& file, const std::string& key) {
    if (file.empty())
        throw Error(key + ": the file name is empty");
    const auto dir = file.parent_path();
    std::error_code ec;
    if (!dir.empty() && !std::filesystem::is_directory(dir, ec)) {
        std::filesystem::create_directories(dir, ec);
        if (ec)
            throw Error(key + ": cannot write '" + file.string() + "': cannot create directory '" +
                        dir.string() + "': " + ec.message());
    }
    if (std::filesystem::is_directory(file, ec))
        throw Error(key + ": cannot write '" + file.string() + "': it is a directory");
    // Make a temporary now (and drop it), so a bad path fails before any work.
    PendingFile probe(file, key);
    probe.temp();
}

void writeImageFile(const std::filesystem::path& file, const cv::Mat& image,
                    const std::string& key) {
    prepareOutputFile(file, key);
    PendingFile pending(file, key);
    bool ok = false;
    try {
        ok = cv::imwrite(pending.temp().string(), image);
    } catch (const cv::Exception& e) {
        throw Error(key + ": cannot write '" + file.string() + "': " + e.err);
    }
    if (!ok)
        throw Error(key + ": cannot write '" + file.string() +
                    "' (OpenCV has no encoder for its extension, or the disk is full)");
    pending.sync();
    pending.commit();
}

#if defined(__EMSCRIPTEN__)
} // namespace te

// The browser build has no OpenCV videoio: output.video says so at once.
namespace cv {
class VideoWriter {};
} // namespace cv

namespace te {

VideoSink::VideoSink(std::filesystem::path file, double fps, std::string codec)
    : m_file(std::move(file)), m_pending(m_file, "output.video"), m_fps(fps),
      m_codec(std::move(codec)) {
    throw Error("output.video: the browser build cannot write video files ('" + m_file.string() +
                "'); use output.images or output.still");
}

VideoSink::~VideoSink() = default;
void VideoSink::write(const cv::Mat&) {}
void VideoSink::close() {
    m_closed = true;
}

#else
VideoSink::VideoSink(std::filesystem::path file, double fps, std::string codec)
    : m_file(std::move(file)), m_pending(m_file, "output.video"), m_fps(fps > 0 ? fps : 30),
      m_codec(std::move(codec)) {
    prepareOutputFile(m_file, "output.video");
    if (m_codec.size() != 4)
        throw Error("output.codec: '" + m_codec + "' is not a FOURCC");
}

VideoSink::~VideoSink() {
    if (m_closed)
        return;
    // Not closed: an error or an interruption. Leave nothing behind that
    // could pass for a finished video (m_pending removes the temporary).
    if (m_writer)
        m_writer->release();
}

void VideoSink::write(const cv::Mat& bgr) {
    if (!m_writer) {
        m_size = bgr.size();
        m_writer = std::make_unique<cv::VideoWriter>();
        const int fourcc = cv::VideoWriter::fourcc(m_codec[0], m_codec[1], m_codec[2], m_codec[3]);
        bool ok = false;
        try {
            ok = m_writer->open(m_pending.temp().string(), fourcc, m_fps, m_size, true);
        } catch (const cv::Exception& e) {
            throw Error("output.video: cannot open '" + m_file.string() + "': " + e.err);
        }
        if (!ok)
            throw Error("output.video: OpenCV cannot write '" + m_file.string() + "' with codec '" +
                        m_codec + "' (" + std::to_string(m_size.width) + "x" +
                        std::to_string(m_size.height) +
                        "); try output.codec = mp4v for .mp4 or MJPG for .avi");
    }
    m_writer->write(bgr);
    ++m_frames;
}

void VideoSink::close() {
    if (m_closed)
        return;
    if (!m_writer) { // no frame at all: no file
        m_closed = true;
        return;
    }
    m_writer->release();
    // cv::VideoWriter reports no write error: check the disk took it all and
    // that the result reads back as a video before it replaces anything.
    m_pending.sync();
    if (!m_pending.direct()) {
        cv::VideoCapture check;
        bool readable = false;
        try {
            readable = check.open(m_pending.temp().string(), cv::CAP_FFMPEG) ||
                       check.open(m_pending.temp().string(), cv::CAP_OPENCV_MJPEG);
        } catch (const cv::Exception&) {
            readable = false;
        }
        if (!readable)
            throw Error("output.video: cannot write '" + m_file.string() +
                        "': the finished file does not read back as a video (the encoder "
                        "failed; the existing file, if any, is kept)");
    }
    m_pending.commit();
    m_closed = true;
}

#endif

std::string VideoSink::describe() const {
    return "video " + m_file.string();
}

Y4mSink::Y4mSink(std::filesystem::path file, double fps)
    : m_file(std::move(file)), m_pending(m_file, "output.video"), m_fps(fps) {
    prepareOutputFile(m_file, "output.video");
}

Y4mSink::~Y4mSink() {
    // Not closed: an error or an interruption; m_pending removes the temporary.
    if (m_out)
        std::fclose(m_out);
}

std::string Y4mSink::header(cv::Size size, double fps) {
    if (!(fps > 0) || !std::isfinite(fps))
        fps = 30;
    // A rational the players agree on: integers as n:1, NTSC rates as n:1001.
    long long num = std::llround(fps * 1000), den = 1000;
    if (std::abs(fps - std::round(fps)) < 1e-6) {
        num = std::llround(fps);
        den = 1;
    } else if (std::abs(fps * 1.001 - std::round(fps * 1.001)) < 1e-4) { // 29.97, 59.94
        num = std::llround(fps * 1.001) * 1000;
        den = 1001;
    }
    return "YUV4MPEG2 W" + std::to_string(size.width) + " H" + std::to_string(size.height) + " F" +
           std::to_string(num) + ":" + std::to_string(den) +
           " Ip A1:1 C420jpeg XCOLORRANGE=LIMITED\n";
}

namespace {

// BT.709 luma and colour differences of an RGB triple (0..255, full range),
// mapped to limited range (Y 16..235, Cb/Cr 16..240 around 128).
constexpr double kR = 0.2126, kB = 0.0722, kG = 1 - kR - kB;

unsigned char clampByte(double v) {
    return static_cast<unsigned char>(std::clamp(std::lround(v), 0L, 255L));
}

} // namespace

std::string Y4mSink::planes(const cv::Mat& bgr) {
    if (bgr.type() != CV_8UC3)
        throw Error("output.video: a .y4m video takes BGR frames (8-bit, 3 channels)");
    const int w = bgr.cols, h = bgr.rows, cw = (w + 1) / 2, ch = (h + 1) / 2;
    std::string out(static_cast<std::size_t>(w) * h + 2 * static_cast<std::size_t>(cw) * ch, '\0');
    auto* y = reinterpret_cast<unsigned char*>(out.data());
    unsigned char* cb = y + static_cast<std::size_t>(w) * h;
    unsigned char* cr = cb + static_cast<std::size_t>(cw) * ch;
    // Luma in 16.16 fixed point (the float formula, rounded, for every
    // input: the weights sum to 219/255 as closely as 16 bits allow).
    constexpr double scale = 219.0 / 255.0 * 65536;
    constexpr auto wR = static_cast<std::uint32_t>(kR * scale + 0.5);
    constexpr auto wB = static_cast<std::uint32_t>(kB * scale + 0.5);
    constexpr auto wG = static_cast<std::uint32_t>(scale + 0.5) - wR - wB;
    for (int r = 0; r < h; ++r) {
        const auto* p = bgr.ptr<unsigned char>(r);
        unsigned char* yr = y + static_cast<std::size_t>(r) * w;
        for (int c = 0; c < w; ++c, p += 3)
            yr[c] = static_cast<unsigned char>(
                (wR * p[2] + wG * p[1] + wB * p[0] + (16u << 16) + (1u << 15)) >> 16);
    }
    // Chroma of the 2x2 block's mean colour (an odd last row or column
    // averages what there is): centred between the luma samples, C420jpeg.
    for (int r = 0; r < ch; ++r) {
        for (int c = 0; c < cw; ++c) {
            double sb = 0, sg = 0, sr = 0;
            int n = 0;
            for (int dr = 0; dr < 2 && 2 * r + dr < h; ++dr) {
                const auto* p = bgr.ptr<unsigned char>(2 * r + dr);
                for (int dc = 0; dc < 2 && 2 * c + dc < w; ++dc, ++n) {
                    const auto* q = p + 3 * (2 * c + dc);
                    sb += q[0];
                    sg += q[1];
                    sr += q[2];
                }
            }
            sb /= n;
            sg /= n;
            sr /= n;
            const double luma = kR * sr + kG * sg + kB * sb;
            const std::size_t i = static_cast<std::size_t>(r) * cw + c;
            cb[i] = clampByte(128 + 224.0 / 255.0 * (sb - luma) / (2 * (1 - kB)));
            cr[i] = clampByte(128 + 224.0 / 255.0 * (sr - luma) / (2 * (1 - kR)));
        }
    }
    return out;
}

void Y4mSink::put(const std::string& bytes) {
    errno = 0;
    if (std::fwrite(bytes.data(), 1, bytes.size(), m_out) != bytes.size())
        throw Error("output.video: cannot write '" + m_file.string() +
                    "': " + std::strerror(errno != 0 ? errno : EIO) +
                    " (the existing file, if any, is kept)");
}

void Y4mSink::write(const cv::Mat& bgr) {
    if (m_closed)
        throw Error("output.video: '" + m_file.string() + "' is already closed");
    if (!m_out) {
        m_size = bgr.size();
        m_out = std::fopen(m_pending.temp().c_str(), "wb");
        if (!m_out)
            throw Error("output.video: cannot write '" + m_file.string() +
                        "': " + std::strerror(errno));
        put(header(m_size, m_fps));
    } else if (bgr.size() != m_size) {
        throw Error("output.video: frame " + std::to_string(m_frames) + " is " +
                    std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) + ", the video " +
                    std::to_string(m_size.width) + "x" + std::to_string(m_size.height));
    }
    m_buffer = "FRAME\n";
    m_buffer += planes(bgr);
    put(m_buffer);
    ++m_frames;
}

void Y4mSink::close() {
    if (m_closed)
        return;
    m_closed = true;
    if (!m_out) // no frame at all: no file
        return;
    errno = 0;
    const bool flushed = std::fflush(m_out) == 0;
    const int flushErrno = errno;
    const bool closed = std::fclose(m_out) == 0;
    m_out = nullptr;
    if (!flushed || !closed)
        throw Error("output.video: cannot write '" + m_file.string() + "': " +
                    std::strerror(flushErrno != 0 ? flushErrno
                                  : errno != 0    ? errno
                                                  : EIO) +
                    " (the existing file, if any, is kept)");
    m_pending.sync();
    m_pending.commit();
}

std::unique_ptr<Sink> openVideoSink(const std::filesystem::path& file, double fps,
                                    const std::string& codec) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".y4m")
        return std::make_unique<Y4mSink>(file, fps);
    return std::make_unique<VideoSink>(file, fps, codec);
}

ImageSequenceSink::ImageSequenceSink(std::string pattern, int first)
    : m_pattern(std::move(pattern)), m_next(first) {
    char name[4096];
    std::snprintf(name, sizeof name, m_pattern.c_str(), m_next);
    prepareOutputFile(name, "output.images");
}

void ImageSequenceSink::write(const cv::Mat& bgr) {
    char name[4096];
    std::snprintf(name, sizeof name, m_pattern.c_str(), m_next++);
    writeImageFile(name, bgr, "output.images");
}

} // namespace te
