// glTF 2.0 loading for ModelData (kept apart: tiny_gltf.h is a large header).
#include <algorithm>
#include <cstring>
#include <functional>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string_view>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/ImageFile.hpp>
#include <thirdeye/core/InputFile.hpp>
#include <thirdeye/core/Interrupt.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/render/ModelData.hpp>
#include <tiny_gltf.h>

namespace te {

namespace {

// Images are decoded by OpenCV, whatever tinygltf's build includes, under
// the image pixel cap.
bool decodeImage(tinygltf::Image* image, const int /*index*/, std::string* err,
                 std::string* /*warn*/, int /*reqWidth*/, int /*reqHeight*/,
                 const unsigned char* bytes, int size, void* /*user*/) {
    cv::Mat img;
    const std::string why = te::decodeImage({bytes, size > 0 ? static_cast<std::size_t>(size) : 0u},
                                            cv::IMREAD_COLOR, img);
    if (!why.empty()) {
        if (err)
            *err += "image '" + image->uri + "': " + why + "\n";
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

// Files a glTF refers to (buffers, images): tinygltf joins the decoded URI
// to the base folder we give it; these callbacks take the URI back off and
// let only files inside the model's folder through (te::resolveInside).
struct Confinement {
    std::filesystem::path folder;
    std::string prefix;               // "<folder>/" as tinygltf joins it
    std::vector<std::string> refused; // messages, first one reported
    std::uint64_t maxBytes = 0;
};

std::optional<std::filesystem::path> confined(const std::string& joined, Confinement& c) {
    if (joined.compare(0, c.prefix.size(), c.prefix) != 0)
        return std::nullopt; // tinygltf's second guess ("./<uri>"): never outside the folder
    try {
        return resolveInside(c.folder, joined.substr(c.prefix.size()));
    } catch (const Error& e) {
        c.refused.push_back(e.what());
        return std::nullopt;
    }
}

bool confinedExists(const std::string& joined, void* user) {
    auto& c = *static_cast<Confinement*>(user);
    const auto p = confined(joined, c);
    return p && regularFileProblem(*p).empty();
}

std::string noExpansion(const std::string& path, void*) {
    return path; // tinygltf's default runs wordexp on it
}

bool confinedRead(std::vector<unsigned char>* out, std::string* err, const std::string& joined,
                  void* user) {
    auto& c = *static_cast<Confinement*>(user);
    const auto p = confined(joined, c);
    if (!p) {
        if (err)
            *err = "refused";
        return false;
    }
    try {
        const std::string bytes = readInputFile(*p, c.maxBytes, limitKeys::modelBytes);
        out->assign(bytes.begin(), bytes.end());
        return true;
    } catch (const Error& e) {
        if (err)
            *err = e.what();
        return false;
    }
}

bool noWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err)
        *err = "writing is not supported";
    return false;
}

// The deepest [ / { nesting of JSON text, strings skipped. tinygltf converts
// `extras` and `extensions` to its Value recursively: 100000 nested arrays
// there overflowed the stack, so the nesting is bounded before it parses.
constexpr std::size_t kMaxJsonDepth = 128;
std::size_t jsonDepth(std::string_view t) {
    std::size_t depth = 0, deepest = 0;
    bool inString = false;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const char c = t[i];
        if (inString) {
            if (c == '\\')
                ++i;
            else if (c == '"')
                inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            deepest = std::max(deepest, ++depth);
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return deepest;
}

// The JSON chunk of a .glb (header: magic, version, length; then the first
// chunk's length and type, its data at byte 20), or all of a .gltf.
std::string_view jsonPart(std::string_view bytes, bool binary) {
    if (!binary)
        return bytes;
    if (bytes.size() < 20)
        return {};
    const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
    const std::size_t length = b[12] | (b[13] << 8) | (b[14] << 16) | (std::size_t(b[15]) << 24);
    return bytes.substr(20, std::min(length, bytes.size() - 20));
}

// a + b and a * b, or fail: every size from the file is checked for wrapping.
std::size_t add(std::size_t a, std::size_t b, bool& overflow) {
    std::size_t r = 0;
    overflow = overflow || __builtin_add_overflow(a, b, &r);
    return r;
}
std::size_t mul(std::size_t a, std::size_t b, bool& overflow) {
    std::size_t r = 0;
    overflow = overflow || __builtin_mul_overflow(a, b, &r);
    return r;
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
    Reader(const tinygltf::Model& m, const std::filesystem::path& file, const Limits& caps)
        : m_model(m), m_file(file), m_caps(caps) {}

    // Counts `n` more vertices (or indices, 3 per vertex allowed) of the
    // expanded model against the cap, before anything is allocated.
    void countVertices(std::size_t n) {
        m_vertices += n;
        if (n > m_caps.modelVertices || m_vertices > m_caps.modelVertices)
            fail("the scene expands to more than " + std::to_string(m_caps.modelVertices) +
                 " vertices (node instances counted; raise the limit with " +
                 limitKeys::modelVertices + ")");
    }
    void countIndices(std::size_t n) {
        m_indices += n;
        if (n > 3 * m_caps.modelVertices || m_indices > 3 * m_caps.modelVertices)
            fail("the scene expands to more than " + std::to_string(3 * m_caps.modelVertices) +
                 " indices (3 x " + limitKeys::modelVertices + "; node instances counted)");
    }
    void countInstance() {
        // Instances are where a small file turns into much work: poll here.
        if (interruptRequested())
            checkInterrupted("loading model '" + m_file.string() + "'");
        if (++m_instances > m_caps.modelInstances)
            fail("the scene expands to more than " + std::to_string(m_caps.modelInstances) +
                 " node instances (a node listed as a child of several parents counts once "
                 "per path; raise the limit with " +
                 limitKeys::modelInstances + ")");
    }
    std::size_t count(int index) const { return accessor(index).count; }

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
        const auto [data, stride] = bytes(a, sizeof(float) * static_cast<std::size_t>(components));
        std::vector<float> out(a.count *
                               static_cast<std::size_t>(components)); // bounded by bytes()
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
        if (view.byteStride != 0 && view.byteStride < elementSize)
            fail("a buffer view's byteStride (" + std::to_string(view.byteStride) +
                 ") is smaller than its elements (" + std::to_string(elementSize) + " bytes)");
        const std::size_t stride = view.byteStride ? view.byteStride : elementSize;
        bool overflow = false;
        const std::size_t start = add(view.byteOffset, a.byteOffset, overflow);
        std::size_t end = start;
        if (a.count > 0)
            end = add(start, add(mul(stride, a.count - 1, overflow), elementSize, overflow),
                      overflow);
        const std::size_t viewEnd = add(view.byteOffset, view.byteLength, overflow);
        if (overflow || end > buffer.data.size() || end > viewEnd)
            fail("accessor of " + std::to_string(a.count) +
                 " elements reads past the end of its buffer view or buffer");
        return {buffer.data.data() + start, stride};
    }

    const tinygltf::Model& m_model;
    const std::filesystem::path& m_file;
    Limits m_caps;
    std::size_t m_vertices = 0, m_indices = 0, m_instances = 0;
};

} // namespace

ModelData ModelData::loadGltf(const std::filesystem::path& file) {
    const Limits caps = limits();
    {
        std::error_code ec;
        if (!std::filesystem::exists(file, ec))
            throw Error("model '" + file.string() + "': no such file");
    }
    std::string bytes;
    try {
        bytes = readInputFile(file, caps.modelBytes, limitKeys::modelBytes);
    } catch (const Error& e) {
        throw Error("model '" + file.string() + "': " + e.what());
    }
    Confinement confinement;
    confinement.folder = file.parent_path().empty() ? "." : file.parent_path();
    const std::string base = confinement.folder.string();
    confinement.prefix = base + (base.back() == '/' ? "" : "/");
    confinement.maxBytes = caps.modelBytes;
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&decodeImage, nullptr);
    loader.SetFsCallbacks({&confinedExists, &noExpansion, &confinedRead, &noWrite, &confinement});
    tinygltf::Model gm;
    std::string err, warn;
    const bool binary = file.extension() == ".glb" || file.extension() == ".GLB";
    if (const std::size_t depth = jsonDepth(jsonPart(bytes, binary)); depth > kMaxJsonDepth)
        throw Error("model '" + file.string() + "': its JSON nests " + std::to_string(depth) +
                    " levels deep; ThirdEye reads glTF nested at most " +
                    std::to_string(kMaxJsonDepth) + " levels (is it a glTF file?)");
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    if (bytes.size() > 0xFFFFFFFFu)
        throw Error("model '" + file.string() + "': larger than 4 GiB");
    const auto size = static_cast<unsigned int>(bytes.size());
    bool ok = false;
    checkInterrupted("loading model '" + file.string() + "'"); // tinygltf's parse is one call
    try {
        ok = binary ? loader.LoadBinaryFromMemory(&gm, &err, &warn, data, size, base)
                    : loader.LoadASCIIFromString(&gm, &err, &warn, bytes.data(), size, base);
    } catch (const std::exception& e) { // nlohmann::json on malformed numbers, bad_alloc
        throw Error("model '" + file.string() + "': cannot parse (" + e.what() + ")");
    }
    checkInterrupted("loading model '" + file.string() + "'");
    if (!confinement.refused.empty())
        throw Error("model '" + file.string() + "': " + confinement.refused.front());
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
                if (!img.image.empty() && img.component == 4 && img.bits == 8 && img.width > 0 &&
                    img.height > 0 &&
                    img.image.size() == std::size_t(img.width) * std::size_t(img.height) * 4) {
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

    Reader reader(gm, file, caps);
    std::function<void(int, const glm::mat4&, int)> visit =
        [&](int nodeIndex, const glm::mat4& parent, int depth) {
            if (depth > 64)
                reader.fail("the node hierarchy is too deep (a cycle?)");
            reader.countInstance();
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
                    reader.countVertices(reader.count(pos->second));
                    if (prim.indices >= 0)
                        reader.countIndices(reader.count(prim.indices));
                    else
                        reader.countIndices(reader.count(pos->second));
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
