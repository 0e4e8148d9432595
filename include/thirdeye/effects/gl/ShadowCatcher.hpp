// ShadowCatcher: an invisible virtual plane standing in for the real
// surface under the marker (the table), which shows only the virtual
// objects' shadows (thesis §6.1.1, Figure 32c). Where the plane is lit it is
// discarded — those pixels of the camera image stay exactly as they were;
// where it is in shadow it blends the shadow colour over the image with the
// configured opacity (below 1: the real surface stays visible).
//
// The plane is the z = 0 plane of `planeToWorld`, `size` wide (x) and deep
// (y), centred on its origin: shadow.catcher.size and .offset, or a tracked
// board's extent (shadow.catcher.fromboard). Draw it after the camera image
// and before or after the virtual objects (the depth test keeps it behind
// them); it does not write depth. Only the part of the plane where the
// casters' shadow can fall is rasterised (their bounds projected along the
// light, widened by the filter's reach): a full-screen catcher would cost
// every pixel its shadow lookups.
//
//   te::ShadowCatcher catcher;
//   catcher.draw(shadows, P, marker.modelMatrix, glm::mat4(1), {0.5f, 0.4f},
//                options.color, options.opacity);
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <thirdeye/effects/gl/ShadowMap.hpp>
#include <thirdeye/render/Mesh.hpp>
#include <thirdeye/render/Shader.hpp>

namespace te {

/// The invisible plane that shows only the shadows falling on the real
/// surface (see the top of this file).
class ShadowCatcher {
public:
    /// Compiles the program (te::Error when the shaders do not build).
    explicit ShadowCatcher(const ShaderLoadOptions& shaders = {});

    /// Draws into the bound framebuffer (in the viewport already set):
    /// `view` maps world to the OpenGL camera, `projection` the camera's.
    void draw(const ShadowMap& shadows, const glm::mat4& projection, const glm::mat4& view,
              const glm::mat4& planeToWorld, glm::vec2 size, const glm::vec3& color, float opacity);
    /// The options' plane: shadow.catcher.size/offset and colour/opacity.
    void draw(const ShadowMap& shadows, const glm::mat4& projection, const glm::mat4& view) {
        const ShadowOptions& o = shadows.options();
        draw(shadows, projection, view, planeTransform(o), o.catcherSize, o.color, o.opacity);
    }
    /// The plane's transform from shadow.catcher.offset.
    static glm::mat4 planeTransform(const ShadowOptions& options);
    /// The rectangle of the plane (its own x, y; centred size) that can
    /// receive shadows: the catcher clipped to the casters' footprint.
    /// Empty (zero size) when no shadow can fall on it.
    static void footprint(const ShadowMap& shadows, const glm::mat4& planeToWorld, glm::vec2 size,
                          glm::vec2& centre, glm::vec2& clipped);

    /// Recompiles the shaders whose files changed (shader hot reload).
    void reloadShaders() { m_program.reloadIfChanged(); }

private:
    Shader m_program;
    Mesh m_plane; ///< unit square in z = 0, scaled per draw
};

} // namespace te
