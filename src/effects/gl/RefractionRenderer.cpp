#include "EffectsShaders.hpp"
#include "Units.hpp"

#include <thirdeye/effects/gl/RefractionRenderer.hpp>
#include <thirdeye/effects/gl/ShadowMap.hpp>

namespace te {

RefractionRenderer::RefractionRenderer(const RefractionOptions& options,
                                       const ShaderLoadOptions& shaders)
    : m_options(options), m_program(Shader::load("effects_lit.vert", "effects_refraction.frag",
                                                 detail::effectsShaders(shaders))) {}

void RefractionRenderer::prepare(const cv::Mat& bgr, const cv::Matx33d& K, cv::Size targetSize,
                                 const Viewport& imageViewport) {
    m_targetSize = targetSize;
    m_imageViewport = imageViewport;
    if (m_options.mode == RefractionMode::Screen)
        m_screen.capture(targetSize);
    if (m_options.mode == RefractionMode::Cubemap || m_options.reflection)
        m_cube.update(bgr, K, m_options.cubeSize);
}

void RefractionRenderer::bind(const glm::mat4& projection, const glm::mat4& view,
                              const glm::mat4& modelToWorld) {
    m_program.use();
    m_program.set("uProjection", projection);
    m_program.set("uView", view);
    m_program.set("uModel", modelToWorld);
    m_program.set("uMode", m_options.mode == RefractionMode::Screen ? 0 : 1);
    m_program.set("uEta", m_options.index);
    m_program.set("uDepth", m_options.depth);
    m_program.set("uReflection", m_options.reflection && !m_cube.empty());
    m_program.set("uReflectivity", m_options.reflectivity);
    m_program.set("uTint", m_options.tint);
    m_program.set("uTargetSize", glm::vec2(m_targetSize.width, m_targetSize.height));
    m_program.set("uImageRect", glm::vec4(m_imageViewport.x, m_imageViewport.y,
                                          m_imageViewport.width, m_imageViewport.height));
    m_program.set("uScreen", kScreenUnit);
    m_program.set("uEnvironment", kEnvironmentUnit);
    m_program.set("uDiffuseMap", 0);
    if (m_screen.size().area() > 0)
        detail::bindOnUnit(m_screen.texture(), kScreenUnit);
    if (!m_cube.empty())
        detail::bindOnUnit(m_cube.texture(), kEnvironmentUnit);
}

void RefractionRenderer::draw(const Model& model, const glm::mat4& projection,
                              const glm::mat4& view, const glm::mat4& modelToWorld) {
    bind(projection, view, modelToWorld);
    model.draw(m_program);
}

void RefractionRenderer::draw(const Mesh& mesh, const glm::mat4& projection, const glm::mat4& view,
                              const glm::mat4& modelToWorld) {
    bind(projection, view, modelToWorld);
    mesh.draw();
}

} // namespace te
