#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/render/MeshData.hpp>

namespace te {

void Bounds::extend(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
}

void Bounds::extend(const Bounds& b) {
    if (b.empty())
        return;
    extend(b.min);
    extend(b.max);
}

Bounds MeshData::bounds() const {
    Bounds b;
    for (const auto& p : positions)
        b.extend(p);
    return b;
}

void MeshData::computeNormals() {
    normals.assign(positions.size(), glm::vec3(0));
    for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
        const auto a = indices[i], b = indices[i + 1], c = indices[i + 2];
        // The cross product's length is twice the area: area weighting for free.
        const glm::vec3 n = glm::cross(positions[b] - positions[a], positions[c] - positions[a]);
        normals[a] += n;
        normals[b] += n;
        normals[c] += n;
    }
    for (auto& n : normals) {
        const float len = glm::length(n);
        n = len > 0 ? n / len : glm::vec3(0, 0, 1);
    }
}

void MeshData::transform(const glm::mat4& m) {
    const glm::mat3 nm = glm::transpose(glm::inverse(glm::mat3(m)));
    for (auto& p : positions)
        p = glm::vec3(m * glm::vec4(p, 1.0f));
    for (auto& n : normals)
        n = glm::normalize(nm * n);
    if (glm::determinant(glm::mat3(m)) < 0) // a mirror turns triangles inside out
        for (std::size_t i = 0; i + 2 < indices.size(); i += 3)
            std::swap(indices[i + 1], indices[i + 2]);
}

void MeshData::append(const MeshData& o) {
    const auto base = static_cast<std::uint32_t>(positions.size());
    const bool keepUv = (texcoords.size() == positions.size() || positions.empty()) &&
                        o.texcoords.size() == o.positions.size();
    positions.insert(positions.end(), o.positions.begin(), o.positions.end());
    normals.insert(normals.end(), o.normals.begin(), o.normals.end());
    if (keepUv)
        texcoords.insert(texcoords.end(), o.texcoords.begin(), o.texcoords.end());
    else
        texcoords.clear();
    for (auto i : o.indices)
        indices.push_back(base + i);
}

MeshData MeshData::cube(float size) {
    MeshData m;
    const float h = size * 0.5f;
    // Per face: normal, and two axes u, v with u x v = normal.
    const glm::vec3 faces[6][3] = {
        {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}},
    };
    for (const auto& f : faces) {
        const auto base = static_cast<std::uint32_t>(m.positions.size());
        const glm::vec3 n = f[0], u = f[1], v = f[2];
        const glm::vec2 uv[4] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
        const glm::vec3 corners[4] = {n - u - v, n + u - v, n + u + v, n - u + v};
        for (int i = 0; i < 4; ++i) {
            m.positions.push_back(corners[i] * h);
            m.normals.push_back(n);
            m.texcoords.push_back(uv[i]);
        }
        for (auto i : {0u, 1u, 2u, 0u, 2u, 3u})
            m.indices.push_back(base + i);
    }
    return m;
}

MeshData MeshData::plane(float width, float depth, int segments) {
    MeshData m;
    const int n = segments < 1 ? 1 : segments;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const float u = static_cast<float>(i) / n, v = static_cast<float>(j) / n;
            m.positions.push_back({(u - 0.5f) * width, (v - 0.5f) * depth, 0.0f});
            m.normals.push_back({0, 0, 1});
            m.texcoords.push_back({u, 1.0f - v});
        }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const auto a = static_cast<std::uint32_t>(j * (n + 1) + i);
            const auto b = a + 1, c = a + static_cast<std::uint32_t>(n + 1), d = c + 1;
            for (auto k : {a, b, d, a, d, c})
                m.indices.push_back(k);
        }
    return m;
}

MeshData MeshData::sphere(float radius, int segments, int rings) {
    MeshData m;
    const int s = segments < 3 ? 3 : segments, r = rings < 2 ? 2 : rings;
    const float pi = glm::pi<float>();
    for (int j = 0; j <= r; ++j) {
        const float theta = pi * static_cast<float>(j) / r; // from +z down to -z
        for (int i = 0; i <= s; ++i) {
            const float phi = 2 * pi * static_cast<float>(i) / s;
            const glm::vec3 n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
            m.positions.push_back(n * radius);
            m.normals.push_back(n);
            m.texcoords.push_back({static_cast<float>(i) / s, static_cast<float>(j) / r});
        }
    }
    for (int j = 0; j < r; ++j)
        for (int i = 0; i < s; ++i) {
            const auto a = static_cast<std::uint32_t>(j * (s + 1) + i);
            const auto b = a + static_cast<std::uint32_t>(s + 1);
            for (auto k : {a, b, b + 1, a, b + 1, a + 1})
                m.indices.push_back(k);
        }
    return m;
}

MeshData MeshData::torus(float major, float minor, int segments, int sides) {
    MeshData m;
    const int s = segments < 3 ? 3 : segments, t = sides < 3 ? 3 : sides;
    const float pi = glm::pi<float>();
    for (int j = 0; j <= s; ++j) {
        const float u = 2 * pi * static_cast<float>(j) / s;
        const glm::vec3 centre(major * std::cos(u), major * std::sin(u), 0);
        for (int i = 0; i <= t; ++i) {
            const float v = 2 * pi * static_cast<float>(i) / t;
            const glm::vec3 n(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
            m.positions.push_back(centre + n * minor);
            m.normals.push_back(n);
            m.texcoords.push_back({static_cast<float>(j) / s, static_cast<float>(i) / t});
        }
    }
    for (int j = 0; j < s; ++j)
        for (int i = 0; i < t; ++i) {
            const auto a = static_cast<std::uint32_t>(j * (t + 1) + i);
            const auto b = a + static_cast<std::uint32_t>(t + 1);
            for (auto k : {a, b, b + 1, a, b + 1, a + 1})
                m.indices.push_back(k);
        }
    return m;
}

MeshData MeshData::shape(const std::string& name) {
    if (name == "cube")
        return cube(1.0f);
    if (name == "plane")
        return plane(1.0f, 1.0f, 1);
    if (name == "sphere")
        return sphere(0.5f);
    if (name == "torus")
        return torus(0.35f, 0.15f);
    throw Error("shape '" + name + "': unknown; use one of: cube, plane, sphere, torus");
}

} // namespace te
