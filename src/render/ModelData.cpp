#include <algorithm>
#include <cctype>
#include <glm/geometric.hpp>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/render/ModelData.hpp>
#include <tiny_obj_loader.h>
#include <tuple>

namespace te {

namespace {

std::string lowerExt(const std::filesystem::path& p) {
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return e;
}

void requireFile(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec))
        throw Error("model '" + file.string() + "': no such file");
    if (!std::filesystem::is_regular_file(file, ec))
        throw Error("model '" + file.string() + "': not a regular file");
}

cv::Mat readTexture(const std::filesystem::path& file, const std::filesystem::path& model) {
    cv::Mat img = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
    if (img.empty()) {
        logWarning("model '" + model.string() + "': cannot read texture '" + file.string() +
                   "'; using the diffuse colour");
        return {};
    }
    if (img.depth() == CV_16U)
        img.convertTo(img, CV_8U, 1.0 / 257.0);
    if (img.channels() == 1)
        cv::cvtColor(img, img, cv::COLOR_GRAY2BGR);
    return img;
}

} // namespace

Bounds ModelData::bounds() const {
    Bounds b;
    for (const auto& p : parts)
        b.extend(p.mesh.bounds());
    return b;
}

std::size_t ModelData::triangleCount() const {
    std::size_t n = 0;
    for (const auto& p : parts)
        n += p.mesh.triangleCount();
    return n;
}

ModelData ModelData::fromMesh(MeshData mesh, Material material) {
    ModelData m;
    if (mesh.normals.size() != mesh.positions.size())
        mesh.computeNormals();
    m.parts.push_back({std::move(mesh), 0});
    m.materials.push_back(std::move(material));
    m.source = "<procedural>";
    return m;
}

ModelData ModelData::load(const std::filesystem::path& file) {
    const std::string ext = lowerExt(file);
    if (ext == ".obj")
        return loadObj(file);
    if (ext == ".gltf" || ext == ".glb")
        return loadGltf(file);
    throw Error("model '" + file.string() + "': unknown extension '" + ext +
                "'; ThirdEye reads .obj, .gltf and .glb");
}

ModelData ModelData::loadObj(const std::filesystem::path& file) {
    requireFile(file);
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    config.mtl_search_path = file.parent_path().string();
    tinyobj::ObjReader reader;
    const bool ok = reader.ParseFromFile(file.string(), config);
    std::string err = reader.Error();
    while (!err.empty() && err.back() == '\n')
        err.pop_back();
    if (!ok)
        throw Error("model '" + file.string() + "': " + (err.empty() ? "cannot parse" : err));
    if (!reader.Warning().empty()) {
        std::string w = reader.Warning();
        while (!w.empty() && w.back() == '\n')
            w.pop_back();
        logWarning("model '" + file.string() + "': " + w);
    }
    const auto& attrib = reader.GetAttrib();
    const auto& shapes = reader.GetShapes();
    const auto& mats = reader.GetMaterials();

    ModelData model;
    model.source = file;
    for (const auto& m : mats) {
        Material mat;
        mat.name = m.name;
        mat.diffuse = {m.diffuse[0], m.diffuse[1], m.diffuse[2], m.dissolve};
        mat.specular = {m.specular[0], m.specular[1], m.specular[2]};
        mat.shininess = m.shininess > 0 ? m.shininess : 32.0f;
        if (!m.diffuse_texname.empty())
            mat.diffuseImage = readTexture(file.parent_path() / m.diffuse_texname, file);
        model.materials.push_back(std::move(mat));
    }
    const int defaultMaterial = static_cast<int>(model.materials.size());
    model.materials.push_back(Material{});

    const auto vCount = attrib.vertices.size() / 3;
    const auto nCount = attrib.normals.size() / 3;
    const auto tCount = attrib.texcoords.size() / 2;

    // One part per material; vertices unified per (position, normal, uv) triple.
    struct Build {
        MeshData mesh;
        std::map<std::tuple<int, int, int>, std::uint32_t> lookup;
        std::vector<int> positionIndex; // per vertex: the OBJ position it came from
        bool missingNormals = false;
        bool missingUv = false;
    };
    std::map<int, Build> builds;
    for (const auto& shape : shapes) {
        const auto& idx = shape.mesh.indices;
        for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
            const int matId = shape.mesh.material_ids.size() > f ? shape.mesh.material_ids[f] : -1;
            Build& b = builds[matId >= 0 && matId < defaultMaterial ? matId : defaultMaterial];
            for (int k = 0; k < 3; ++k) {
                const auto& i = idx[f * 3 + static_cast<std::size_t>(k)];
                if (i.vertex_index < 0 || static_cast<std::size_t>(i.vertex_index) >= vCount)
                    throw Error("model '" + file.string() + "': face " + std::to_string(f + 1) +
                                " of '" + shape.name + "' uses vertex " +
                                std::to_string(i.vertex_index + 1) + " but the file has " +
                                std::to_string(vCount));
                const int ni =
                    (i.normal_index >= 0 && static_cast<std::size_t>(i.normal_index) < nCount)
                        ? i.normal_index
                        : -1;
                const int ti =
                    (i.texcoord_index >= 0 && static_cast<std::size_t>(i.texcoord_index) < tCount)
                        ? i.texcoord_index
                        : -1;
                b.missingNormals = b.missingNormals || ni < 0;
                b.missingUv = b.missingUv || ti < 0;
                const auto key = std::make_tuple(i.vertex_index, ni, ti);
                auto it = b.lookup.find(key);
                if (it == b.lookup.end()) {
                    const auto v = static_cast<std::size_t>(i.vertex_index);
                    b.mesh.positions.push_back({attrib.vertices[3 * v], attrib.vertices[3 * v + 1],
                                                attrib.vertices[3 * v + 2]});
                    if (ni >= 0) {
                        const auto n = static_cast<std::size_t>(ni);
                        b.mesh.normals.push_back({attrib.normals[3 * n], attrib.normals[3 * n + 1],
                                                  attrib.normals[3 * n + 2]});
                    } else {
                        b.mesh.normals.push_back({0, 0, 0});
                    }
                    if (ti >= 0) {
                        const auto t = static_cast<std::size_t>(ti);
                        // OBJ's v runs up from the image's bottom row.
                        b.mesh.texcoords.push_back(
                            {attrib.texcoords[2 * t], 1.0f - attrib.texcoords[2 * t + 1]});
                    } else {
                        b.mesh.texcoords.push_back({0, 0});
                    }
                    b.positionIndex.push_back(i.vertex_index);
                    it = b.lookup
                             .emplace(key, static_cast<std::uint32_t>(b.mesh.positions.size() - 1))
                             .first;
                }
                b.mesh.indices.push_back(it->second);
            }
        }
    }
    for (auto& [matId, b] : builds) {
        if (b.mesh.indices.empty())
            continue;
        if (b.missingNormals) {
            // Smooth over OBJ positions, so vertices split by texture seams
            // still share one normal.
            MeshData byPosition;
            byPosition.positions.assign(vCount, glm::vec3(0));
            for (std::size_t v = 0; v < vCount; ++v)
                byPosition.positions[v] = {attrib.vertices[3 * v], attrib.vertices[3 * v + 1],
                                           attrib.vertices[3 * v + 2]};
            for (auto i : b.mesh.indices)
                byPosition.indices.push_back(static_cast<std::uint32_t>(b.positionIndex[i]));
            byPosition.computeNormals();
            for (std::size_t i = 0; i < b.mesh.normals.size(); ++i)
                b.mesh.normals[i] =
                    byPosition.normals[static_cast<std::size_t>(b.positionIndex[i])];
        }
        for (auto& n : b.mesh.normals) {
            const float len = glm::length(n);
            n = len > 0 ? n / len : glm::vec3(0, 0, 1);
        }
        if (b.missingUv)
            b.mesh.texcoords.clear();
        model.parts.push_back({std::move(b.mesh), matId});
    }
    if (model.parts.empty())
        throw Error("model '" + file.string() +
                    "': no triangles found (is it a Wavefront OBJ file with 'v' and 'f' lines?)");
    return model;
}

} // namespace te
