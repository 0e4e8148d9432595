// MeshData: triangle geometry on the CPU — positions, normals, texture
// coordinates, indices — and the procedural shapes (cube, plane, sphere,
// torus). Upload it with te::Mesh; load files with te::ModelData.
//
// Conventions: units are metres, like marker sizes; shapes are centred at the
// origin with z up (a marker's z axis points out of the marker), so a shape
// translated by half its height stands on the marker. Triangles wind
// counter-clockwise seen from outside.
//
//   te::MeshData torus = te::MeshData::torus(0.03f, 0.01f);
//   torus.transform(glm::translate(glm::mat4(1), {0, 0, 0.01f}));
#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <limits>
#include <string>
#include <vector>

namespace te {

/// An axis-aligned box; empty until extended.
struct Bounds {
    glm::vec3 min{std::numeric_limits<float>::max()};    ///< smallest corner
    glm::vec3 max{std::numeric_limits<float>::lowest()}; ///< largest corner
    bool empty() const { return min.x > max.x; }         ///< nothing added yet
    /// Extent along each axis (0 when empty).
    glm::vec3 size() const { return empty() ? glm::vec3(0) : max - min; }
    /// The box's centre (0 when empty).
    glm::vec3 center() const { return empty() ? glm::vec3(0) : (min + max) * 0.5f; }
    void extend(const glm::vec3& p); ///< grows to hold `p`
    void extend(const Bounds& b);    ///< grows to hold `b`
};

/// A triangle mesh on the CPU: what loaders and shape generators produce.
struct MeshData {
    std::vector<glm::vec3> positions; ///< vertex positions
    std::vector<glm::vec3> normals;   ///< one per position, unit length
    std::vector<glm::vec2> texcoords; ///< empty, or one per position (v = 0 at the image's top row)
    std::vector<std::uint32_t> indices; ///< three per triangle

    std::size_t vertexCount() const { return positions.size(); }     ///< vertices
    std::size_t triangleCount() const { return indices.size() / 3; } ///< triangles
    Bounds bounds() const;                                           ///< of the positions

    /// Smooth normals: each vertex gets the area-weighted average of the
    /// normals of the triangles that use it.
    void computeNormals();
    /// Applies `m` to positions and (its inverse transpose) to normals.
    void transform(const glm::mat4& m);
    /// Appends `other` (indices shifted); texcoords are kept only when both have them.
    void append(const MeshData& other);

    static MeshData cube(float size = 1.0f); ///< a cube of side `size` centred on the origin
    /// A width x depth rectangle in z = 0 facing +z, split into segments².
    static MeshData plane(float width = 1.0f, float depth = 1.0f, int segments = 1);
    /// A UV sphere centred on the origin (`segments` around z, `rings` from pole to pole).
    static MeshData sphere(float radius = 0.5f, int segments = 32, int rings = 16);
    /// A ring around the z axis: `major` radius to the tube centre, `minor` tube radius.
    static MeshData torus(float major = 0.35f, float minor = 0.15f, int segments = 48,
                          int sides = 24);
    /// "cube", "plane", "sphere" or "torus" of unit size; throws te::Error listing them.
    static MeshData shape(const std::string& name);
};

} // namespace te
