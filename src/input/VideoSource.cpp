#include <cmath>
#include <filesystem>
#include <opencv2/videoio.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/core/Stats.hpp>
#include <thirdeye/input/VideoSource.hpp>

namespace te {
namespace {

constexpr const char* kKey = "input.videofile";

} // namespace

VideoSource::VideoSource(VideoFileOptions options) : m_options(std::move(options)) {
    setOnError(m_options.onError);
    const std::string& f = m_options.file;
    const std::string prefix = std::string(kKey) + ": cannot open '" + f + "': ";
    if (f.empty())
        throw Error(std::string(kKey) + " is empty: give the video file to read");
    std::error_code ec;
    if (!std::filesystem::exists(f, ec))
        throw Error(prefix + "no such file");
    if (std::filesystem::is_directory(f, ec))
        throw Error(prefix + "it is a directory");
    if (std::filesystem::file_size(f, ec) == 0)
        throw Error(prefix + "the file is empty (0 bytes)");
    open();
    if (!m_capture->read(m_pending) || m_pending.empty())
        throw Error(prefix + "no frame could be decoded (an empty or truncated video?)");
    m_havePending = true;
    m_size = m_pending.size();
}

VideoSource::~VideoSource() = default;

void VideoSource::open() {
    const std::string& f = m_options.file;
    m_capture = std::make_unique<cv::VideoCapture>();
    try {
        if (!m_capture->open(f, cv::CAP_FFMPEG))
            m_capture->open(f, cv::CAP_OPENCV_MJPEG);
    } catch (const cv::Exception& e) {
        throw Error(std::string(kKey) + ": cannot open '" + f + "' as a video: " + e.msg);
    }
    if (!m_capture->isOpened())
        throw Error(std::string(kKey) + ": cannot open '" + f +
                    "' as a video: OpenCV/FFmpeg cannot read it (corrupt, truncated or an "
                    "unsupported format)");
    const double fps = m_capture->get(cv::CAP_PROP_FPS);
    m_fps = std::isfinite(fps) && fps > 0 && fps < 1000 ? fps : 0;
    const double count = m_capture->get(cv::CAP_PROP_FRAME_COUNT);
    m_reportedFrames = std::isfinite(count) && count > 0 ? std::int64_t(count) : -1;
    m_position = 0;
}

SourceInfo VideoSource::info() const {
    SourceInfo i;
    i.mode = "video";
    i.name = m_options.file;
    i.size = m_size;
    i.fps = m_fps;
    i.frameCount = m_reportedFrames;
    i.seekable = m_reportedFrames > 0;
    return i;
}

void VideoSource::seek(std::int64_t index) {
    if (m_reportedFrames <= 0)
        throw Error(std::string(kKey) + ": '" + m_options.file +
                    "' does not report its length, so it cannot seek");
    if (index < 0 || index >= m_reportedFrames)
        throw Error(std::string(kKey) + ": frame " + std::to_string(index) +
                    " is out of range 0.." + std::to_string(m_reportedFrames - 1) + " of '" +
                    m_options.file + "'");
    m_havePending = false;
    if (index == 0) {
        open(); // rewinding by reopening is exact with every backend
    } else if (!m_capture->set(cv::CAP_PROP_POS_FRAMES, double(index))) {
        throw Error(std::string(kKey) + ": '" + m_options.file + "' cannot seek to frame " +
                    std::to_string(index));
    }
    m_position = index;
    resume();
}

bool VideoSource::readFrame(Frame& frame) {
    for (int attempt = 0; attempt < 2; ++attempt) {
        bool ok;
        if (m_havePending) {
            m_pending.copyTo(frame.pixels);
            m_havePending = false;
            ok = true;
        } else {
            ok = m_capture->read(frame.pixels);
        }
        if (ok) {
            frame.format = PixelFormat::BGR;
            frame.size = frame.pixels.size();
            frame.index = m_position;
            frame.origin = m_options.file;
            frame.timestamp = nowSeconds();
            frame.mediaTime = m_fps > 0 ? double(m_position) / m_fps : 0;
            frame.truth.reset();
            if (!frame.pixels.empty())
                m_size = frame.size;
            ++m_position;
            return true;
        }
        // End of the decodable stream.
        if (m_reportedFrames > 0 && m_position < m_reportedFrames && !m_warnedShort) {
            logWarning(std::string(kKey) + ": '" + m_options.file + "' ended after " +
                       std::to_string(m_position) + " frames although it reports " +
                       std::to_string(m_reportedFrames) +
                       " (truncated, or a container that "
                       "overstates its length)");
            m_warnedShort = true;
        }
        if (!m_options.loop || m_position == 0)
            break;
        open();
    }
    end();
    return false;
}

} // namespace te
