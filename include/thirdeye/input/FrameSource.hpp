// FrameSource: where frames come from — one interface for the camera, a video
// file, an image list, the synthetic scene, or a new kind of source (a
// network stream, a depth camera: one new class deriving from this one).
//
// read() fills the caller's Frame, reusing its buffers — but never pixels
// still referenced elsewhere: a copy of a previous Frame you kept stays
// intact (that read() then allocates a new buffer). It
// returns false at the end of the stream — state() then says Ended, or
// Failed when a live source stopped delivering, with error() saying why.
// Bad input a user can cause (a corrupt image, an empty frame) throws
// te::Error naming the file and the reason, or, with OnError::Skip, logs a
// warning and delivers the next good frame instead.
//
// File and synthetic sources deliver every frame, in order, identically on
// every run; live sources deliver the newest frame and drop stale ones.
// The base class does the bookkeeping every source shares: the zero-size
// check, the conversion to the requested pixel format and next()/previous().
// Not thread-safe: one reader.
//
//   auto source = te::makeFrameSource(te::inputOptions(config));
//   te::Frame frame;
//   while (source->read(frame)) process(frame);
//   if (source->state() == te::SourceState::Failed) te::logError(source->error());
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <thirdeye/input/Frame.hpp>

namespace te {

/// Where a source stands: delivering, at its end, or stopped by an error.
enum class SourceState { Running, Ended, Failed };
/// What a source does with bad input: stop with a te::Error, or warn and go on.
enum class OnError { Error, Skip };

template <>
struct EnumNames<SourceState> {
    static constexpr const char* kind = "source state";
    static constexpr EnumName<SourceState> table[] = {{SourceState::Running, "running"},
                                                      {SourceState::Ended, "ended"},
                                                      {SourceState::Failed, "failed"}};
};
template <>
struct EnumNames<OnError> {
    static constexpr const char* kind = "error policy";
    static constexpr EnumName<OnError> table[] = {{OnError::Error, "error"},
                                                  {OnError::Skip, "skip"}};
};

/// What a source is, for messages, the UI and the pipeline.
struct SourceInfo {
    std::string mode;             ///< "camera", "video", "image", "synthetic", ...
    std::string name;             ///< file, "camera 0", "synthetic": for messages and the UI
    cv::Size size;                ///< frame size (of the last frame for image lists)
    double fps = 0;               ///< frames per second; 0 when unknown
    std::int64_t frameCount = -1; ///< frames in the stream; -1 when unknown or endless
    bool live = false;            ///< frames arrive in real time and are dropped if not read
    bool seekable = false;        ///< seek(), next() and previous() work
};

/// Where frames come from (see the top of this file).
class FrameSource {
public:
    virtual ~FrameSource();

    /// The next frame; false at the end (see state()).
    bool read(Frame& frame);

    virtual SourceInfo info() const = 0;          ///< what the source is
    SourceState state() const { return m_state; } ///< running, ended or failed
    /// Why the source failed (state() == Failed), else empty.
    const std::string& error() const { return m_error; }
    /// Index of the frame the next read() delivers.
    virtual std::int64_t position() const = 0;
    /// Makes frame `index` the next one read() delivers (and the source
    /// Running again); throws te::Error when not seekable or out of range.
    virtual void seek(std::int64_t index);

    /// The frame after / before the one last delivered (wrapping around at
    /// the ends when the length is known) — switches images at run time.
    void next() { step(+1); }
    void previous() { step(-1); } ///< see next()

    /// Frames are converted to `format` after reading (nullopt: as decoded).
    void setOutputFormat(std::optional<PixelFormat> format) { m_outputFormat = format; }
    std::optional<PixelFormat> outputFormat() const {
        return m_outputFormat;
    } ///< see setOutputFormat()
    /// What bad input does: throw, or warn and skip it.
    void setOnError(OnError policy) { m_onError = policy; }
    OnError onError() const { return m_onError; } ///< see setOnError()
    /// Frames delivered so far.
    std::int64_t delivered() const { return m_delivered; }

protected:
    /// Reads the next frame as decoded. Returns false at the end, after
    /// calling end() or fail().
    virtual bool readFrame(Frame& frame) = 0;

    void end() { m_state = SourceState::Ended; } ///< marks the stream as ended
    void fail(std::string why);                  ///< marks the source as failed, `why` for error()
    /// Running again (after a seek).
    void resume() {
        m_state = SourceState::Running;
        m_error.clear();
    }
    /// Reports bad input: throws te::Error(message) under OnError::Error,
    /// logs it as a warning (", skipping") under OnError::Skip.
    void badInput(const std::string& message) const;

private:
    void step(int delta);

    SourceState m_state = SourceState::Running;
    std::string m_error;
    std::optional<PixelFormat> m_outputFormat;
    OnError m_onError = OnError::Error;
    std::int64_t m_delivered = 0;
    std::int64_t m_lastIndex = -1;
    Frame m_decoded; ///< scratch for the format conversion
};

} // namespace te
