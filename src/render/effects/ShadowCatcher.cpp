#include "../Gl.hpp"
#include "EffectsShaders.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <thirdeye/render/GlState.hpp>
#include <thirdeye/render/effects/ShadowCatcher.hpp>

namespace te {

ShadowCatcher::ShadowCatcher(const ShaderLoadOptions& shaders)
    : m_program(Shader::load("effects_lit.vert", "effects_catcher.frag",
                             detail::effectsShaders(shaders))),
      m_plane(MeshData::plane(1.0f, 1.0f, 1)) {}

glm::mat4 ShadowCatcher::planeTransform(const ShadowOptions& o) {
    return glm::translate(glm::mat4(1.0f), o.catcherOffset);
}

void ShadowCatcher::draw(const ShadowMap& shadows, const glm::mat4& projection,
                         const glm::mat4& view, const glm::mat4& planeToWorld, glm::vec2 size,
                         const glm::vec3& color, float opacity) {
    if (!shadows.options().enabled || opacity <= 0.0f)
        return;
    GLboolean depthWrite = GL_TRUE;
    glGetBooleanv(GL_DEPTH_WRITEMASK, &depthWrite);
    const GLboolean blend = glIsEnabled(GL_BLEND);
    const GLboolean depthTest = glIsEnabled(GL_DEPTH_TEST);
    m_program.use();
    m_program.set("uProjection", projection);
    m_program.set("uView", view);
    m_program.set("uModel", planeToWorld * glm::scale(glm::mat4(1.0f), glm::vec3(size, 1.0f)));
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
