// Frame: one image entering ThirdEye, with its pixel format, a monotonic
// timestamp, its index in the source and — for synthetic frames — the ground
// truth it was rendered from.
//
// Pixels are a cv::Mat. Packed formats use the natural Mat type (BGR: CV_8UC3,
// BGRA/RGBA: CV_8UC4, GRAY: CV_8UC1, YUYV: CV_8UC2 of width x height). The
// planar/semi-planar YUV formats follow OpenCV's convention: one CV_8UC1 Mat
// of width x (height * 3 / 2), the Y plane on top, then the chroma — so
// `size` (the image size) differs from `pixels.size()` for them.
//
// Ownership: a Frame owns its pixels through cv::Mat's reference count;
// copying a Frame shares them (use clone() for a deep copy).
#pragma once

#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <thirdeye/core/CameraIntrinsics.hpp>
#include <thirdeye/core/EnumNames.hpp>
#include <vector>

namespace te {

enum class PixelFormat { BGR, RGB, BGRA, RGBA, GRAY, NV21, NV12, I420, YUYV };

/// The one list of pixel format names (config, CLI, messages).
template <>
struct EnumNames<PixelFormat> {
    static constexpr const char* kind = "pixel format";
    static constexpr const char* valid = "valid formats";
    static constexpr EnumName<PixelFormat> table[] = {
        {PixelFormat::BGR, "bgr"},   {PixelFormat::RGB, "rgb"},   {PixelFormat::BGRA, "bgra"},
        {PixelFormat::RGBA, "rgba"}, {PixelFormat::GRAY, "gray"}, {PixelFormat::NV21, "nv21"},
        {PixelFormat::NV12, "nv12"}, {PixelFormat::I420, "i420"}, {PixelFormat::YUYV, "yuyv"}};
};
/// Parses the names above (case-insensitive); throws te::Error listing them.
inline PixelFormat pixelFormatFromString(const std::string& name) {
    return fromString<PixelFormat>(name);
}
/// The Mat shape the format needs for an image of `size` (rows, cols, type).
cv::Size storageSize(PixelFormat format, cv::Size size);
int storageType(PixelFormat format);
bool isYuv(PixelFormat format);
/// NV21, NV12, I420: the one-Mat 4:2:0 layouts (YUYV is packed).
bool isPlanarYuv(PixelFormat format);
/// The image size of a Mat of `storage` size in `format`'s layout (the
/// inverse of storageSize: height * 2 / 3 for the planar YUV formats).
cv::Size imageSizeOfStorage(PixelFormat format, cv::Size storage);

/// What a synthetic frame was rendered from: the exact answer for the tracker.
struct MarkerTruth {
    int id = -1;     ///< the marker's id in the scene's dictionary
    double size = 0; ///< side length of the black square, scene units (metres)
    /// Marker → camera, OpenCV camera convention (x right, y down, z
    /// forward); marker coordinates as the tracker's: origin at the marker
    /// centre, marker in z = 0, x right, y up, z out of the marker.
    cv::Matx44d markerToCamera = cv::Matx44d::eye();
    ///@{
    /// The same pose as Rodrigues vector + translation.
    cv::Vec3d rvec, tvec;
    ///@}
    /// Image corners of the black square, distorted as in the image, in
    /// detectMarkers' order: top-left, top-right, bottom-right, bottom-left
    /// of the marker as printed ((-s/2, s/2), (s/2, s/2), (s/2, -s/2), (-s/2, -s/2)).
    std::array<cv::Point2f, 4> corners;
    bool fullyVisible = false; ///< all four corners inside the image and not behind the camera
    /// Degrees between the marker's normal and the line from its centre to
    /// the camera (0 = seen head-on).
    double viewAngle = 0;
    /// fx * size / distance(camera, marker centre): the marker's side length
    /// in pixels as it would appear head-on at that distance.
    double apparentWidth = 0;
};

/// Everything a synthetic frame was rendered from.
struct GroundTruth {
    CameraIntrinsics camera;                        ///< intrinsics + distortion used to render
    cv::Matx44d worldToCamera = cv::Matx44d::eye(); ///< the table/world frame → camera
    std::vector<MarkerTruth> markers;               ///< every marker of the scene, visible or not
};

/// One image from a source, with where and when it came from (see the top
/// of this file for the pixel layouts).
struct Frame {
    cv::Mat pixels;                        ///< storage of `format` (see above)
    PixelFormat format = PixelFormat::BGR; ///< how `pixels` are laid out
    cv::Size size;                         ///< image size in pixels (not the storage size for YUV)
    double timestamp = 0;                  ///< seconds, monotonic clock (te::nowSeconds())
    /// Seconds from the start of the stream: index / fps for files and
    /// synthetic scenes (repeatable run to run), capture time minus the
    /// first capture for live sources.
    double mediaTime = 0;
    std::int64_t index = 0;           ///< position in the source (image index, video frame number)
    std::string origin;               ///< file name, "camera 0", "synthetic" — for messages
    std::optional<GroundTruth> truth; ///< synthetic frames: what they show exactly

    bool empty() const { return pixels.empty(); } ///< no image (end of stream, dropped)
    /// A deep copy (own pixels).
    Frame clone() const {
        Frame f = *this;
        f.pixels = pixels.clone();
        return f;
    }
};

} // namespace te
