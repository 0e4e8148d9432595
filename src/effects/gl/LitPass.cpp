#include "EffectsShaders.hpp"

#include <string>
#include <thirdeye/effects/gl/LitPass.hpp>

namespace te {

void applyLight(const Shader& s, const glm::mat4& view, const glm::vec3& towardLightWorld,
                const LightUniforms& light) {
    glm::vec3 l = glm::mat3(view) * towardLightWorld;
    const float len = glm::length(l);
    s.set("uLightDirection", len > 0 ? l / len : glm::vec3(0, 0, 1));
    s.set("uLightColor", light.lightColor);
    s.set("uAmbient", light.ambient);
    s.set("uUseSh", light.useSh);
    s.set("uShStrength", light.shStrength);
    static const char* const kNames[9] = {"uSh[0]", "uSh[1]", "uSh[2]", "uSh[3]", "uSh[4]",
                                          "uSh[5]", "uSh[6]", "uSh[7]", "uSh[8]"};
    for (std::size_t k = 0; k < 9; ++k)
        s.set(kNames[k], light.sh.c[k]);
}

LitPass::LitPass(const ShaderLoadOptions& shaders)
    : m_program(
          Shader::load("effects_lit.vert", "effects_lit.frag", detail::effectsShaders(shaders))) {}

void LitPass::begin(const glm::mat4& projection, const glm::mat4& view,
                    const glm::vec3& towardLightWorld, const LightUniforms& light,
                    const ShadowMap* shadows) {
    m_program.use();
    m_program.set("uProjection", projection);
    m_program.set("uView", view);
    m_program.set("uDiffuseMap", 0);
    applyLight(m_program, view, towardLightWorld, light);
    if (shadows) {
        shadows->apply(m_program, true);
    } else {
        m_program.set("uShadowMap", kShadowMapUnit);
        ShadowMap::disable(m_program);
    }
}

void LitPass::draw(const Model& model, const glm::mat4& modelToWorld) {
    m_program.set("uModel", modelToWorld);
    model.draw(m_program);
}

void LitPass::draw(const Mesh& mesh, const glm::mat4& modelToWorld, const Material& material) {
    m_program.set("uModel", modelToWorld);
    m_program.set("uDiffuse", material.diffuse);
    m_program.set("uSpecular", material.specular);
    m_program.set("uShininess", material.shininess);
    m_program.set("uUseTexture", false);
    mesh.draw();
}

} // namespace te
