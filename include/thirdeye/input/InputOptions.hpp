// InputOptions: the `input` group of the configuration (thesis Program 6 plus
// what ThirdEye adds), and the factory that turns it into a FrameSource.
//
//   input = {
//       mode = synthetic;            # camera | video | image | synthetic
//       cameraindex = 0;
//       size = { width = 1920; height = 1080; }
//       videofile = video_fhd_01.mp4;
//       imagelist = an_image.jpg, image_hd.png;
//       synthetic = { trajectory = { mode = sweep; } }
//   }
//
// declareInputParameters() declares every key (defaults, ranges, units,
// docs: see docs/configuration.md) and the `limits` group of caps on what
// loaders read (docs/reliability.md); inputOptions() reads a validated list
// back; makeFrameSource() opens the chosen source (te::Error when it cannot).
//
//   te::InputOptions o = te::inputOptions(config);
//   std::unique_ptr<te::FrameSource> source = te::makeFrameSource(o);
#pragma once

#include <memory>
#include <string>
#include <thirdeye/core/InputFile.hpp>
#include <thirdeye/input/FrameSource.hpp>
#include <thirdeye/input/SyntheticScene.hpp>
#include <vector>

namespace te {

class Schema;
class ParameterList;

/// Every input setting (the `input` group); makeFrameSource() builds the source.
struct InputOptions {
    /// Where frames come from.
    enum class Mode { Camera, Video, Image, Synthetic };
    Mode mode = Mode::Synthetic; ///< the kind of source
    int cameraIndex = 0;         ///< camera: cv::VideoCapture index
    cv::Size size{1920, 1080};   ///< camera: requested; synthetic: rendered; files: as stored
    double fps = 30;             ///< camera: requested; synthetic and images: nominal rate
    std::string videoFile;       ///< video: the file played
    std::vector<std::string> imageList; ///< image: the files shown, in order
    bool loop = false;                  ///< files and synthetic: start again at the end
    OnError onError = OnError::Error;   ///< bad input: stop with an error, or warn and skip
    /// Frames are delivered in this format (converted from what was decoded).
    PixelFormat pixelFormat = PixelFormat::BGR;
    bool prefetch = false;    ///< files and synthetic: read the next frame on a thread
    bool imageRepeat = false; ///< image: repeat the current image until switched
    double cameraTimeout = 2; ///< camera: seconds without a frame before it counts as stopped
    std::int64_t syntheticFrames = 0; ///< synthetic: frames in the stream (0 = endless)
    SyntheticOptions synthetic;       ///< size, fps and pixelFormat are taken from above
    /// The `limits` group: the caps every loader applies (te::Limits), here
    /// because every program that reads a configuration declares the input
    /// options. The program passes them to te::setLimits() before loading.
    Limits limits;
};

template <>
struct EnumNames<InputOptions::Mode> {
    static constexpr const char* kind = "input mode";
    static constexpr EnumName<InputOptions::Mode> table[] = {
        {InputOptions::Mode::Camera, "camera"},
        {InputOptions::Mode::Video, "video"},
        {InputOptions::Mode::Image, "image"},
        {InputOptions::Mode::Synthetic, "synthetic"}};
};

class Binder;
/// Declares or reads the whole `input` group (see Binder.hpp).
void describe(Binder& b, InputOptions& options);
void declareInputParameters(Schema& schema);
InputOptions inputOptions(const ParameterList& pl);

/// Opens the source `options.mode` names, delivering options.pixelFormat,
/// wrapped in a PrefetchSource when options.prefetch (files, synthetic).
std::unique_ptr<FrameSource> makeFrameSource(const InputOptions& options);

} // namespace te
