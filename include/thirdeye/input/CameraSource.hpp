// CameraSource: a camera by index through OpenCV's V4L2 backend, on its own
// capture thread (a LiveSource: the newest frame wins, stale ones are dropped).
//
// The device node is checked before anything is opened, so a missing camera
// is reported at once — "no camera at index 0: /dev/video0 does not exist" —
// instead of hanging. The requested size and rate are asked for; info()
// reports what the driver actually gave. When the camera stops delivering
// (unplugged) read() returns false with state() Failed and error() saying so.
// Frames are BGR.
//
//   te::CameraSource camera({0, {1280, 720}, 30});
#pragma once

#include <memory>
#include <string>
#include <thirdeye/input/LiveSource.hpp>

namespace te {

/// Which camera and what to ask it for (input.camera*).
struct CameraOptions {
    int index = 0;                    ///< cv::VideoCapture index (0: the first camera)
    cv::Size size{1920, 1080};        ///< requested, px
    double fps = 30;                  ///< requested
    double timeout = 2.0;             ///< seconds without a frame before it counts as stopped
    OnError onError = OnError::Error; ///< what a bad frame does
};

/// A live camera through cv::VideoCapture, captured on its own thread.
class CameraSource : public LiveSource {
public:
    /// Opens the camera; throws te::Error naming it when it cannot.
    explicit CameraSource(const CameraOptions& options);
    ~CameraSource() override;

    /// The size the driver delivers (may differ from the request).
    cv::Size actualSize() const { return m_actual; }
    double actualFps() const { return m_actualFps; } ///< the rate the driver reports

    struct Opened; ///< the device, opened before the capture thread starts

private:
    CameraSource(const CameraOptions& options, std::unique_ptr<Opened> opened);

    cv::Size m_actual;
    double m_actualFps = 0;
};

/// "/dev/video<index>" (where V4L2 cameras appear on Linux).
std::string cameraDevicePath(int index);

} // namespace te
