// WebCameraSource: the browser's camera as a FrameSource (input.mode =
// camera in the web build). The page's JavaScript opens the camera
// (getUserMedia, web/thirdeye.js) and plays it in a <video>; this class takes
// each new video frame on the browser thread with capture():
//
//   video --texImage2D--> RGBA texture (the background: no JavaScript copy)
//         --luma shader--> R8 framebuffer --glReadPixels(GL_RED)--> grey Frame
//
// so the tracker gets one byte per pixel computed on the GPU. Frames go
// through a FrameMailbox: read() takes the newest (the pipeline's worker
// thread may wait in it; the browser thread never waits). The colour
// textures of the last few frames are kept, so the background drawn with a
// pipelined (one frame late) result is the picture it was tracked on.
//
// A video frame is taken once: the page's requestVideoFrameCallback (where
// the browser has it) or a change of the video's currentTime says there is a
// new one. Needs the GL context current on the calling thread for capture().
//
//   te::WebCameraSource cam({});
//   if (cam.capture()) { te::Frame f; cam.read(f); ... }   // browser thread
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <thirdeye/input/FrameMailbox.hpp>
#include <thirdeye/input/FrameSource.hpp>

namespace te {

/// How the browser camera source describes itself.
struct WebCameraOptions {
    std::string name = "camera"; ///< for messages ("camera: ...")
    double fps = 30;             ///< nominal, for SourceInfo
};

/// The page's camera as a FrameSource (input.mode = camera in the browser;
/// see the top of this file).
class WebCameraSource final : public FrameSource {
public:
    /// Throws te::Error when the page has no playing camera (the reason the
    /// page gave: permission denied, no device, insecure context, ...).
    explicit WebCameraSource(WebCameraOptions options = {});
    ~WebCameraSource() override;

    SourceInfo info() const override;
    std::int64_t position() const override { return m_captured; }

    /// Browser thread: when the video has a frame not taken yet, uploads it,
    /// computes grey, reads it back and publishes it; false when there is
    /// nothing new (or the camera stopped).
    bool capture();
    /// True once the camera's track has ended (unplugged, permission
    /// revoked): capture() takes nothing more, the last frame's texture stays.
    bool ended() const;
    /// The colour texture (GL name) of the captured frame `index`, bottom-up
    /// rows, and its size; 0 when that frame's texture was reused already.
    unsigned textureFor(std::int64_t index, cv::Size& size) const;
    /// Milliseconds the last capture() spent in JavaScript (the video
    /// upload) and in total.
    double lastJsMs() const { return m_jsMs; }
    double lastCaptureMs() const { return m_captureMs; } ///< the last capture() in all, ms

protected:
    bool readFrame(Frame& frame) override;

private:
    struct Gl;
    static constexpr int kTextures = 4; // >= pipeline depth + 2: frames ahead, shown, captured
    WebCameraOptions m_options;
    std::unique_ptr<Gl> m_gl;
    FrameMailbox m_mailbox;
    Frame m_work; // filled by capture(), swapped into the mailbox
    std::array<std::int64_t, kTextures> m_textureFrame{};
    std::array<cv::Size, kTextures> m_textureSize{};
    std::int64_t m_captured = 0;
    cv::Size m_size;
    double m_start = -1, m_jsMs = 0, m_captureMs = 0;
};

} // namespace te
