// Mesh: MeshData uploaded to the GPU (vertex array, vertex and index
// buffers), drawn once or as N instances in one instanced draw. Move-only.
//
// Attribute slots every ThirdEye shader uses:
//   0 position (vec3), 1 normal (vec3), 2 texcoord (vec2),
//   3..6 per-instance model matrix (mat4, columns).
// Without instances the matrix slots read the identity, so one shader (see
// shaders/model.vert) serves plain and instanced draws.
//
//   te::Mesh cube(te::MeshData::cube(0.05f));
//   shader.use();  ...set uniforms...
//   cube.draw();
//   cube.drawInstanced(modelMatrices);    // one glDrawElementsInstanced call
#pragma once

#include <glm/mat4x4.hpp>
#include <span>
#include <thirdeye/render/MeshData.hpp>

namespace te {

/// A triangle mesh on the GPU (vertex array and buffers), RAII.
class Mesh {
public:
    Mesh() = default; ///< empty: draws nothing
    /// Uploads `data` (needs a current context).
    explicit Mesh(const MeshData& data);
    ~Mesh();
    ///@{
    /// Takes over `other`'s GL objects (`other` is left empty).
    Mesh(Mesh&& other) noexcept;
    Mesh& operator=(Mesh&& other) noexcept;
    ///@}
    Mesh(const Mesh&) = delete;
    Mesh& operator=(const Mesh&) = delete;

    void draw() const; ///< one draw call with the bound program
    /// Uploads per-instance model matrices (kept until the next call).
    void setInstances(std::span<const glm::mat4> models);
    /// Draws every instance set with setInstances() in one draw call.
    void drawInstanced() const;
    /// setInstances(models), then drawInstanced().
    void drawInstanced(std::span<const glm::mat4> models) {
        setInstances(models);
        drawInstanced();
    }

    std::size_t indexCount() const { return m_indexCount; }       ///< three per triangle
    std::size_t instanceCount() const { return m_instanceCount; } ///< of the last setInstances()
    const Bounds& bounds() const { return m_bounds; }             ///< of the positions
    bool empty() const { return m_vao == 0; }                     ///< nothing uploaded

private:
    void reset();
    unsigned m_vao = 0, m_vbo = 0, m_ebo = 0, m_instanceVbo = 0;
    std::size_t m_indexCount = 0, m_instanceCount = 0, m_instanceCapacity = 0;
    Bounds m_bounds;
};

} // namespace te
