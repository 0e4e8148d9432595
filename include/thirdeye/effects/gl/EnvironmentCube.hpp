// EnvironmentCube: the environment cube map made from the camera frame
// (te::EnvironmentFaces, thesis §3.5) uploaded as a GL cube texture in the
// OpenGL camera frame, for reflections and cube-map refraction. Seamless
// filtering across faces is switched on. Needs a current GL context.
//
//   te::EnvironmentCube env;
//   env.update(bgr, camera.intrinsics().K, 256);   // every frame
//   env.texture().bind(te::kEnvironmentUnit);
#pragma once

#include <opencv2/core.hpp>
#include <thirdeye/effects/EnvironmentFaces.hpp>
#include <thirdeye/render/Texture.hpp>

namespace te {

/// The camera image as a GL cube map (reflections, cubemap refraction).
class EnvironmentCube {
public:
    /// Builds the faces from `bgr` (CV_8UC3, seen through `K`) and uploads them.
    void update(const cv::Mat& bgr, const cv::Matx33d& K, int faceSize);
    const Texture& texture() const { return m_texture; }      ///< the cube map
    const EnvironmentFaces& faces() const { return m_faces; } ///< its faces on the CPU
    bool empty() const { return m_texture.empty(); }          ///< update() never ran
    /// Milliseconds the last update spent on the CPU (faces) and uploading.
    double lastBuildMs() const { return m_buildMs; }
    double lastUploadMs() const { return m_uploadMs; } ///< see lastBuildMs()

private:
    EnvironmentFaces m_faces;
    Texture m_texture;
    double m_buildMs = 0, m_uploadMs = 0;
};

} // namespace te
