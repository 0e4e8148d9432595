#include <thirdeye/render/Model.hpp>

namespace te {

Model::Model(const ModelData& data) : m_bounds(data.bounds()) {
    for (const auto& p : data.parts)
        m_parts.push_back({Mesh(p.mesh), p.material});
    for (const auto& m : data.materials) {
        Material copy = m;
        copy.diffuseImage = cv::Mat();
        m_materials.push_back(copy);
        m_textures.push_back(
            m.diffuseImage.empty()
                ? Texture()
                : Texture::fromMat(m.diffuseImage, {.filter = TextureFilter::LinearMipmap,
                                                    .wrap = TextureWrap::Repeat}));
    }
}

void Model::setMaterial(const Shader& s, int material) const {
    const auto i = static_cast<std::size_t>(material);
    const Material& m = m_materials[i];
    s.set("uDiffuse", m.diffuse);
    s.set("uSpecular", m.specular);
    s.set("uShininess", m.shininess);
    const bool textured = !m_textures[i].empty();
    s.set("uUseTexture", textured);
    s.set("uDiffuseMap", 0);
    if (textured)
        m_textures[i].bind(0);
}

void Model::draw(const Shader& shader) const {
    for (const auto& p : m_parts) {
        setMaterial(shader, p.material);
        p.mesh.draw();
    }
}

void Model::drawInstanced(const Shader& shader, std::span<const glm::mat4> instances) {
    for (auto& p : m_parts) {
        setMaterial(shader, p.material);
        p.mesh.drawInstanced(instances);
    }
}

} // namespace te
