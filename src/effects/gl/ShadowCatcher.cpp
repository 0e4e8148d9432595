#include "EffectsShaders.hpp"

#include <algorithm>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <limits>
#include <render/Gl.hpp>
#include <thirdeye/effects/gl/ShadowCatcher.hpp>
#include <thirdeye/render/GlState.hpp>

namespace te {

ShadowCatcher::ShadowCatcher(const ShaderLoadOptions& shaders)
    : m_program(Shader::load("effects_lit.vert", "effects_catcher.frag",
                             detail::effectsShaders(shaders))),
      m_plane(MeshData::plane(1.0f, 1.0f, 1)) {}

glm::mat4 ShadowCatcher::planeTransform(const ShadowOptions& o) {
    return glm::translate(glm::mat4(1.0f), o.catcherOffset);
}

void ShadowCatcher::footprint(const ShadowMap& shadows, const glm::mat4& planeToWorld,
                              glm::vec2 size, glm::vec2& centre, glm::vec2& clipped) {
    centre = glm::vec2(0.0f);
    clipped = size;
    const Bounds& b = shadows.casters();
    if (b.empty())
        return;
    const glm::mat4 toPlane = glm::inverse(planeToWorld);
    const ShadowLight& light = shadows.light();
    const glm::vec3 lightInPlane = glm::vec3(toPlane * glm::vec4(light.position, 1.0f));
    const glm::vec3 towardInPlane =
        glm::mat3(toPlane) * shadows.towardLight(b.center()); // directional: the direction
    glm::vec2 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 w((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                          (i & 4) ? b.max.z : b.min.z);
        const glm::vec3 p = glm::vec3(toPlane * glm::vec4(w, 1.0f));
        glm::vec2 q;
        if (light.type == LightType::Directional) {
            if (towardInPlane.z <= 1e-4f) // grazing or from below: keep the whole plane
                return;
            q = glm::vec2(p) - glm::vec2(towardInPlane) * (std::max(p.z, 0.0f) / towardInPlane.z);
        } else {
            const float h = lightInPlane.z - p.z;
            if (lightInPlane.z <= 1e-4f || h <= 1e-4f) // a corner at or above the light
                return;
            const float t = std::max(p.z, 0.0f) / h;
            q = glm::vec2(p) + (glm::vec2(p) - glm::vec2(lightInPlane)) * t;
        }
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
    }
    // The filter reaches a little beyond the geometric shadow.
    const ShadowOptions& o = shadows.options();
    const float reach = (o.filter == ShadowFilter::Poisson ? o.poissonRadius : 0.0f) +
                        4.0f * (static_cast<float>(o.pcfRadius) + 2.0f) * shadows.texelWorld() *
                            (light.type == LightType::Spot ? glm::length(lightInPlane) : 1.0f);
    lo = glm::max(lo - reach, -0.5f * size);
    hi = glm::min(hi + reach, 0.5f * size);
    if (hi.x <= lo.x || hi.y <= lo.y) {
        clipped = glm::vec2(0.0f);
        return;
    }
    centre = 0.5f * (lo + hi);
    clipped = hi - lo;
}

void ShadowCatcher::draw(const ShadowMap& shadows, const glm::mat4& projection,
                         const glm::mat4& view, const glm::mat4& planeToWorld, glm::vec2 size,
                         const glm::vec3& color, float opacity) {
    if (!shadows.options().enabled || opacity <= 0.0f)
        return;
    glm::vec2 centre, clipped;
    footprint(shadows, planeToWorld, size, centre, clipped);
    if (clipped.x <= 0.0f || clipped.y <= 0.0f)
        return;
    GLboolean depthWrite = GL_TRUE;
    glGetBooleanv(GL_DEPTH_WRITEMASK, &depthWrite);
    const GLboolean blend = glIsEnabled(GL_BLEND);
    const GLboolean depthTest = glIsEnabled(GL_DEPTH_TEST);
    m_program.use();
    m_program.set("uProjection", projection);
    m_program.set("uView", view);
    m_program.set("uModel", planeToWorld *
                                glm::translate(glm::mat4(1.0f), glm::vec3(centre, 0.0f)) *
                                glm::scale(glm::mat4(1.0f), glm::vec3(clipped, 1.0f)));
    m_program.set("uShadowColor", color);
    m_program.set("uShadowOpacity", opacity);
    shadows.apply(m_program, false);
    gl::setDepthTest(true);
    gl::setDepthWrite(false);
    gl::setBlend(gl::Blend::Alpha);
    m_plane.draw();
    // Leave the state as found.
    glDepthMask(depthWrite);
    if (!blend)
        glDisable(GL_BLEND);
    if (!depthTest)
        glDisable(GL_DEPTH_TEST);
}

} // namespace te
