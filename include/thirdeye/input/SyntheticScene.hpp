// SyntheticScene: renders, on the CPU, a table carrying printed ArUco markers
// seen by a moving camera, and says exactly what it rendered (GroundTruth):
// the camera intrinsics, every marker's pose and its image corners. It is the
// default input of ThirdEye and what the tracker's accuracy tests measure on.
//
// Conventions (docs/input.md has pictures in words):
//  - World: origin at the table centre, z up out of the table, x to the right
//    and y away from a camera at azimuth -90 deg (the default view), metres.
//  - Marker: origin at the centre of its black square, in the z = 0 plane,
//    x right, y up, z out of the marker (the tracker's convention); the side
//    of the black square is `markerSize`; a white quiet zone surrounds it.
//  - Camera: OpenCV (x right, y down, z forward), pixel centres at integer
//    coordinates; worldToCamera maps world points into it.
//  - Corners: cv::aruco::detectMarkers' order, the marker points
//    (-s/2, s/2), (s/2, s/2), (s/2, -s/2), (-s/2, -s/2), projected with the
//    same lens distortion the image was rendered with (cv::projectPoints).
//
// How it renders: the table texture (procedural wood) is resampled once per
// output pixel through the exact inverse of the lens model (each pixel's
// ray meets the table plane); each marker, kept as a pyramid of exact bitmaps,
// is resampled at `supersample`^2 samples per pixel over its own region and
// box-filtered down, so edges are anti-aliased and sit where the geometry
// puts them (the tests check corners to a few hundredths of a pixel). Then the
// degradations, each off when zero: lighting (exposure, gradient), defocus,
// motion blur, Gaussian noise, JPEG. Same options and seed → the same bytes;
// frame i depends only on (options, i), so frames can be rendered in any order.
//
// Buffers are kept between frames; a render allocates nothing once the
// largest marker region has been seen. One scene per thread.
//
//   te::SyntheticOptions o;               // two markers, orbiting camera
//   o.trajectory.mode = te::SyntheticTrajectory::Mode::Sweep;
//   te::SyntheticScene scene(o);
//   te::Frame f;
//   scene.render(7, f);                   // frame 7; f.truth->markers[0].corners
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <thirdeye/core/CameraIntrinsics.hpp>
#include <thirdeye/input/Frame.hpp>
#include <vector>

namespace te {

/// Where the camera is for frame i. Angles in degrees, distances in metres.
struct SyntheticTrajectory {
    /// How the camera moves from frame to frame.
    enum class Mode {
        Static, ///< fixed at distance/elevation/azimuth/roll
        Orbit,  ///< around the table centre: azimuth sweeps azimuthMin..Max and
                ///< back, elevation swings elevationMin..Max, every `period` frames
        Sweep,  ///< an independent random view per frame of one marker (marker
                ///< i % count): viewing angle in angleMin..Max, apparent width in
                ///< widthMin..Max px, random roll and image position, the marker
                ///< fully inside the image with `margin` px to spare
    };
    Mode mode = Mode::Orbit; ///< see Mode
    double distance = 0.45;  ///< static/orbit: camera to table centre, m
    double elevation = 55;   ///< static: above the table plane (90 = looking straight down)
    double azimuth = -90;    ///< static: around the table normal; -90 = front view, markers upright
    double roll = 0;         ///< static/orbit: about the optical axis
    ///@{
    /// Orbit: the azimuth range swept.
    double azimuthMin = -125, azimuthMax = -55;
    ///@}
    ///@{
    /// Orbit: the elevation range swung.
    double elevationMin = 45, elevationMax = 65;
    ///@}
    int period = 240; ///< orbit: frames for one sweep there and back (>= 2)
    ///@{
    /// Sweep: degrees between the marker's normal and the view ray.
    double angleMin = 10, angleMax = 60;
    ///@}
    ///@{
    /// Sweep: apparent marker width, fx * markerSize / distance, px.
    double widthMin = 60, widthMax = 400;
    ///@}
    double margin = 16; ///< sweep: px between the marker's corners and the image border
};

template <>
struct EnumNames<SyntheticTrajectory::Mode> {
    static constexpr const char* kind = "trajectory mode";
    static constexpr EnumName<SyntheticTrajectory::Mode> table[] = {
        {SyntheticTrajectory::Mode::Static, "static"},
        {SyntheticTrajectory::Mode::Orbit, "orbit"},
        {SyntheticTrajectory::Mode::Sweep, "sweep"}};
};

/// Image degradations; each is off at 0.
struct SyntheticDegradations {
    double noise = 2.0;         ///< Gaussian noise sigma, grey levels
    double motionBlur = 0;      ///< linear motion blur length, px
    double motionBlurAngle = 0; ///< its direction, degrees from the image x axis
    double defocus = 0;         ///< defocus (disk) blur radius, px
    double exposure = 0;        ///< exposure change, EV stops (+1 = twice as bright)
    double gradient = 0.25;     ///< lighting gradient: gain from 1-g to 1+g across the image
    double gradientAngle = 30;  ///< direction the light increases, degrees from the x axis
    int jpegQuality = 0;        ///< JPEG round trip at this quality (1..100)
};

/// The synthetic scene: image, markers, table, camera, trajectory and
/// degradations (input.synthetic.*, input.size, input.fps).
struct SyntheticOptions {
    cv::Size size{1920, 1080};                  ///< image size, px
    PixelFormat pixelFormat = PixelFormat::BGR; ///< format of the frames produced
    std::uint64_t seed = 1;                     ///< texture, noise and sweep poses
    double fps = 30;                            ///< media time of frame i is i / fps

    // Markers.
    std::string dictionary = "DICT_6X6_250"; ///< te::arucoDictionary() name
    std::vector<int> ids{0, 1};              ///< marker ids on the table, in layout order
    double markerSize = 0.05;                ///< side of the black square, m
    double quietZone = 0.25;                 ///< white margin on each side, fraction of markerSize
    ///@{
    /// Where the markers lie: Grid, rows centred on the table; Positions, as
    /// listed in `positions`.
    enum class Layout { Grid, Positions } layout = Layout::Grid;
    ///@}
    int columns = 0;               ///< grid: markers per row (0 = ceil(sqrt(count)))
    double spacing = 0;            ///< grid: centre-to-centre distance, m (0 = 1.5 x paper width)
    std::vector<double> positions; ///< positions: x, y (m), rotation (deg) per marker

    // Table.
    ///@{
    /// Table size, m (along world x, y).
    double tableWidth = 0.9, tableHeight = 0.6;
    ///@}
    ///@{
    /// The table's surface: procedural wood or plain grey.
    enum class Texture { Wood, Plain } texture = Texture::Wood;
    ///@}

    // Camera: `intrinsics` if set, else `calibrationFile` if set, else a
    // pinhole with horizontal field of view `fov`. Intrinsics for another
    // image size are scaled to `size`. `distortion` (k1 k2 p1 p2 [k3 [k4 k5
    // k6]]), when not empty, replaces the distortion of any of them.
    double fov = 60;                            ///< degrees
    std::string calibrationFile;                ///< OpenCV camera file (see above)
    std::optional<CameraIntrinsics> intrinsics; ///< exact intrinsics (see above)
    std::vector<double> distortion;             ///< replaces the distortion (see above)

    SyntheticTrajectory trajectory; ///< how the camera moves
    int supersample = 2;            ///< marker samples per pixel along each axis (1..4)
    SyntheticDegradations degrade;  ///< noise, blur, exposure, JPEG
};

template <>
struct EnumNames<SyntheticOptions::Layout> {
    static constexpr const char* kind = "layout";
    static constexpr EnumName<SyntheticOptions::Layout> table[] = {
        {SyntheticOptions::Layout::Grid, "grid"},
        {SyntheticOptions::Layout::Positions, "positions"}};
};
template <>
struct EnumNames<SyntheticOptions::Texture> {
    static constexpr const char* kind = "table texture";
    static constexpr EnumName<SyntheticOptions::Texture> table[] = {
        {SyntheticOptions::Texture::Wood, "wood"}, {SyntheticOptions::Texture::Plain, "plain"}};
};

/// Renders the synthetic scene on the CPU with its exact ground truth (see
/// the top of this file).
class SyntheticScene {
public:
    /// Validates the options (te::Error naming the input.synthetic key),
    /// builds the textures and the per-pixel rays.
    explicit SyntheticScene(SyntheticOptions options);
    ~SyntheticScene();
    SyntheticScene(SyntheticScene&&) noexcept;            ///< moves the textures and buffers
    SyntheticScene& operator=(SyntheticScene&&) noexcept; ///< moves the textures and buffers

    const SyntheticOptions& options() const; ///< validated
    const CameraIntrinsics& camera() const;  ///< the camera the frames are rendered with
    int markerCount() const;                 ///< markers on the table
    /// Marker i's pose on the table (marker -> world).
    const cv::Matx44d& markerToWorld(int i) const;

    /// The trajectory's camera pose for frame `index` (world -> camera).
    cv::Matx44d cameraPose(std::int64_t index) const;
    /// What a view shows: camera, pose, every marker's pose and corners.
    GroundTruth groundTruth(const cv::Matx44d& worldToCamera) const;

    /// Renders frame `index` of the trajectory into `frame`.
    void render(std::int64_t index, Frame& frame);
    /// Renders the view from `worldToCamera`; `index` seeds the noise and
    /// is stored in the frame.
    void render(const cv::Matx44d& worldToCamera, std::int64_t index, Frame& frame);

    /// Milliseconds the stages of the last render took (geometry, table,
    /// markers, degradations, output conversion), for benchmarks.
    struct Timings {
        ///@{
        /// ms per stage, and in all.
        double table = 0, markers = 0, degrade = 0, output = 0, total = 0;
        ///@}
    };
    Timings lastTimings() const; ///< of the last render()

private:
    struct Impl;
    std::unique_ptr<Impl> m;
};

/// A world -> camera pose looking at `target` from spherical coordinates
/// around it: `distance` m, `elevation` deg above the z = 0 plane, `azimuth`
/// deg around +z from +x, `roll` deg about the optical axis.
cv::Matx44d lookAtPose(const cv::Vec3d& target, double distance, double elevation, double azimuth,
                       double roll = 0);

} // namespace te
