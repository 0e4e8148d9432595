// Model: a ModelData uploaded to the GPU — one Mesh per part, its material
// and texture — drawn with a shader that follows shaders/model.frag's
// uniforms. Move-only.
//
// draw() sets, per part: uDiffuse (vec4), uSpecular (vec3), uShininess,
// uUseTexture and uDiffuseMap (texture unit 0). The caller sets the rest
// (uProjection, uView, uModel, light) after shader.use().
//
//   te::Model bunny(te::ModelData::load("bunny.obj"));
//   te::Shader lit = te::Shader::load("model.vert", "model.frag");
//   lit.use(); lit.set("uProjection", P); lit.set("uView", V); lit.set("uModel", M); ...
//   bunny.draw(lit);
//   bunny.drawInstanced(lit, placements);   // one draw call per part
#pragma once

#include <span>
#include <thirdeye/render/Mesh.hpp>
#include <thirdeye/render/ModelData.hpp>
#include <thirdeye/render/Shader.hpp>
#include <thirdeye/render/Texture.hpp>
#include <vector>

namespace te {

/// A model on the GPU: one Mesh per part with its material and texture.
class Model {
public:
    Model() = default; ///< empty: draws nothing
    /// Uploads `data` (needs a current context).
    explicit Model(const ModelData& data);

    /// Draws every part with `shader` (bound), setting its material uniforms.
    void draw(const Shader& shader) const;
    /// The same, once per instance matrix, one draw call per part.
    void drawInstanced(const Shader& shader, std::span<const glm::mat4> instances);

    const Bounds& bounds() const { return m_bounds; }        ///< of every part
    std::size_t partCount() const { return m_parts.size(); } ///< parts (one per material)
    bool empty() const { return m_parts.empty(); }           ///< nothing uploaded

private:
    struct Part {
        Mesh mesh;
        int material = 0;
    };
    void setMaterial(const Shader& shader, int material) const;

    std::vector<Part> m_parts;
    std::vector<Material> m_materials; ///< images released after upload
    std::vector<Texture> m_textures;   ///< one per material (empty when none)
    Bounds m_bounds;
};

} // namespace te
