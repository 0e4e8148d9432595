// glTF 2.0 loading for ModelData (kept apart: tiny_gltf.h is a large header).
#include <cstring>
#include <functional>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/render/ModelData.hpp>
#include <tiny_gltf.h>

namespace te {

namespace {

// Images are decoded by OpenCV, whatever tinygltf's build includes.
bool decodeImage(tinygltf::Image* image, const int /*index*/, std::string* err,
                 std::string* /*warn*/, int /*reqWidth*/, int /*reqHeight*/,
                 const unsigned char* bytes, int size, void* /*user*/) {
    cv::Mat raw(1, size, CV_8UC1, const_cast<unsigned char*>(bytes));
    cv::Mat img = cv::imdecode(raw, cv::IMREAD_COLOR);
    if (img.empty()) {
        if (err)
            *err += "cannot decode image '" + image->uri + "'\n";
        return false;
    }
    cv::cvtColor(img, img, cv::COLOR_BGR2RGBA);
    image->width = img.cols;
    image->height = img.rows;
    image->component = 4;
    image->bits = 8;
    image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image->image.assign(img.data, img.data + img.total() * img.elemSize());
    return true;
}

glm::mat4 nodeMatrix(const tinygltf::Node& n) {
    if (n.matrix.size() == 16) {
        glm::dmat4 m = glm::make_mat4(n.matrix.data());
        return glm::mat4(m);
    }
    glm::mat4 t(1), r(1), s(1);
    if (n.translation.size() == 3)
        t = glm::translate(glm::mat4(1),
                           glm::vec3(n.translation[0], n.translation[1], n.translation[2]));
    if (n.rotation.size() == 4) // glTF: x, y, z, w
        r = glm::mat4_cast(
            glm::quat(static_cast<float>(n.rotation[3]), static_cast<float>(n.rotation[0]),
                      static_cast<float>(n.rotation[1]), static_cast<float>(n.rotation[2])));
    if (n.scale.size() == 3)
        s = glm::scale(glm::mat4(1), glm::vec3(n.scale[0], n.scale[1], n.scale[2]));
    return t * r * s;
}

class Reader {
public:
    Reader(const tinygltf::Model& m, const std::filesystem::path& file)
        : m_model(m), m_file(file) {}

    [[noreturn]] void fail(const std::string& what) const {
        throw Error("model '" + m_file.string() + "': " + what);
    }

    // Reads accessor `index` as `components` floats per element.
    std::vector<float> floats(int index, int components) const {
        const auto& a = accessor(index);
        if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
            fail("accessor " + std::to_string(index) +
                 " is not float (only float vertex "
                 "attributes are supported)");
        if (tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type)) != components)
            fail("accessor " + std::to_string(index) + " has the wrong number of components");
        std::vector<float> out(a.count * static_cast<std::size_t>(components));
        const auto [data, stride] = bytes(a, sizeof(float) * static_cast<std::size_t>(components));
        for (std::size_t i = 0; i < a.count; ++i)
            std::memcpy(&out[i * static_cast<std::size_t>(components)], data + i * stride,
                        sizeof(float) * static_cast<std::size_t>(components));
        return out;
    }

    std::vector<std::uint32_t> indices(int index) const {
        const auto& a = accessor(index);
        std::size_t size = 0;
        switch (a.componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            size = 1;
            break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            size = 2;
            break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
            size = 4;
            break;
        default:
            fail("index accessor " + std::to_string(index) + " has an invalid type");
        }
        const auto [data, stride] = bytes(a, size);
        std::vector<std::uint32_t> out(a.count);
        for (std::size_t i = 0; i < a.count; ++i) {
            const unsigned char* p = data + i * stride;
            out[i] = size == 1 ? p[0]
                     : size == 2
                         ? static_cast<std::uint32_t>(p[0] | (p[1] << 8))
                         : static_cast<std::uint32_t>(p[0] | (p[1] << 8) | (p[2] << 16) |
                                                      (static_cast<std::uint32_t>(p[3]) << 24));
        }
        return out;
    }

private:
    const tinygltf::Accessor& accessor(int index) const {
        if (index < 0 || static_cast<std::size_t>(index) >= m_model.accessors.size())
            fail("accessor " + std::to_string(index) + " does not exist");
        return m_model.accessors[static_cast<std::size_t>(index)];
    }

    std::pair<const unsigned char*, std::size_t> bytes(const tinygltf::Accessor& a,
                                                       std::size_t elementSize) const {
        if (a.bufferView < 0 ||
            static_cast<std::size_t>(a.bufferView) >= m_model.bufferViews.size())
            fail("an accessor has no buffer view (sparse accessors are not supported)");
        const auto& view = m_model.bufferViews[static_cast<std::size_t>(a.bufferView)];
        if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= m_model.buffers.size())
            fail("a buffer view points to a missing buffer");
        const auto& buffer = m_model.buffers[static_cast<std::size_t>(view.buffer)];
        const std::size_t stride = view.byteStride ? view.byteStride : elementSize;
        const std::size_t start = view.byteOffset + a.byteOffset;
        const std::size_t end = a.count ? start + stride * (a.count - 1) + elementSize : start;
        if (end > buffer.data.size() || end > view.byteOffset + view.byteLength)
            fail("an accessor reads past the end of its buffer");
        return {buffer.data.data() + start, stride};
    }

    const tinygltf::Model& m_model;
    const std::filesystem::path& m_file;
};

} // namespace

ModelData ModelData::loadGltf(const std::filesystem::path& file) {
    {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(file, ec))
            throw Error("model '" + file.string() + "': no such file");
    }
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&decodeImage, nullptr);
    tinygltf::Model gm;
    std::string err, warn;
    const bool binary = file.extension() == ".glb" || file.extension() == ".GLB";
    const bool ok = binary ? loader.LoadBinaryFromFile(&gm, &err, &warn, file.string())
                           : loader.LoadASCIIFromFile(&gm, &err, &warn, file.string());
    while (!err.empty() && err.back() == '\n')
        err.pop_back();
    while (!warn.empty() && warn.back() == '\n')
        warn.pop_back();
    if (!ok)
        throw Error("model '" + file.string() + "': " + (err.empty() ? "cannot parse" : err));
    if (!warn.empty())
        logWarning("model '" + file.string() + "': " + warn);

    ModelData model;
    model.source = file;
    for (const auto& m : gm.materials) {
        Material mat;
        mat.name = m.name;
        const auto& pbr = m.pbrMetallicRoughness;
        if (pbr.baseColorFactor.size() == 4)
            mat.diffuse = {pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2],
                           pbr.baseColorFactor[3]};
        mat.specular = glm::vec3(0.04f + 0.5f * static_cast<float>(pbr.metallicFactor));
        mat.shininess = 2.0f + 126.0f * static_cast<float>(1.0 - pbr.roughnessFactor);
        const int tex = pbr.baseColorTexture.index;
        if (tex >= 0 && static_cast<std::size_t>(tex) < gm.textures.size()) {
            const int src = gm.textures[static_cast<std::size_t>(tex)].source;
            if (src >= 0 && static_cast<std::size_t>(src) < gm.images.size()) {
                const auto& img = gm.images[static_cast<std::size_t>(src)];
                if (!img.image.empty() && img.component == 4 && img.bits == 8) {
                    cv::Mat rgba(img.height, img.width, CV_8UC4,
                                 const_cast<unsigned char*>(img.image.data()));
                    cv::cvtColor(rgba, mat.diffuseImage, cv::COLOR_RGBA2BGRA);
                }
            }
        }
        model.materials.push_back(std::move(mat));
    }
    const int defaultMaterial = static_cast<int>(model.materials.size());
    model.materials.push_back(Material{});

    const Reader reader(gm, file);
    std::function<void(int, const glm::mat4&, int)> visit =
        [&](int nodeIndex, const glm::mat4& parent, int depth) {
            if (depth > 64)
                reader.fail("the node hierarchy is too deep (a cycle?)");
            if (nodeIndex < 0 || static_cast<std::size_t>(nodeIndex) >= gm.nodes.size())
                reader.fail("node " + std::to_string(nodeIndex) + " does not exist");
            const auto& node = gm.nodes[static_cast<std::size_t>(nodeIndex)];
            const glm::mat4 world = parent * nodeMatrix(node);
            if (node.mesh >= 0 && static_cast<std::size_t>(node.mesh) < gm.meshes.size()) {
                for (const auto& prim : gm.meshes[static_cast<std::size_t>(node.mesh)].primitives) {
                    if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) {
                        logWarning("model '" + file.string() +
                                   "': skipping a primitive that is not triangles");
                        continue;
                    }
                    auto pos = prim.attributes.find("POSITION");
                    if (pos == prim.attributes.end())
                        reader.fail("a primitive has no POSITION");
                    MeshData mesh;
                    const auto p = reader.floats(pos->second, 3);
                    for (std::size_t i = 0; i + 2 < p.size(); i += 3)
                        mesh.positions.push_back({p[i], p[i + 1], p[i + 2]});
                    if (auto n = prim.attributes.find("NORMAL"); n != prim.attributes.end()) {
                        const auto v = reader.floats(n->second, 3);
                        for (std::size_t i = 0; i + 2 < v.size(); i += 3)
                            mesh.normals.push_back({v[i], v[i + 1], v[i + 2]});
                    }
                    if (auto t = prim.attributes.find("TEXCOORD_0"); t != prim.attributes.end()) {
                        const auto v = reader.floats(t->second, 2);
                        for (std::size_t i = 0; i + 1 < v.size(); i += 2)
                            mesh.texcoords.push_back({v[i], v[i + 1]}); // glTF: v = 0 at the top
                    }
                    if (prim.indices >= 0) {
                        mesh.indices = reader.indices(prim.indices);
                    } else {
                        for (std::uint32_t i = 0; i < mesh.positions.size(); ++i)
                            mesh.indices.push_back(i);
                    }
                    for (auto i : mesh.indices)
                        if (i >= mesh.positions.size())
                            reader.fail("an index (" + std::to_string(i) + ") is past the " +
                                        std::to_string(mesh.positions.size()) + " vertices");
                    if (mesh.texcoords.size() != mesh.positions.size())
                        mesh.texcoords.clear();
                    if (mesh.normals.size() != mesh.positions.size())
                        mesh.computeNormals();
                    mesh.transform(world);
                    const int mat = prim.material >= 0 && prim.material < defaultMaterial
                                        ? prim.material
                                        : defaultMaterial;
                    if (!mesh.indices.empty())
                        model.parts.push_back({std::move(mesh), mat});
                }
            }
            for (int child : node.children)
                visit(child, world, depth + 1);
        };

    std::vector<int> roots;
    if (gm.defaultScene >= 0 && static_cast<std::size_t>(gm.defaultScene) < gm.scenes.size())
        roots = gm.scenes[static_cast<std::size_t>(gm.defaultScene)].nodes;
    else if (!gm.scenes.empty())
        roots = gm.scenes[0].nodes;
    else
        for (std::size_t i = 0; i < gm.nodes.size(); ++i)
            roots.push_back(static_cast<int>(i));
    for (int r : roots)
        visit(r, glm::mat4(1), 0);
    if (model.parts.empty())
        throw Error("model '" + file.string() + "': no triangle meshes in the scene");
    return model;
}

} // namespace te
