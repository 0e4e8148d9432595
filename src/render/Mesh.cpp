#include "Gl.hpp"

#include <cassert>
#include <thirdeye/render/Mesh.hpp>
#include <utility>
#include <vector>

namespace te {

namespace {

constexpr GLuint kInstanceSlot = 3; // 3..6

// Vertices are interleaved: position, normal, texcoord (8 floats).
struct Vertex {
    float p[3], n[3], t[2];
};

void setIdentityInstance() {
    for (GLuint c = 0; c < 4; ++c)
        glVertexAttrib4f(kInstanceSlot + c, c == 0 ? 1.f : 0.f, c == 1 ? 1.f : 0.f,
                         c == 2 ? 1.f : 0.f, c == 3 ? 1.f : 0.f);
}

} // namespace

Mesh::Mesh(const MeshData& data) : m_indexCount(data.indices.size()), m_bounds(data.bounds()) {
    assert(data.normals.size() == data.positions.size());
    const bool uv = data.texcoords.size() == data.positions.size();
    std::vector<Vertex> vertices(data.positions.size());
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        const auto& p = data.positions[i];
        const auto& n = data.normals[i];
        const glm::vec2 t = uv ? data.texcoords[i] : glm::vec2(0);
        vertices[i] = {{p.x, p.y, p.z}, {n.x, n.y, n.z}, {t.x, t.y}};
    }
    glGenVertexArrays(1, &m_vao);
    glBindVertexArray(m_vao);
    glGenBuffers(1, &m_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, m_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
                 vertices.data(), GL_STATIC_DRAW);
    glGenBuffers(1, &m_ebo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m_ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(data.indices.size() * sizeof(std::uint32_t)),
                 data.indices.data(), GL_STATIC_DRAW);
    const auto stride = static_cast<GLsizei>(sizeof(Vertex));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(0));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<void*>(offsetof(Vertex, n)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<void*>(offsetof(Vertex, t)));
    glGenBuffers(1, &m_instanceVbo);
    glBindBuffer(GL_ARRAY_BUFFER, m_instanceVbo);
    for (GLuint c = 0; c < 4; ++c) {
        glVertexAttribPointer(kInstanceSlot + c, 4, GL_FLOAT, GL_FALSE, sizeof(glm::mat4),
                              reinterpret_cast<void*>(sizeof(glm::vec4) * c));
        glVertexAttribDivisor(kInstanceSlot + c, 1);
    }
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

Mesh::~Mesh() {
    reset();
}

void Mesh::reset() {
    if (m_vao)
        glDeleteVertexArrays(1, &m_vao);
    if (m_vbo)
        glDeleteBuffers(1, &m_vbo);
    if (m_ebo)
        glDeleteBuffers(1, &m_ebo);
    if (m_instanceVbo)
        glDeleteBuffers(1, &m_instanceVbo);
    m_vao = m_vbo = m_ebo = m_instanceVbo = 0;
}

Mesh::Mesh(Mesh&& o) noexcept
    : m_vao(std::exchange(o.m_vao, 0u)), m_vbo(std::exchange(o.m_vbo, 0u)),
      m_ebo(std::exchange(o.m_ebo, 0u)), m_instanceVbo(std::exchange(o.m_instanceVbo, 0u)),
      m_indexCount(o.m_indexCount), m_instanceCount(o.m_instanceCount),
      m_instanceCapacity(o.m_instanceCapacity), m_bounds(o.m_bounds) {}

Mesh& Mesh::operator=(Mesh&& o) noexcept {
    if (this != &o) {
        reset();
        m_vao = std::exchange(o.m_vao, 0u);
        m_vbo = std::exchange(o.m_vbo, 0u);
        m_ebo = std::exchange(o.m_ebo, 0u);
        m_instanceVbo = std::exchange(o.m_instanceVbo, 0u);
        m_indexCount = o.m_indexCount;
        m_instanceCount = o.m_instanceCount;
        m_instanceCapacity = o.m_instanceCapacity;
        m_bounds = o.m_bounds;
    }
    return *this;
}

void Mesh::draw() const {
    glBindVertexArray(m_vao);
    for (GLuint c = 0; c < 4; ++c)
        glDisableVertexAttribArray(kInstanceSlot + c);
    setIdentityInstance();
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(m_indexCount), GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
}

void Mesh::setInstances(std::span<const glm::mat4> models) {
    glBindBuffer(GL_ARRAY_BUFFER, m_instanceVbo);
    const auto bytes = static_cast<GLsizeiptr>(models.size_bytes());
    if (models.size() > m_instanceCapacity) {
        glBufferData(GL_ARRAY_BUFFER, bytes, models.data(), GL_DYNAMIC_DRAW);
        m_instanceCapacity = models.size();
    } else if (!models.empty()) {
        glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, models.data());
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    m_instanceCount = models.size();
}

void Mesh::drawInstanced() const {
    if (m_instanceCount == 0)
        return;
    glBindVertexArray(m_vao);
    for (GLuint c = 0; c < 4; ++c)
        glEnableVertexAttribArray(kInstanceSlot + c);
    glDrawElementsInstanced(GL_TRIANGLES, static_cast<GLsizei>(m_indexCount), GL_UNSIGNED_INT,
                            nullptr, static_cast<GLsizei>(m_instanceCount));
    for (GLuint c = 0; c < 4; ++c)
        glDisableVertexAttribArray(kInstanceSlot + c);
    glBindVertexArray(0);
}

} // namespace te
