// EnvironmentFaces: the six faces of an environment cube map made from one
// camera image, for reflections, cube-map refraction and the spherical
// harmonics of the light estimate (thesis §3.5: an image with a narrow field
// of view stretched into an environment map). CPU only; upload the faces
// with te::Texture::cube() / upload(face, ...) or te::EnvironmentCube.
//
// The mapping, per direction d (OpenGL camera frame: x right, y up, looking
// down -z), with theta the angle between d and the viewing direction and phi
// its azimuth around it:
//  - inside the camera's field of view (theta up to the image border's angle
//    theta_e(phi)) d samples the image exactly where the pinhole camera K
//    sees it, so at refraction index 1.0 a cube lookup along the view ray
//    returns the background pixel (what makes a transparent object vanish);
//  - beyond it the image is mirrored and stretched: theta in theta_e..180 deg
//    maps back onto theta_e..0 at the same azimuth, so the hemisphere behind
//    the camera shows the image again, continuous at the border, and the
//    direction straight behind the camera shows the image centre.
// Lens distortion is ignored (pass the undistorted image for exact results).
//
// Faces follow OpenGL's cube map layout (+X, -X, +Y, -Y, +Z, -Z; row 0 of a
// face is t = 0), the order of te::CubeFace. Large images are first reduced
// (INTER_AREA) to about the faces' resolution, so the faces do not alias.
// Buffers and maps are kept between frames: build() allocates nothing once
// configured for a size.
//
//   te::EnvironmentFaces env;
//   env.configure(camera.intrinsics().K, frame.size, 256);
//   env.build(bgr);                          // env.face(0) .. env.face(5)
#pragma once

#include <array>
#include <glm/vec3.hpp>
#include <opencv2/core.hpp>

namespace te {

/// The camera image mapped onto the six faces of a cube around the viewer
/// (see the top of this file).
class EnvironmentFaces {
public:
    static constexpr int kFaces = 6; ///< +x, -x, +y, -y, +z, -z (OpenGL's order)

    /// Prepares the maps for images of `imageSize` seen through `K` (pixels,
    /// OpenCV convention) and faces of `faceSize` texels. Does nothing when
    /// called again with the same values.
    void configure(const cv::Matx33d& K, cv::Size imageSize, int faceSize);
    /// Fills the faces from `image` (any type cv::remap takes: 8-bit or float,
    /// 1 to 4 channels) of the configured size.
    void build(const cv::Mat& image);

    /// Face `index` (0 .. kFaces - 1) of the last build().
    const cv::Mat& face(int index) const { return m_faces[static_cast<std::size_t>(index)]; }
    const std::array<cv::Mat, kFaces>& faces() const { return m_faces; } ///< all six, in order
    int faceSize() const { return m_faceSize; }        ///< texels per side; 0 before configure()
    bool configured() const { return m_faceSize > 0; } ///< configure() was called

    /// Where direction `dir` (OpenGL camera frame, any length) samples an
    /// image of `imageSize` seen through `K` (pixels, OpenCV convention).
    static cv::Point2d imagePoint(const glm::vec3& dir, const cv::Matx33d& K, cv::Size imageSize);
    /// Unit direction through the centre of texel (column i, row j) of
    /// `face` in OpenGL's cube map layout.
    static glm::vec3 texelDirection(int face, int i, int j, int faceSize);
    /// Solid angle of that texel, steradians (the six faces sum to 4 pi).
    static double texelSolidAngle(int i, int j, int faceSize);

private:
    cv::Matx33d m_K = cv::Matx33d::zeros();
    cv::Size m_imageSize;
    int m_faceSize = 0;
    double m_scale = 1.0; ///< working image size / input image size
    cv::Size m_workSize;  ///< the reduced image the maps sample
    cv::Mat m_work;       ///< reduced copy of the input (when m_scale < 1)
    std::array<cv::Mat, kFaces> m_mapX, m_mapY, m_faces;
};

} // namespace te
