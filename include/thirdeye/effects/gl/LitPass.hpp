// LitPass: draws virtual objects with the effects' lit material
// (shaders/effects/effects_lit.frag): Blinn-Phong with one light, its direct
// part dimmed by a te::ShadowMap (objects shadow each other and
// themselves), an ambient term scaled and tinted by the light estimate
// (te::LightUniforms) and shaped by its spherical harmonics.
//
// World coordinates are the marker's; `view` is the marker's modelMatrix
// (world -> OpenGL camera) and `projection` the camera's.
//
//   te::LitPass lit;
//   lit.begin(P, marker.modelMatrix, shadows.towardLight(centre), te::lightUniforms(o, e),
//   &shadows); lit.draw(bunny, fit);
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <thirdeye/effects/LightEstimator.hpp>
#include <thirdeye/effects/gl/ShadowMap.hpp>
#include <thirdeye/render/Mesh.hpp>
#include <thirdeye/render/Model.hpp>
#include <thirdeye/render/Shader.hpp>

namespace te {

/// Sets the lighting uniforms of effects_lit.frag / effects_sh.glsl on a
/// bound program: light direction (world, converted with `view`), colours
/// and SH.
void applyLight(const Shader& shader, const glm::mat4& view, const glm::vec3& towardLightWorld,
                const LightUniforms& light);

/// Draws models lit by the estimated light, with shadows (effects_lit.frag).
class LitPass {
public:
    /// Compiles the program (te::Error when the shaders do not build).
    explicit LitPass(const ShaderLoadOptions& shaders = {});

    /// Binds the program and sets camera, light and shadow uniforms
    /// (`shadows` null: no shadows).
    void begin(const glm::mat4& projection, const glm::mat4& view,
               const glm::vec3& towardLightWorld, const LightUniforms& light,
               const ShadowMap* shadows);
    /// Draws `model` placed by `modelToWorld` (after begin()).
    void draw(const Model& model, const glm::mat4& modelToWorld);
    /// Draws a bare mesh with one material.
    void draw(const Mesh& mesh, const glm::mat4& modelToWorld, const Material& material);

    Shader& shader() { return m_program; } ///< the program (for extra uniforms)
    /// Recompiles the shaders whose files changed (shader hot reload).
    void reloadShaders() { m_program.reloadIfChanged(); }

private:
    Shader m_program;
};

} // namespace te
