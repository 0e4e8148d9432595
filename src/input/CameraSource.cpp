#include <filesystem>
#include <memory>
#include <opencv2/videoio.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/input/CameraSource.hpp>

namespace te {
namespace {

class V4l2Grabber : public FrameGrabber {
public:
    V4l2Grabber(std::unique_ptr<cv::VideoCapture> capture, std::string name)
        : m_capture(std::move(capture)), m_name(std::move(name)) {}

    bool grab(Frame& frame) override {
        if (!m_capture->read(frame.pixels))
            return false;
        frame.format = PixelFormat::BGR;
        frame.size = frame.pixels.size();
        frame.origin = m_name;
        frame.truth.reset();
        return true;
    }
    std::string lastError() const override {
        return "the driver returned no frame (unplugged, or in use by another program?)";
    }

private:
    std::unique_ptr<cv::VideoCapture> m_capture;
    std::string m_name;
};

struct OpenedDevice {
    std::unique_ptr<cv::VideoCapture> capture;
    cv::Size size;
    double fps = 0;
};

OpenedDevice openCamera(const CameraOptions& o) {
    const std::string name = "camera " + std::to_string(o.index);
    if (o.index < 0)
        throw Error("input.cameraindex: " + std::to_string(o.index) +
                    " is not a camera index (0, 1, ...)");
    const std::string dev = cameraDevicePath(o.index);
    std::error_code ec;
    if (!std::filesystem::exists(dev, ec))
        throw Error("no camera at index " + std::to_string(o.index) + ": " + dev +
                    " does not exist");
    OpenedDevice r;
    r.capture = std::make_unique<cv::VideoCapture>();
    try {
        r.capture->open(o.index, cv::CAP_V4L2);
    } catch (const cv::Exception& e) {
        throw Error(name + " (" + dev + ") could not be opened: " + e.msg);
    }
    if (!r.capture->isOpened())
        throw Error(name + " (" + dev +
                    ") could not be opened: not a capture device, or in use by another program");
    r.capture->set(cv::CAP_PROP_FRAME_WIDTH, o.size.width);
    r.capture->set(cv::CAP_PROP_FRAME_HEIGHT, o.size.height);
    r.capture->set(cv::CAP_PROP_FPS, o.fps);
    r.size = cv::Size(int(r.capture->get(cv::CAP_PROP_FRAME_WIDTH)),
                      int(r.capture->get(cv::CAP_PROP_FRAME_HEIGHT)));
    r.fps = r.capture->get(cv::CAP_PROP_FPS);
    if (r.size != o.size)
        logInfo(name + ": asked for " + std::to_string(o.size.width) + "x" +
                std::to_string(o.size.height) + ", the driver gives " +
                std::to_string(r.size.width) + "x" + std::to_string(r.size.height));
    return r;
}

LiveOptions liveOptions(const CameraOptions& o, double fps) {
    LiveOptions l;
    l.name = "camera " + std::to_string(o.index);
    l.mode = "camera";
    l.timeout = o.timeout;
    l.fps = fps;
    l.onError = o.onError;
    return l;
}

} // namespace

std::string cameraDevicePath(int index) {
    return "/dev/video" + std::to_string(index);
}

struct CameraSource::Opened {
    std::unique_ptr<FrameGrabber> grabber;
    cv::Size size;
    double fps = 0;
};

CameraSource::CameraSource(const CameraOptions& options)
    : CameraSource(options, [&] {
          // Open first, so a missing camera is an error before any thread starts.
          OpenedDevice op = openCamera(options);
          auto o = std::make_unique<Opened>();
          o->grabber = std::make_unique<V4l2Grabber>(std::move(op.capture),
                                                     "camera " + std::to_string(options.index));
          o->size = op.size;
          o->fps = op.fps;
          return o;
      }()) {}

CameraSource::CameraSource(const CameraOptions& options, std::unique_ptr<Opened> opened)
    : LiveSource(std::move(opened->grabber),
                 liveOptions(options, opened->fps > 0 ? opened->fps : options.fps)),
      m_actual(opened->size), m_actualFps(opened->fps) {}

CameraSource::~CameraSource() {
    stop();
}

} // namespace te
