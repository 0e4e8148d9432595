#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <glm/geometric.hpp>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <streambuf>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/ImageFile.hpp>
#include <thirdeye/core/InputFile.hpp>
#include <thirdeye/core/Interrupt.hpp>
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

cv::Mat readTexture(const std::filesystem::path& folder, const std::string& name,
                    const std::filesystem::path& model) {
    std::filesystem::path file;
    try {
        file = resolveInside(folder, name);
    } catch (const Error& e) {
        throw Error("model '" + model.string() + "': texture " + e.what());
    }
    cv::Mat img;
    if (const std::string why = readImageFile(file, cv::IMREAD_UNCHANGED, img); !why.empty()) {
        logWarning("model '" + model.string() + "': cannot read texture '" + name + "': " + why +
                   "; using the diffuse colour");
        return {};
    }
    if (img.depth() == CV_16U)
        img.convertTo(img, CV_8U, 1.0 / 257.0);
    if (img.channels() == 1)
        cv::cvtColor(img, img, cv::COLOR_GRAY2BGR);
    return img;
}

// `mtllib` files, read only from inside the model's folder and under the cap.
class ConfinedMaterialReader final : public tinyobj::MaterialReader {
public:
    ConfinedMaterialReader(std::filesystem::path folder, std::uint64_t maxBytes)
        : m_folder(std::move(folder)), m_maxBytes(maxBytes) {}
    bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* matMap, std::string* warn,
                    std::string* err) override {
        std::string text;
        try {
            text = readInputFile(resolveInside(m_folder, name), m_maxBytes, limitKeys::modelBytes);
        } catch (const Error& e) {
            problems.push_back("mtllib " + std::string(e.what()));
            return false;
        }
        std::istringstream in(text);
        tinyobj::LoadMtl(matMap, materials, &in, warn, err);
        return true;
    }
    std::vector<std::string> problems;

private:
    std::filesystem::path m_folder;
    std::uint64_t m_maxBytes;
};

// The OBJ text for tinyobjloader (one call that parses it all), handed out
// in chunks: on SIGINT/SIGTERM the next chunk is the end of the file, so the
// parse ends within a chunk and the loader then throws te::Interrupted.
class InterruptibleText final : public std::streambuf {
public:
    explicit InterruptibleText(std::string_view text) : m_text(text) {}

protected:
    int_type underflow() override {
        if (m_pos >= m_text.size() || interruptRequested())
            return traits_type::eof();
        const std::size_t n = std::min<std::size_t>(1u << 20, m_text.size() - m_pos);
        char* begin = const_cast<char*>(m_text.data() + m_pos); // read only
        setg(begin, begin, begin + n);
        m_pos += n;
        return traits_type::to_int_type(*begin);
    }

private:
    std::string_view m_text;
    std::size_t m_pos = 0;
};

// Before tinyobjloader parses: faces of at most 255 corners (it records a
// face's corner count in one byte), vertex and corner counts within the cap.
void precheckObj(std::string_view text, const std::filesystem::path& file, const Limits& caps) {
    std::uint64_t vertices = 0, corners = 0;
    std::size_t lineNo = 0;
    for (std::size_t pos = 0; pos < text.size();) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string_view::npos)
            end = text.size();
        const std::string_view line = text.substr(pos, end - pos);
        pos = end + 1;
        if (++lineNo % 65536 == 0)
            checkInterrupted("reading model '" + file.string() + "'");
        std::size_t i = line.find_first_not_of(" \t");
        if (i == std::string_view::npos || i + 1 >= line.size() ||
            (line[i + 1] != ' ' && line[i + 1] != '\t'))
            continue;
        if (line[i] == 'v') {
            if (++vertices > caps.modelVertices)
                throw Error("model '" + file.string() + "': more than " +
                            std::to_string(caps.modelVertices) +
                            " vertices (raise the limit with " + limitKeys::modelVertices + ")");
            // x y z must be finite numbers (tinyobjloader would read "nan" as 0 or NaN).
            const std::string coords(line.substr(i + 1));
            const char* c = coords.c_str();
            for (int k = 0; k < 3; ++k) {
                char* end = nullptr;
                const double value = std::strtod(c, &end);
                if (end == c || !std::isfinite(value))
                    throw Error("model '" + file.string() + "': vertex " +
                                std::to_string(vertices) +
                                " is not a finite number (NaN or infinity)");
                c = end;
            }
        } else if (line[i] == 'f') {
            std::size_t n = 0;
            bool outOfRange = false;
            for (std::size_t k = i + 1; k < line.size();) {
                while (k < line.size() && (line[k] == ' ' || line[k] == '\t' || line[k] == '\r'))
                    ++k;
                if (k >= line.size() || line[k] == '#')
                    break;
                ++n;
                // The position index, which tinyobjloader's triangulation
                // reads unchecked: it must name a vertex defined above.
                const bool negative = line[k] == '-';
                std::size_t d = negative ? k + 1 : k;
                std::uint64_t v = 0;
                while (d < line.size() && line[d] >= '0' && line[d] <= '9' && v <= vertices)
                    v = v * 10 + static_cast<std::uint64_t>(line[d++] - '0');
                outOfRange = outOfRange || v == 0 || v > vertices;
                k = d;
                while (k < line.size() && line[k] != ' ' && line[k] != '\t' && line[k] != '\r')
                    ++k;
            }
            if (n > 3 && outOfRange)
                throw Error("model '" + file.string() + "':" + std::to_string(lineNo) +
                            ": a face uses a vertex that is not defined before it (the file has " +
                            std::to_string(vertices) + " so far)");
            if (n > 255)
                throw Error("model '" + file.string() + "':" + std::to_string(lineNo) +
                            ": a face with " + std::to_string(n) +
                            " corners; ThirdEye reads faces of at most 255, the most its OBJ "
                            "parser (tinyobjloader) can record (triangulate it in a modelling "
                            "tool)");
            corners += n;
            if (corners > 3 * caps.modelVertices)
                throw Error("model '" + file.string() + "': more than " +
                            std::to_string(3 * caps.modelVertices) + " face corners (3 x " +
                            limitKeys::modelVertices + ")");
        }
    }
}

void requireFinite(const std::vector<tinyobj::real_t>& values, std::size_t per, const char* what,
                   const std::filesystem::path& file) {
    for (std::size_t i = 0; i < values.size(); ++i)
        if (!std::isfinite(values[i]))
            throw Error("model '" + file.string() + "': " + what + " " +
                        std::to_string(i / per + 1) + " is not a finite number (NaN or infinity)");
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
    const Limits caps = limits();
    {
        std::error_code ec;
        if (!std::filesystem::exists(file, ec))
            throw Error("model '" + file.string() + "': no such file");
    }
    std::string text;
    try {
        text = readInputFile(file, caps.modelBytes, limitKeys::modelBytes);
    } catch (const Error& e) {
        throw Error("model '" + file.string() + "': " + e.what());
    }
    precheckObj(text, file, caps);
    const std::filesystem::path folder = file.parent_path().empty() ? "." : file.parent_path();
    ConfinedMaterialReader mtl(folder, caps.modelBytes);
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> mats;
    std::string warn, err;
    bool ok = false;
    const std::string doing = "loading model '" + file.string() + "'";
    {
        InterruptibleText buffer(text);
        std::istream in(&buffer);
        // triangulate = false: faces are triangulated below, in linear time.
        ok = tinyobj::LoadObj(&attrib, &shapes, &mats, &warn, &err, &in, &mtl, false, false);
    }
    text = std::string();
    checkInterrupted(doing); // the parse may have stopped short
    if (!mtl.problems.empty())
        throw Error("model '" + file.string() + "': " + mtl.problems.front());
    while (!err.empty() && err.back() == '\n')
        err.pop_back();
    if (!ok)
        throw Error("model '" + file.string() + "': " + (err.empty() ? "cannot parse" : err));
    while (!warn.empty() && warn.back() == '\n')
        warn.pop_back();
    if (!warn.empty())
        logWarning("model '" + file.string() + "': " + warn);
    requireFinite(attrib.vertices, 3, "vertex", file);
    requireFinite(attrib.normals, 3, "normal", file);
    requireFinite(attrib.texcoords, 2, "texture coordinate", file);

    ModelData model;
    model.source = file;
    for (const auto& m : mats) {
        Material mat;
        mat.name = m.name;
        mat.diffuse = {m.diffuse[0], m.diffuse[1], m.diffuse[2], m.dissolve};
        mat.specular = {m.specular[0], m.specular[1], m.specular[2]};
        mat.shininess = m.shininess > 0 ? m.shininess : 32.0f;
        if (!m.diffuse_texname.empty())
            mat.diffuseImage = readTexture(folder, m.diffuse_texname, file);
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
        std::size_t first = 0; // of face f in idx
        for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
            if (f % 65536 == 0)
                checkInterrupted(doing);
            const std::size_t corners = shape.mesh.num_face_vertices[f];
            const std::size_t at = first;
            first += corners;
            if (corners < 3 || first > idx.size())
                continue; // a degenerate face
            const int matId = shape.mesh.material_ids.size() > f ? shape.mesh.material_ids[f] : -1;
            Build& b = builds[matId >= 0 && matId < defaultMaterial ? matId : defaultMaterial];
            for (std::size_t k = 0; k < corners; ++k) {
                const int v = idx[at + k].vertex_index;
                if (v < 0 || static_cast<std::size_t>(v) >= vCount)
                    throw Error("model '" + file.string() + "': face " + std::to_string(f + 1) +
                                " of '" + shape.name + "' uses vertex " + std::to_string(v + 1) +
                                " but the file has " + std::to_string(vCount));
            }
            // One corner's vertex in this part (unified per position, normal, uv).
            const auto vertexOf = [&](const tinyobj::index_t& i) -> std::uint32_t {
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
                return it->second;
            };
            // Triangulated here, in time linear in the corners (tinyobjloader's
            // ear clipping is quadratic to cubic in them: a file of 255-corner
            // faces took minutes). A quad is split along its shorter diagonal,
            // as tinyobjloader does; a larger polygon becomes a fan from its
            // first corner, exact for the convex polygons modelling tools
            // export (as three.js's OBJ loader does).
            const auto corner = [&](std::size_t k) { return idx[at + k]; };
            const auto triangle = [&](std::size_t p, std::size_t q, std::size_t r) {
                b.mesh.indices.push_back(vertexOf(corner(p)));
                b.mesh.indices.push_back(vertexOf(corner(q)));
                b.mesh.indices.push_back(vertexOf(corner(r)));
            };
            if (corners == 4) {
                const auto position = [&](std::size_t k) {
                    const auto v = static_cast<std::size_t>(corner(k).vertex_index);
                    return glm::vec3(attrib.vertices[3 * v], attrib.vertices[3 * v + 1],
                                     attrib.vertices[3 * v + 2]);
                };
                const glm::vec3 d02 = position(2) - position(0), d13 = position(3) - position(1);
                if (glm::dot(d02, d02) < glm::dot(d13, d13)) {
                    triangle(0, 1, 2);
                    triangle(0, 2, 3);
                } else {
                    triangle(0, 1, 3);
                    triangle(1, 2, 3);
                }
            } else {
                for (std::size_t k = 1; k + 1 < corners; ++k)
                    triangle(0, k, k + 1);
            }
        }
    }
    for (auto& [matId, b] : builds) {
        checkInterrupted(doing);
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
