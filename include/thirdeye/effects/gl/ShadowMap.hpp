// ShadowMap: shadow mapping from one directional or spot light (thesis
// §3.4, §6.1.1): a depth pass renders the shadow casters from the light
// into a depth texture; receivers — te::LitPass for virtual objects, which
// thereby shadow each other and themselves, and te::ShadowCatcher for the
// real surface — then test their points against it (apply()).
//
// World coordinates are the marker's (see effects/EffectsOptions.hpp). The
// light's frustum is fitted around the casters' bounds (setLight()), so all
// of the map's texels go to where shadows can start. The depth stored is
// linear along the light's axis; bias, normal offset and filter radius are
// in texels, which keeps the defaults right for any map size and scene
// scale: no acne and no visible detachment (peter-panning) at the defaults
// (tests/gl/effects check both).
//
// Ownership: owns its framebuffer and depth program; needs a current GL
// context for its whole life. begin() remembers the framebuffer and
// viewport that were bound and end() restores them, so a pass can run in
// the middle of a demo's render().
//
//   te::ShadowMap shadows(te::shadowOptions(pl));
//   shadows.setLight(options.light, te::worldBounds(bunny.bounds(), fit));
//   shadows.begin();
//   shadows.drawCaster(bunny, fit);
//   shadows.end();
//   lit.begin(P, marker.modelMatrix, light, &shadows);   // receivers
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <span>
#include <thirdeye/effects/EffectsOptions.hpp>
#include <thirdeye/render/Framebuffer.hpp>
#include <thirdeye/render/Mesh.hpp>
#include <thirdeye/render/Model.hpp>
#include <thirdeye/render/Shader.hpp>
#include <vector>

namespace te {

/// `bounds` (model space) transformed by `m`: the box around the eight moved corners.
Bounds worldBounds(const Bounds& bounds, const glm::mat4& m);

/// Texture units the effects' shaders use (Model uses 0 for diffuse maps).
inline constexpr int kShadowMapUnit = 4;
inline constexpr int kEnvironmentUnit = 5;
inline constexpr int kScreenUnit = 6;

/// The light's depth map of the shadow casters, and the uniforms that let
/// receivers look it up (see the top of this file).
class ShadowMap {
public:
    /// Creates the map and compiles the depth program (te::Error on failure).
    explicit ShadowMap(const ShadowOptions& options = {}, const ShaderLoadOptions& shaders = {});
    ~ShadowMap();
    ShadowMap(const ShadowMap&) = delete;
    ShadowMap& operator=(const ShadowMap&) = delete;

    /// Takes new options (the tuning panel): a new map size re-creates the
    /// map, a new sample count regenerates the Poisson disk.
    void setOptions(const ShadowOptions& options);
    const ShadowOptions& options() const { return m_options; } ///< as in use

    /// Points the light and fits its frustum around `casters` (world).
    void setLight(const ShadowLight& light, const Bounds& casters);
    const ShadowLight& light() const { return m_light; } ///< of the last setLight()
    /// The casters' bounds the frustum was last fitted around (world).
    const Bounds& casters() const { return m_casters; }

    /// Starts the depth pass (see above).
    void begin();
    ///@{
    /// Draws a caster placed by `modelToWorld` into the map (between begin() and end()).
    void drawCaster(const Model& model, const glm::mat4& modelToWorld);
    void drawCaster(const Mesh& mesh, const glm::mat4& modelToWorld);
    ///@}
    /// Instances placed by `instances`, each with `modelToInstance` first.
    void drawCasterInstanced(Model& model, std::span<const glm::mat4> instances,
                             const glm::mat4& modelToInstance = glm::mat4(1.0f));
    /// Ends the depth pass; restores the framebuffer and viewport.
    void end();

    /// Sets the shadow uniforms of a program using effects_shadow.glsl (bound
    /// with use()) and binds the map to kShadowMapUnit. `receiverCasts`:
    /// the receiver is also drawn into the map (needs the depth bias against
    /// acne); false for the shadow catcher, which is not, and so gets its
    /// shadow exactly where the casters put it.
    void apply(const Shader& receiver, bool receiverCasts = true) const;
    /// Sets uShadowEnabled = false on a program using effects_shadow.glsl.
    static void disable(const Shader& receiver);

    /// Unit vector from `worldPoint` towards the light.
    glm::vec3 towardLight(const glm::vec3& worldPoint) const;
    const glm::mat4& lightView() const { return m_view; }             ///< world -> light
    const glm::mat4& lightProjection() const { return m_projection; } ///< the light's frustum
    glm::vec2 depthRange() const { return m_depthRange; }             ///< near, far of that frustum
    /// World size of one texel (spot lights: at distance 1 from the light).
    float texelWorld() const { return m_texelWorld; }
    /// The depth map (shadow.mapsize square).
    const Texture& depthTexture() const { return m_target->depthTexture(); }
    /// The Poisson disk's sample offsets, unit disk (shadow.filter = poisson).
    const std::vector<glm::vec2>& poissonDisk() const { return m_disk; }

private:
    void createTarget();
    void drawWith(const glm::mat4& modelToWorld);

    ShadowOptions m_options;
    ShadowLight m_light;
    Bounds m_casters;
    Shader m_depth;
    std::unique_ptr<Framebuffer> m_target;
    std::vector<glm::vec2> m_disk;
    glm::mat4 m_view{1.0f}, m_projection{1.0f};
    glm::vec2 m_depthRange{0.0f, 1.0f};
    glm::vec3 m_toward{0.0f, 0.0f, 1.0f}; ///< directional: towards the light; spot: -axis
    float m_texelWorld = 0.0f;
    float m_spotCos = 0.0f;
    struct Saved;
    std::unique_ptr<Saved> m_saved; ///< the framebuffer and viewport begin() found
};

} // namespace te
