#include "EffectsShaders.hpp"
#include "Units.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <render/Gl.hpp>
#include <thirdeye/effects/PoissonDisk.hpp>
#include <thirdeye/effects/gl/ShadowMap.hpp>

namespace te {

struct ShadowMap::Saved {
    GLint drawFbo = 0, readFbo = 0;
    GLint viewport[4] = {0, 0, 0, 0};
    GLboolean colorMask[4] = {GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE};
};

Bounds worldBounds(const Bounds& b, const glm::mat4& m) {
    Bounds out;
    if (b.empty())
        return out;
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 c((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                          (i & 4) ? b.max.z : b.min.z);
        out.extend(glm::vec3(m * glm::vec4(c, 1.0f)));
    }
    return out;
}

ShadowMap::ShadowMap(const ShadowOptions& options, const ShaderLoadOptions& shaders)
    : m_options(options), m_saved(std::make_unique<Saved>()) {
    m_depth =
        Shader::load("effects_depth.vert", "effects_depth.frag", detail::effectsShaders(shaders));
    createTarget();
    m_disk = te::poissonDisk(m_options.poissonSamples);
    setLight(m_options.light, Bounds{glm::vec3(-0.05f), glm::vec3(0.05f)});
}

ShadowMap::~ShadowMap() = default;

void ShadowMap::createTarget() {
    FramebufferOptions fo;
    fo.size = {m_options.mapSize, m_options.mapSize};
    fo.color = std::nullopt;
    fo.depth = DepthAttachment::Texture;
    fo.depthFormat = TextureFormat::Depth24;
    fo.textureOptions.filter = TextureFilter::Nearest;
    fo.textureOptions.wrap = TextureWrap::ClampToEdge;
    m_target = std::make_unique<Framebuffer>(fo);
}

void ShadowMap::setOptions(const ShadowOptions& options) {
    const bool resize = options.mapSize != m_options.mapSize;
    const bool disk = options.poissonSamples != m_options.poissonSamples;
    m_options = options;
    if (resize)
        createTarget();
    if (disk)
        m_disk = te::poissonDisk(m_options.poissonSamples);
}

void ShadowMap::setLight(const ShadowLight& light, const Bounds& casters) {
    m_light = light;
    m_casters = casters;
    const glm::vec3 c = casters.empty() ? glm::vec3(0.0f) : casters.center();
    const float r = std::max(0.5f * glm::length(casters.size()), 1e-4f);
    const float n = static_cast<float>(m_options.mapSize);
    auto upFor = [](const glm::vec3& axis) {
        return std::abs(axis.z) < 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    };
    if (light.type == LightType::Directional) {
        glm::vec3 l = light.direction;
        l = glm::length(l) > 0 ? glm::normalize(l) : glm::vec3(0, 0, 1);
        m_toward = l;
        // The eye just outside the casters' sphere: every caster lies in
        // depth 0..1; receivers further away clamp to 1 (still behind).
        const float d = 1.05f * r;
        m_view = glm::lookAt(c + l * d, c, upFor(l));
        m_depthRange = {0.0f, 2.0f * d};
        m_projection = glm::ortho(-r, r, -r, r, m_depthRange.x, m_depthRange.y);
        m_texelWorld = 2.0f * r / n;
        m_spotCos = -1.0f;
    } else {
        const glm::vec3 eye = light.position;
        glm::vec3 axis = light.target - eye;
        axis = glm::length(axis) > 1e-9f ? glm::normalize(axis) : glm::vec3(0, 0, -1);
        m_toward = -axis;
        const float half = glm::radians(std::clamp(light.angle, 1.0f, 80.0f));
        const float dist = glm::length(c - eye);
        const float nearPlane = std::max(1e-4f, 0.5f * (dist - r));
        const float farPlane = std::max(nearPlane * 2.0f, dist + r);
        m_view = glm::lookAt(eye, eye + axis, upFor(axis));
        m_depthRange = {nearPlane, farPlane};
        m_projection = glm::perspective(2.0f * half, 1.0f, nearPlane, farPlane);
        m_texelWorld = 2.0f * std::tan(half) / n;
        m_spotCos = std::cos(half);
    }
}

glm::vec3 ShadowMap::towardLight(const glm::vec3& p) const {
    if (m_light.type == LightType::Directional)
        return m_toward;
    const glm::vec3 d = m_light.position - p;
    return glm::length(d) > 1e-9f ? glm::normalize(d) : m_toward;
}

void ShadowMap::begin() {
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &m_saved->drawFbo);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &m_saved->readFbo);
    glGetIntegerv(GL_VIEWPORT, m_saved->viewport);
    glGetBooleanv(GL_COLOR_WRITEMASK, m_saved->colorMask);
    m_target->bind();
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glClearDepthf(1.0f);
    glClear(GL_DEPTH_BUFFER_BIT);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    gl::setCull(gl::Cull::None);
    m_depth.use();
    m_depth.set("uLightView", m_view);
    m_depth.set("uLightProjection", m_projection);
    m_depth.set("uLightDepthRange", m_depthRange);
}

void ShadowMap::drawWith(const glm::mat4& modelToWorld) {
    m_depth.set("uModel", modelToWorld);
}

void ShadowMap::drawCaster(const Model& model, const glm::mat4& modelToWorld) {
    drawWith(modelToWorld);
    model.draw(m_depth);
}

void ShadowMap::drawCaster(const Mesh& mesh, const glm::mat4& modelToWorld) {
    drawWith(modelToWorld);
    mesh.draw();
}

void ShadowMap::drawCasterInstanced(Model& model, std::span<const glm::mat4> instances,
                                    const glm::mat4& modelToInstance) {
    drawWith(modelToInstance);
    model.drawInstanced(m_depth, instances);
}

void ShadowMap::end() {
    const Saved& s = *m_saved;
    glColorMask(s.colorMask[0], s.colorMask[1], s.colorMask[2], s.colorMask[3]);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(s.drawFbo));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(s.readFbo));
    glViewport(s.viewport[0], s.viewport[1], s.viewport[2], s.viewport[3]);
}

void ShadowMap::apply(const Shader& r, bool receiverCasts) const {
    detail::bindOnUnit(depthTexture(), kShadowMapUnit);
    r.set("uShadowMap", kShadowMapUnit);
    r.set("uShadowEnabled", m_options.enabled);
    r.set("uLightView", m_view);
    r.set("uLightProjection", m_projection);
    r.set("uLightDepthRange", m_depthRange);
    r.set("uLightPerspective", m_light.type == LightType::Spot);
    r.set("uLightPosition", m_light.position);
    r.set("uLightToward", m_toward);
    r.set("uSpotCos", m_spotCos);
    r.set("uTexelWorld", m_texelWorld);
    r.set("uShadowFilter", static_cast<int>(m_options.filter));
    r.set("uPcfRadius", m_options.pcfRadius);
    r.set("uPoissonCount", static_cast<int>(m_disk.size()));
    r.set("uPoissonDisk", m_disk);
    r.set("uPoissonRadius", m_options.poissonRadius);
    r.set("uPoissonRotate", m_options.poissonRotate);
    r.set("uShadowBias",
          receiverCasts ? glm::vec3(m_options.bias, m_options.slopeBias, m_options.normalOffset)
                        : glm::vec3(0.0f));
}

void ShadowMap::disable(const Shader& r) {
    r.set("uShadowEnabled", false);
}

} // namespace te
