// RefractionRenderer: transparent, reflective virtual objects in front of
// the camera image (thesis §3.5, §6.1.2). Each fragment bends the view ray
// with GLSL refract() (index ratio refraction.index) and looks up what lies
// behind:
//  - screen mode: the camera image as drawn (a te::ScreenCopy of the
//    target), at the point the refracted ray reaches after refraction.depth,
//    with the lookup clamped inside the image (thesis Figure 36);
//  - cubemap mode: the environment cube made from the camera frame
//    (te::EnvironmentCube).
// Reflection (reflect() into the environment cube) is mixed in by the exact
// Fresnel reflectance, which vanishes at index 1.0 — so at index 1.0 the
// object is invisible against the background in both modes (thesis Figure
// 35 showed it was not; tests/gl/effects check it is now).
//
// Per frame: draw the background, prepare() (captures the screen and/or
// builds the cube), then draw() each object. Needs a current GL context.
//
//   te::RefractionRenderer glass(te::refractionOptions(pl));
//   drawBackground();
//   glass.prepare(image(), camera().intrinsics().K, targetSize(), imageViewport());
//   glass.draw(bunny, projection(), marker.modelMatrix, fit);
#pragma once

#include <glm/mat4x4.hpp>
#include <opencv2/core.hpp>
#include <thirdeye/effects/EffectsOptions.hpp>
#include <thirdeye/effects/gl/EnvironmentCube.hpp>
#include <thirdeye/effects/gl/ScreenCopy.hpp>
#include <thirdeye/render/GlState.hpp>
#include <thirdeye/render/Mesh.hpp>
#include <thirdeye/render/Model.hpp>
#include <thirdeye/render/Shader.hpp>

namespace te {

/// Draws transparent objects that refract (and reflect) the camera image.
class RefractionRenderer {
public:
    /// Compiles the program (te::Error when the shaders do not build).
    explicit RefractionRenderer(const RefractionOptions& options = {},
                                const ShaderLoadOptions& shaders = {});

    void setOptions(const RefractionOptions& options) {
        m_options = options;
    }                                                              ///< from the next draw
    const RefractionOptions& options() const { return m_options; } ///< as in use

    /// After the background is drawn into the bound framebuffer of
    /// `targetSize`, with the image in `imageViewport`: copies the screen
    /// (screen mode) and builds the environment cube from `bgr` (seen
    /// through `K`) when cubemap mode or reflection needs it.
    void prepare(const cv::Mat& bgr, const cv::Matx33d& K, cv::Size targetSize,
                 const Viewport& imageViewport);
    /// Draws `model` placed by `modelToWorld` in the current viewport.
    void draw(const Model& model, const glm::mat4& projection, const glm::mat4& view,
              const glm::mat4& modelToWorld);
    /// Draws a bare mesh the same way.
    void draw(const Mesh& mesh, const glm::mat4& projection, const glm::mat4& view,
              const glm::mat4& modelToWorld);

    const EnvironmentCube& environment() const { return m_cube; } ///< of the last prepare()
    const ScreenCopy& screen() const { return m_screen; }         ///< of the last prepare()
    /// Recompiles the shaders whose files changed (shader hot reload).
    void reloadShaders() { m_program.reloadIfChanged(); }

private:
    void bind(const glm::mat4& projection, const glm::mat4& view, const glm::mat4& modelToWorld);

    RefractionOptions m_options;
    Shader m_program;
    ScreenCopy m_screen;
    EnvironmentCube m_cube;
    cv::Size m_targetSize;
    Viewport m_imageViewport;
};

} // namespace te
