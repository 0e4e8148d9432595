// ModelData: a 3D model read from a file — Wavefront OBJ (with its .mtl
// materials) or glTF 2.0 (.gltf / .glb) — as parts of triangle geometry,
// each with a diffuse material. CPU only: upload with te::Model.
//
// OBJ: positions, normals (computed, smooth, when the file has none),
// texture coordinates, diffuse colour (Kd), specular (Ks, Ns), dissolve (d)
// and diffuse texture (map_Kd, relative to the .mtl). glTF: every mesh
// primitive of the default scene with node transforms applied, base colour
// factor and texture. Axes are kept as in the file (OBJ and glTF are
// usually y up; see te::App's model demo for standing one on a marker).
//
// Errors a user can cause — a missing file, a file that is not a model,
// indices out of range, no triangles — throw te::Error naming the file and,
// where the parser says, the line. A missing texture is a warning (the
// diffuse colour is used).
//
//   te::ModelData bunny = te::ModelData::load("../shared/data/models/bunny.obj");
//   bunny.bounds().size();   // metres, as in the file
#pragma once

#include <filesystem>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <opencv2/core/mat.hpp>
#include <string>
#include <thirdeye/render/MeshData.hpp>
#include <vector>

namespace te {

/// A Phong material as the loaders read it.
struct Material {
    std::string name = "default";              ///< as the file names it
    glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f}; ///< linear 0..1, alpha = opacity
    glm::vec3 specular{0.2f};                  ///< specular colour, linear 0..1
    float shininess = 32.0f;                   ///< Phong exponent
    cv::Mat diffuseImage{};                    ///< BGR(A) texture image, empty when none
};

/// A model on the CPU: its parts and materials, as loaded from a file.
struct ModelData {
    /// The triangles of one material.
    struct Part {
        MeshData mesh;    ///< the part's triangles
        int material = 0; ///< index into materials
    };
    std::vector<Part> parts;         ///< one per material used
    std::vector<Material> materials; ///< at least one
    std::filesystem::path source;    ///< the file it came from (empty: made in code)

    Bounds bounds() const;             ///< of every part
    std::size_t triangleCount() const; ///< of every part

    /// By extension: .obj, .gltf, .glb.
    static ModelData load(const std::filesystem::path& file);
    static ModelData loadObj(const std::filesystem::path& file);  ///< Wavefront OBJ (+ MTL)
    static ModelData loadGltf(const std::filesystem::path& file); ///< glTF 2.0 (.gltf, .glb)
    /// One part with one material (procedural shapes).
    static ModelData fromMesh(MeshData mesh, Material material = {});
};

} // namespace te
