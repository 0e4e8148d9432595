// LiveSource: a source whose frames arrive in real time (a camera, a stream).
// A capture thread pulls frames from a FrameGrabber as fast as they come and
// hands each to a FrameMailbox; read() takes the newest complete frame, so
// a slow reader gets the latest picture and stale frames are dropped (and
// counted), never queued. When the grabber stops (unplugged, end of stream)
// or nothing arrives for `timeout` seconds, read() returns false with
// state() == Failed and error() saying what happened, so the app can stop
// cleanly. The destructor stops and joins the thread.
//
// A new live device is one FrameGrabber: grab() blocks until a frame is
// there and fills it (pixels, format, size), or returns false when the
// device is gone (describe it with lastError()).
//
//   te::LiveSource live(std::make_unique<MyGrabber>(), {"my device", 2.0});
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thirdeye/input/FrameMailbox.hpp>
#include <thirdeye/input/FrameSource.hpp>
#include <thread>

namespace te {

/// Blocking frame capture from a device, run on LiveSource's thread.
class FrameGrabber {
public:
    virtual ~FrameGrabber() = default;
    /// Blocks until the next frame; false when no more will come.
    virtual bool grab(Frame& frame) = 0;
    /// Why grab() returned false.
    virtual std::string lastError() const { return "the device stopped delivering frames"; }
};

/// How a LiveSource names itself and when it gives up.
struct LiveOptions {
    std::string name = "live source"; ///< "camera 0": names it in messages
    std::string mode = "camera";      ///< SourceInfo::mode
    double timeout = 2.0;             ///< seconds without a frame before read() fails
    double fps = 0;                   ///< nominal rate for SourceInfo (0 = unknown)
    OnError onError = OnError::Error; ///< what a bad frame does
};

/// A live source: grabs frames on its own thread; read() takes the newest
/// and stale ones are dropped.
class LiveSource : public FrameSource {
public:
    /// Starts the capture thread around `grabber`.
    LiveSource(std::unique_ptr<FrameGrabber> grabber, LiveOptions options);
    ~LiveSource() override;

    SourceInfo info() const override;
    std::int64_t position() const override { return m_captured.load(); }
    /// Frames captured but replaced by newer ones before read() took them.
    std::uint64_t dropped() const { return m_mailbox.dropped(); }

protected:
    bool readFrame(Frame& frame) override;
    /// Stops and joins the capture thread (derived classes call it first in
    /// their destructor when the grabber depends on their members).
    void stop();

private:
    void captureLoop();

    std::unique_ptr<FrameGrabber> m_grabber;
    LiveOptions m_options;
    FrameMailbox m_mailbox;
    std::atomic<bool> m_stop{false};
    std::atomic<std::int64_t> m_captured{0};
    mutable std::mutex m_mutex; ///< guards m_threadError, m_size
    std::string m_threadError;
    cv::Size m_size;
    double m_start = -1;
    std::thread m_thread;
};

} // namespace te
