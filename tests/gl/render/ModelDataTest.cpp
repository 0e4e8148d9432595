#include <SharedData.hpp>
#include <filesystem>
#include <fstream>
#include <gmock/gmock.h>
#include <opencv2/imgcodecs.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/render/ModelData.hpp>

using namespace te;
using ::testing::HasSubstr;

namespace {

class ModelDataTest : public ::testing::Test {
protected:
    void SetUp() override {
        m_dir = std::filesystem::temp_directory_path() /
                ("thirdeye-models-" + std::to_string(::getpid()) + "-" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(m_dir);
    }
    void TearDown() override { std::filesystem::remove_all(m_dir); }
    std::filesystem::path write(const std::string& name, const std::string& text) {
        std::ofstream(m_dir / name) << text;
        return m_dir / name;
    }
    std::string errorOf(const std::filesystem::path& p) {
        try {
            ModelData::load(p);
        } catch (const Error& e) {
            return e.what();
        }
        return "(no error)";
    }
    std::filesystem::path m_dir;
};

// A unit quad as two triangles, 4 positions, uv, normals, in glTF with its
// buffer embedded as base64: positions (48 bytes) + indices (12 bytes).
std::string quadGltf() {
    const float pos[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    const std::uint16_t idx[6] = {0, 1, 2, 0, 2, 3};
    std::string bytes(reinterpret_cast<const char*>(pos), sizeof(pos));
    bytes.append(reinterpret_cast<const char*>(idx), sizeof(idx));
    static const char* b64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string enc;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::uint32_t n =
            (static_cast<unsigned char>(bytes[i]) << 16) |
            (i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) << 8 : 0) |
            (i + 2 < bytes.size() ? static_cast<unsigned char>(bytes[i + 2]) : 0);
        enc += b64[(n >> 18) & 63];
        enc += b64[(n >> 12) & 63];
        enc += i + 1 < bytes.size() ? b64[(n >> 6) & 63] : '=';
        enc += i + 2 < bytes.size() ? b64[n & 63] : '=';
    }
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
"nodes":[{"mesh":0,"translation":[0,0,2]}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"material":0}]}],
"materials":[{"pbrMetallicRoughness":{"baseColorFactor":[1,0.5,0.25,1]}}],
"buffers":[{"byteLength":60,"uri":"data:application/octet-stream;base64,)" +
           enc + R"("}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":12}],
"accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
{"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"}]})";
}

} // namespace

TEST_F(ModelDataTest, ObjWithMaterialsTexcoordsAndATexture) {
    cv::imwrite((m_dir / "checker.png").string(), cv::Mat(4, 4, CV_8UC3, cv::Scalar(10, 20, 30)));
    write("two.mtl", "newmtl red\nKd 1 0 0\nKs 0.5 0.5 0.5\nNs 10\n"
                     "newmtl tex\nKd 1 1 1\nmap_Kd checker.png\n");
    const auto obj = write("two.obj", "mtllib two.mtl\n"
                                      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                      "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                      "usemtl red\nf 1/1 2/2 3/3\n"
                                      "usemtl tex\nf 1/1 3/3 4/4\n");
    const ModelData m = ModelData::load(obj);
    ASSERT_EQ(m.parts.size(), 2u);
    EXPECT_EQ(m.triangleCount(), 2u);
    const auto& red = m.materials[static_cast<std::size_t>(m.parts[0].material)];
    EXPECT_EQ(red.name, "red");
    EXPECT_EQ(red.diffuse, glm::vec4(1, 0, 0, 1));
    EXPECT_FLOAT_EQ(red.shininess, 10.0f);
    const auto& tex = m.materials[static_cast<std::size_t>(m.parts[1].material)];
    ASSERT_FALSE(tex.diffuseImage.empty());
    EXPECT_EQ(tex.diffuseImage.at<cv::Vec3b>(0, 0), cv::Vec3b(10, 20, 30));
    ASSERT_EQ(m.parts[0].mesh.texcoords.size(), m.parts[0].mesh.positions.size());
    // No normals in the file: computed, facing +z for this counter-clockwise quad.
    for (const auto& n : m.parts[0].mesh.normals)
        EXPECT_NEAR(n.z, 1.0f, 1e-6f);
}

TEST_F(ModelDataTest, TheBunnyHasComputedSmoothNormals) {
    TE_REQUIRE_SHARED(path, "models/bunny.obj");
    const ModelData m = ModelData::load(path);
    ASSERT_EQ(m.parts.size(), 1u);
    EXPECT_EQ(m.triangleCount(), 3674u); // as shared/data/README.md says
    EXPECT_EQ(m.parts[0].mesh.vertexCount(), 1839u);
    EXPECT_TRUE(m.parts[0].mesh.texcoords.empty());
    for (const auto& n : m.parts[0].mesh.normals)
        ASSERT_NEAR(glm::length(n), 1.0f, 1e-4f);
}

TEST_F(ModelDataTest, MissingFilesAndUnknownExtensionsAreClearErrors) {
    EXPECT_THAT(errorOf(m_dir / "nope.obj"), HasSubstr("nope.obj': no such file"));
    EXPECT_THAT(errorOf(write("a.stl", "solid")), HasSubstr("unknown extension '.stl'"));
    EXPECT_THAT(errorOf(m_dir / "nope.gltf"), HasSubstr("nope.gltf': no such file"));
}

TEST_F(ModelDataTest, MalformedObjFilesAreClearErrors) {
    EXPECT_THAT(errorOf(write("text.obj", "this is not a model\njust words\n")),
                HasSubstr("no triangles found"));
    EXPECT_THAT(errorOf(write("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")),
                HasSubstr("range.obj"));
}

TEST_F(ModelDataTest, MissingTexturesAreWarningsNotFailures) {
    write("m.mtl", "newmtl a\nKd 0 1 0\nmap_Kd gone.png\n");
    const auto obj = write("m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n");
    LogCapture log;
    const ModelData m = ModelData::load(obj);
    EXPECT_TRUE(log.contains("gone.png", LogLevel::Warning));
    EXPECT_TRUE(m.materials[static_cast<std::size_t>(m.parts[0].material)].diffuseImage.empty());
}

TEST_F(ModelDataTest, GltfWithNodeTransformAndBaseColour) {
    const ModelData m = ModelData::load(write("quad.gltf", quadGltf()));
    ASSERT_EQ(m.parts.size(), 1u);
    EXPECT_EQ(m.triangleCount(), 2u);
    EXPECT_NEAR(m.bounds().min.z, 2.0f, 1e-6f); // the node's translation applied
    EXPECT_EQ(m.materials[0].diffuse, glm::vec4(1, 0.5f, 0.25f, 1));
    for (const auto& n : m.parts[0].mesh.normals)
        EXPECT_NEAR(n.z, 1.0f, 1e-6f);
}

TEST_F(ModelDataTest, MalformedGltfIsAClearError) {
    const std::string msg = errorOf(write("bad.gltf", "{\"asset\": {\"version\": \"2.0\"}, "));
    EXPECT_THAT(msg, HasSubstr("bad.gltf"));
    std::string broken = quadGltf();
    broken.replace(broken.find("\"count\":4"), 9, "\"count\":400");
    EXPECT_THAT(errorOf(write("short.gltf", broken)), HasSubstr("short.gltf"));
}
