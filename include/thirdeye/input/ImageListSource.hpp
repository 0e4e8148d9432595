// ImageListSource: frames from image files (JPEG, PNG, anything OpenCV
// decodes), in list order. Either each read() moves to the next image, or —
// `repeat`, the thesis's still-image mode — the current image is delivered
// again on every read until next()/previous()/seek() switches it, so results
// can be compared across images without restarting.
//
// Files are checked when the source opens (missing ones are errors, or are
// dropped with a warning under OnError::Skip); each image is decoded when it
// is needed (and kept while it is repeated). Frames are BGR, frame.index is
// the image's position in the list and frame.origin its path.
//
//   te::ImageListSource images({{"a.jpg", "b.png"}, /*loop*/ true});
#pragma once

#include <string>
#include <thirdeye/input/FrameSource.hpp>
#include <vector>

namespace te {

/// An image list's files and how they are played.
struct ImageListOptions {
    std::vector<std::string> files;   ///< in order
    bool loop = false;                ///< after the last image, start again (else the stream ends)
    bool repeat = false;              ///< deliver the current image until switched
    double fps = 30;                  ///< nominal rate for mediaTime (images have none)
    OnError onError = OnError::Error; ///< what an unreadable file does
};

/// Image files as a stream of frames, one per file (or repeated).
class ImageListSource : public FrameSource {
public:
    /// Throws te::Error for an empty list or a missing file (OnError::Error),
    /// or when no file is left after skipping.
    explicit ImageListSource(ImageListOptions options);

    SourceInfo info() const override;
    std::int64_t position() const override { return m_position; }
    void seek(std::int64_t index) override;
    const std::vector<std::string>& files() const { return m_files; } ///< the files played

protected:
    bool readFrame(Frame& frame) override;

private:
    /// Decodes image `i` into m_image; false (after badInput) when it is unusable.
    bool decode(std::int64_t i);

    ImageListOptions m_options;
    std::vector<std::string> m_files;
    std::int64_t m_position = 0;
    std::int64_t m_decodedIndex = -1;
    cv::Mat m_image;
};

} // namespace te
