// Sink: where rendered frames go besides the window — a video file
// (cv::VideoWriter), an uncompressed YUV4MPEG2 file (.y4m, written by
// ThirdEye itself) or a PNG sequence. Chosen by the `output` group.
//
// Files never pose as results before they are complete: a video is written
// under a temporary name ("demo.partial.mp4") and renamed when close()
// finishes it; each PNG is written as "<name>.partial.png" and renamed. A
// sink destroyed without close() (an exception, a crash) removes its
// temporary file. Errors a user can cause (a directory that cannot be
// created, a codec the build lacks) throw te::Error naming the output key.
//
//   te::VideoSink video("out/demo.mp4", 30, "mp4v");
//   video.write(bgr);            // opens on the first frame, with its size
//   video.close();               // out/demo.mp4 now exists, complete
//
//   auto sink = te::openVideoSink("out/cam.y4m", 30, "mp4v"); // a Y4mSink (codec unused)
#pragma once

#include <cstdio>
#include <filesystem>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>
#include <thirdeye/core/AtomicFile.hpp>

namespace cv {
class VideoWriter;
}

namespace te {

/// Where rendered frames go besides the window (see the top of this file).
class Sink {
public:
    virtual ~Sink() = default;
    /// One BGR frame (CV_8UC3); all frames of a sink have one size.
    virtual void write(const cv::Mat& bgr) = 0;
    /// Finishes the output and moves it to its final name.
    virtual void close() = 0;
    /// What it writes, for messages ("video out/demo.mp4").
    virtual std::string describe() const = 0;
};

/// Writes the frames as a video file, renamed into place by close().
class VideoSink final : public Sink {
public:
    /// Checks at once that `file` can be written (creating its directory).
    VideoSink(std::filesystem::path file, double fps, std::string codec = "mp4v");
    ~VideoSink() override;
    void write(const cv::Mat& bgr) override;
    void close() override;
    std::string describe() const override;
    std::int64_t framesWritten() const { return m_frames; } ///< frames written so far

private:
    std::filesystem::path m_file;
    PendingFile m_pending;         ///< the video is written under its temporary name
    [[maybe_unused]] double m_fps; // unused in the browser build (no videoio)
    std::string m_codec;
    std::unique_ptr<cv::VideoWriter> m_writer;
    cv::Size m_size;
    std::int64_t m_frames = 0;
    bool m_closed = false;
};

/// YUV4MPEG2 (.y4m), the file Chromium's fake camera plays
/// (--use-file-for-fake-video-capture): header
/// "YUV4MPEG2 W<w> H<h> F<num>:<den> Ip A1:1 C420jpeg XCOLORRANGE=LIMITED",
/// then per frame "FRAME\n", the Y plane (w x h) and the Cb and Cr planes
/// (ceil(w/2) x ceil(h/2), each the mean of a 2x2 block, hence C420jpeg's
/// centred chroma). Colours are BT.709 limited range (Y 16..235, Cb/Cr
/// 16..240), which is how Chromium (and ffmpeg, told by XCOLORRANGE) reads
/// such files, so a player shows the original RGB to within rounding.
/// Every write is checked; the file is written under its temporary name and
/// renamed by close(), so a failed run keeps the previous file.
class Y4mSink final : public Sink {
public:
    /// Checks at once that `file` can be written (creating its directory).
    Y4mSink(std::filesystem::path file, double fps);
    ~Y4mSink() override;
    void write(const cv::Mat& bgr) override;
    void close() override;
    std::string describe() const override { return "video " + m_file.string(); }
    std::int64_t framesWritten() const { return m_frames; } ///< frames written so far

    /// The header line (with its '\n') for a `size` frame at `fps`
    /// (30 when fps <= 0; 29.97 is written as 30000:1001).
    static std::string header(cv::Size size, double fps);
    /// One frame's planes (Y, Cb, Cr) in the layout above.
    static std::string planes(const cv::Mat& bgr);

private:
    std::filesystem::path m_file;
    PendingFile m_pending;
    double m_fps;
    std::FILE* m_out = nullptr;
    cv::Size m_size;
    std::int64_t m_frames = 0;
    bool m_closed = false;
    std::string m_buffer; // one frame's planes, reused
    void put(const std::string& bytes);
};

/// The sink for output.video: a Y4mSink for a .y4m file (`codec` unused),
/// else a VideoSink.
std::unique_ptr<Sink> openVideoSink(const std::filesystem::path& file, double fps,
                                    const std::string& codec);

/// Writes each frame as a numbered PNG file.
class ImageSequenceSink final : public Sink {
public:
    /// `pattern` holds one printf integer field ("out/frame_%04d.png");
    /// frames are numbered from `first`.
    explicit ImageSequenceSink(std::string pattern, int first = 0);
    void write(const cv::Mat& bgr) override;
    void close() override {}
    std::string describe() const override { return "images " + m_pattern; }

private:
    std::string m_pattern;
    int m_next;
};

/// Creates the parent directory of `file` and checks it can be written;
/// throws te::Error "<key>: cannot write '<file>': <reason>".
void prepareOutputFile(const std::filesystem::path& file, const std::string& key);
/// Writes an image (format from the extension) through its temporary name
/// (te::partialPath) and a rename.
void writeImageFile(const std::filesystem::path& file, const cv::Mat& image,
                    const std::string& key);

} // namespace te
