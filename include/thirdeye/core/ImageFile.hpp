// Decoding image files a user gives, as hostile input: the size the header
// declares is checked against a pixel cap before anything is decoded (a
// 1 MB PNG may declare 30000x30000 pixels: 2.7 GB once decoded), a JPEG that
// stops before its end marker is an error (libjpeg would fill the rest with
// grey and only warn), and OpenCV's own failures become one plain reason.
//
// Headers are read for PNG, JPEG, BMP, PNM (P1-P6), WebP and TIFF; other
// formats are refused as unsupported before OpenCV sees them (its decoders
// for PAM, PFM, HDR, Sun raster, JPEG 2000, OpenEXR allocate what the header
// declares, up to 2^30 pixels, before reading the data).
//
//   cv::Mat img;
//   if (std::string why = te::readImageFile("view.jpg", cv::IMREAD_COLOR, img); !why.empty())
//       throw te::Error("cannot read image 'view.jpg': " + why);
//
// The cap is te::limits().imagePixels (the key limits.imagepixels, InputFile.hpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <span>
#include <string>

namespace te {

/// What an image file's header says, read before any pixel is decoded.
struct ImageHeader {
    std::string format; ///< "PNG", "JPEG", ...
    ///@{
    /// Size in pixels, as the header claims.
    std::uint64_t width = 0, height = 0;
    ///@}
    bool truncated = false; ///< JPEG: no end-of-image marker after the scan
};

/// The format and declared size from the first bytes of an encoded image, or
/// nothing for a format not recognised here.
std::optional<ImageHeader> readImageHeader(std::span<const unsigned char> bytes);

/// Decodes `bytes` (cv::imdecode `flags`) into `out`. Returns why it cannot
/// ("declares 30000x30000 pixels; the limit is ...", "the JPEG data is
/// truncated", "not an image OpenCV can decode"), or an empty string.
std::string decodeImage(std::span<const unsigned char> bytes, int flags, cv::Mat& out);

/// Reads (a regular file, at most te::limits().imageBytes) and decodes `file`.
std::string readImageFile(const std::filesystem::path& file, int flags, cv::Mat& out);

} // namespace te
