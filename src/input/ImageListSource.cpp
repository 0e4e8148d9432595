#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/ImageFile.hpp>
#include <thirdeye/core/InputFile.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/core/Stats.hpp>
#include <thirdeye/input/ImageListSource.hpp>

namespace te {
namespace {

constexpr const char* kKey = "input.imagelist";

/// Why `path` cannot be read, or empty when it can.
std::string fileProblem(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        return "no such file";
    if (std::filesystem::is_directory(path, ec))
        return "it is a directory";
    return regularFileProblem(path); // a FIFO or device would block or never end
}

} // namespace

ImageListSource::ImageListSource(ImageListOptions options) : m_options(std::move(options)) {
    setOnError(m_options.onError);
    if (m_options.files.empty())
        throw Error(std::string(kKey) + " is empty: give one or more image files");
    for (const auto& f : m_options.files) {
        const std::string problem = fileProblem(f);
        if (problem.empty()) {
            m_files.push_back(f);
            continue;
        }
        badInput(std::string(kKey) + ": cannot open '" + f + "': " + problem);
    }
    if (m_files.empty())
        throw Error(std::string(kKey) + ": none of the " + std::to_string(m_options.files.size()) +
                    " images can be opened");
}

SourceInfo ImageListSource::info() const {
    SourceInfo i;
    i.mode = "image";
    i.name = m_files.size() == 1 ? m_files[0] : std::to_string(m_files.size()) + " images";
    i.size = m_image.size();
    i.fps = m_options.fps;
    i.frameCount = std::int64_t(m_files.size());
    i.seekable = true;
    return i;
}

void ImageListSource::seek(std::int64_t index) {
    if (index < 0 || index >= std::int64_t(m_files.size()))
        throw Error(std::string(kKey) + ": image index " + std::to_string(index) +
                    " is out of range 0.." + std::to_string(m_files.size() - 1));
    m_position = index;
    resume();
}

bool ImageListSource::decode(std::int64_t i) {
    const std::string& path = m_files[i];
    const std::string prefix = std::string(kKey) + ": cannot read image '" + path + "': ";
    // Bounded (a regular file, the byte and pixel caps) and checked for
    // truncation before OpenCV decodes it (te::readImageFile).
    cv::Mat decoded;
    if (const std::string why = readImageFile(path, cv::IMREAD_COLOR, decoded); !why.empty()) {
        badInput(prefix + why);
        return false;
    }
    m_image = decoded;
    m_decodedIndex = i;
    return true;
}

bool ImageListSource::readFrame(Frame& frame) {
    const std::int64_t n = std::int64_t(m_files.size());
    // Under OnError::Skip a bad image is passed over; give up after a whole
    // round of bad ones.
    for (std::int64_t tries = 0; tries <= n; ++tries) {
        if (m_position >= n) {
            if (!m_options.loop) {
                end();
                return false;
            }
            m_position = 0;
        }
        const std::int64_t i = m_position;
        if (m_decodedIndex != i && !decode(i)) {
            ++m_position;
            continue;
        }
        m_image.copyTo(frame.pixels);
        frame.format = PixelFormat::BGR;
        frame.size = m_image.size();
        frame.index = i;
        frame.origin = m_files[i];
        frame.timestamp = nowSeconds();
        frame.mediaTime = double(delivered()) / m_options.fps;
        frame.truth.reset();
        if (!m_options.repeat)
            ++m_position;
        return true;
    }
    throw Error(std::string(kKey) + ": none of the " + std::to_string(n) +
                " images could be decoded");
}

} // namespace te
