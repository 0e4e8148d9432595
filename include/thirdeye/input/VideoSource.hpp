// VideoSource: frames from a video file, through OpenCV's FFmpeg backend
// (any container and codec FFmpeg reads; OpenCV's own MJPEG reader as a
// fallback). Reports the file's frame rate so an app can pace itself to it
// (thesis Program 8), loops or ends cleanly, and seeks to a frame.
//
// The file is checked when the source opens — missing, empty, unreadable,
// or without one decodable frame are te::Errors naming it. Containers may
// report more frames than decode (seen: 278 reported, 272 read); the stream
// then simply ends where decoding ends, with a warning. Frames are BGR,
// frame.index is the frame number, mediaTime = index / fps.
//
//   te::VideoSource video({"clip.mp4", /*loop*/ false});
//   double fps = video.info().fps;
#pragma once

#include <memory>
#include <string>
#include <thirdeye/input/FrameSource.hpp>

namespace cv {
class VideoCapture;
}

namespace te {

/// The video file to play and how.
struct VideoFileOptions {
    std::string file;                 ///< any format FFmpeg reads
    bool loop = false;                ///< after the last frame, start again (else the stream ends)
    OnError onError = OnError::Error; ///< what a bad frame does
};

/// A video file through cv::VideoCapture (FFmpeg).
class VideoSource : public FrameSource {
public:
    /// Opens the file; throws te::Error naming it when it cannot be played.
    explicit VideoSource(VideoFileOptions options);
    ~VideoSource() override;

    SourceInfo info() const override;
    std::int64_t position() const override { return m_position; }
    /// Moves to frame `index` (0 <= index < reported frame count).
    void seek(std::int64_t index) override;

protected:
    bool readFrame(Frame& frame) override;

private:
    void open();

    VideoFileOptions m_options;
    std::unique_ptr<cv::VideoCapture> m_capture;
    double m_fps = 0;
    std::int64_t m_reportedFrames = -1;
    std::int64_t m_position = 0;
    cv::Size m_size;
    bool m_havePending = false; ///< the first frame, read when opening
    cv::Mat m_pending;
    bool m_warnedShort = false;
};

} // namespace te
