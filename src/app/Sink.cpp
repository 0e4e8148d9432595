#include <cerrno>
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
    // Encoded in memory and written through PendingFile's checked writes:
    // cv::imwrite reports a failed write only as `false` (and deletes the
    // file), without the reason.
    std::vector<unsigned char> encoded;
    bool ok = false;
    try {
        ok = cv::imencode(file.extension().string(), image, encoded);
    } catch (const cv::Exception& e) {
        throw Error(key + ": cannot write '" + file.string() + "': " + e.err);
    }
    if (!ok)
        throw Error(key + ": cannot write '" + file.string() +
                    "' (OpenCV has no encoder for its extension)");
    PendingFile pending(file, key);
    pending.write({reinterpret_cast<const char*>(encoded.data()), encoded.size()});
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
