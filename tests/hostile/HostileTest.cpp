// Hostile input, one test per class of issue 14: each asserts the error (exit
// code or exception) and its text, that the canary file outside the test's
// folder never appears in any output, and that no output is lost.
#include "RunCommand.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thirdeye/core/AtomicFile.hpp>
#include <thirdeye/core/CameraModel.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/ImageFile.hpp>
#include <thirdeye/core/InputFile.hpp>
#include <thirdeye/core/Interrupt.hpp>
#include <thirdeye/render/ModelData.hpp>
#include <thirdeye/render/Shader.hpp>
#include <thirdeye/render/ShaderSource.hpp>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

const std::string kCanary = "CANARY-3f9a1c-never-print-me";

// root/canary.txt (outside), root/work/ (the test's folder).
struct Sandbox {
    fs::path root;
    fs::path work;
    Sandbox() {
        const auto* t = ::testing::UnitTest::GetInstance()->current_test_info();
        root = fs::temp_directory_path() /
               ("te-hostile-" + std::to_string(::getpid()) + "-" + t->name());
        work = root / "work";
        fs::remove_all(root);
        fs::create_directories(work);
        std::ofstream(root / "canary.txt") << kCanary << "\n";
    }
    ~Sandbox() { fs::remove_all(root); }
    fs::path put(const std::string& name, const std::string& bytes) const {
        const auto p = work / name;
        fs::create_directories(p.parent_path());
        std::ofstream(p, std::ios::binary) << bytes;
        return p;
    }
    std::vector<std::string> names() const {
        std::vector<std::string> out;
        for (const auto& e : fs::directory_iterator(work))
            out.push_back(e.path().filename().string());
        std::sort(out.begin(), out.end());
        return out;
    }
};

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const te::Error& e) {
        return e.what();
    }
    return "(no error)";
}

std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

#ifdef THIRDEYE_CLI
using Result = te::test::CommandResult;
Result cli(const std::string& args, const std::string& env = "") {
    return te::test::runCommand(env + " '" + std::string(THIRDEYE_CLI) + "' " + args + " 2>&1");
}
#endif

double seconds(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// The caps, as a program sets them from its limits.* keys; restored after.
struct CapsFor {
    explicit CapsFor(const std::function<void(te::Limits&)>& change) {
        te::Limits l = te::limits();
        change(l);
        te::setLimits(l);
    }
    ~CapsFor() { te::setLimits(te::Limits{}); }
};

std::string repeat(const std::string& s, int n) {
    std::string out;
    out.reserve(s.size() * static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
        out += s;
    return out;
}

// A glTF with one 36-byte buffer (a triangle) embedded as a data URI.
std::string gltf(const std::string& accessorCount, const std::string& nodes,
                 const std::string& bufferUri = {}) {
    const std::string uri =
        bufferUri.empty() ? "data:application/"
                            "octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"
                          : bufferUri;
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":)" + nodes +
           R"(,"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
           R"("accessors":[{"bufferView":0,"componentType":5126,"count":)" +
           accessorCount +
           R"(,"type":"VEC3"}],)"
           R"("bufferViews":[{"buffer":0,"byteLength":36}],)"
           R"("buffers":[{"byteLength":36,"uri":")" +
           uri + R"("}]})";
}

} // namespace

// ---- crashes and runaway memory -------------------------------------------

TEST(Hostile, DeeplyNestedCalibrationFilesAreRefusedBeforeOpenCvParsesThem) {
    Sandbox s;
    const auto yaml = s.put("deep.yml", "%YAML:1.0\na: " + repeat("- ", 100000) + "1\n");
    const auto json = s.put("deep.json", "{\"a\": " + repeat("[", 100000) + "}");
    const auto xml =
        s.put("deep.xml", "<?xml version=\"1.0\"?>\n<opencv_storage>" + repeat("<a>", 100000));
    for (const auto& f : {yaml, json, xml}) {
        const std::string e = errorOf([&] { te::CameraModel::fromFile(f); });
        EXPECT_THAT(e, HasSubstr("tracker.calibrationfile: '" + f.string() + "': nested "));
        EXPECT_THAT(e, HasSubstr("levels deep; a calibration file nests at most 64"));
    }
}

TEST(Hostile, OversizedCalibrationFileIsRefused) {
    Sandbox s;
    const auto f = s.put("big.yml", "%YAML:1.0\n" + std::string(5u << 20, '#'));
    EXPECT_THAT(errorOf([&] { te::CameraModel::fromFile(f); }),
                HasSubstr("the limit is 4 MiB (raise it with limits.calibrationbytes)"));
}

// Found while fuzzing calibration files: OpenCV allocates a matrix as its
// rows and cols declare before counting its data (7.2 GB for this file).
TEST(Hostile, CalibrationMatricesDeclaringHugeSizesAreRefused) {
    Sandbox s;
    const auto yml =
        s.put("rows.yml", "%YAML:1.0\n---\ncamera_matrix: !!opencv-matrix\n"
                          "   rows: 30000\n   cols: 30000\n   dt: d\n   data: [ 1. ]\n");
    const auto json = s.put("sizes.json", R"({"camera_matrix": {"type_id": "opencv-nd-matrix", )"
                                          R"("sizes": [3000, 3000], "dt": "d", "data": [1]}})");
    // (int) of a string is INT_MAX to OpenCV (found by fuzz_camera).
    const auto text = s.put("text.yml", "%YAML:1.0\n---\ncamera_matrix: !!opencv-matrix\n"
                                        "   rows: 1\n   cols: \"5\"\n   dt: d\n   data: [ 1. ]\n");
    const auto dims = s.put("dims.json", R"({"camera_matrix": {"type_id": "opencv-nd-matrix", )"
                                         R"("sizes": [)" +
                                             repeat("1, ", 40) + R"(1], "dt": "d", "data": [1]}})");
    EXPECT_EQ(errorOf([&] { te::CameraModel::fromFile(yml); }),
              "tracker.calibrationfile: '" + yml.string() +
                  "': node 'camera_matrix' declares 30000x30000 values; a calibration matrix "
                  "holds at most 64");
    EXPECT_THAT(errorOf([&] { te::CameraModel::fromFile(json); }),
                HasSubstr("node 'camera_matrix' declares 3000x3000 values"));
    EXPECT_THAT(errorOf([&] { te::CameraModel::fromFile(text); }),
                HasSubstr("node 'camera_matrix' declares 1x2147483647 values"));
    EXPECT_THAT(errorOf([&] { te::CameraModel::fromFile(dims); }),
                HasSubstr("node 'camera_matrix' declares 41 dimensions; a calibration matrix has "
                          "at most 2"));
}

// Found by fuzz_camera: OpenCV opens this, then throws cv::Exception from a
// node lookup (the root is not a map), which escaped CameraModel::fromFile.
TEST(Hostile, CalibrationFilesOpenCvChokesOnAreErrors) {
    Sandbox s;
    const auto f = s.put("root.yml", "%YAML:1.0\n--%");
    EXPECT_THAT(errorOf([&] { te::CameraModel::fromFile(f); }),
                HasSubstr("tracker.calibrationfile: '" + f.string() +
                          "': malformed calibration file (OpenCV: "));
    // std::length_error from OpenCV's YAML parser (also found by fuzz_camera).
    const auto g = s.put("key.yml", "%YAML:1.0\n---\na: !!opencv-matrix\n   rows: 1\n   :oc sl5\n");
    EXPECT_THAT(errorOf([&] { te::CameraModel::fromFile(g); }),
                HasSubstr("tracker.calibrationfile: '" + g.string() +
                          "': malformed calibration file (OpenCV's parser failed: "));
    // Data that does not fill the declared size: OpenCV's own "Assertion
    // failed ... nelems == m.total()*m.channels()" was the message.
    const auto h = s.put("short.yml", "%YAML:1.0\ncamera_matrix: !!opencv-matrix\n   rows: 3\n"
                                      "   cols: 3\n   dt: d\n   data: [ 1., 0., 2. ]\n");
    EXPECT_EQ(errorOf([&] { te::CameraModel::fromFile(h); }),
              "tracker.calibrationfile: '" + h.string() +
                  "': node 'camera_matrix' is 3x3 (9 values) but its data holds 3");
}

// Found by fuzz_camera: OpenCV's XML parser read a null pointer after a NUL byte.
TEST(Hostile, CalibrationFilesWithNulBytesAreRefused) {
    Sandbox s;
    const char xml[] = "<?xml version=\"1.0\"?>\n<opencv_storage>\n<K type_id=\0\xb6pencv-matrx\"i>"
                       "<rows>3</rows></K>\n</opencv_storage>\n";
    const auto f = s.put("nul.xml", std::string(xml, sizeof xml - 1));
    EXPECT_EQ(errorOf([&] { te::CameraModel::fromFile(f); }),
              "tracker.calibrationfile: '" + f.string() +
                  "': holds a NUL byte (at byte 50); a calibration file is text (YAML, JSON or "
                  "XML)");
}

// Found by fuzz_camera: OpenCV's YAML parser never returned on this file.
TEST(Hostile, CalibrationYamlThatHangsOpenCvIsRefused) {
    Sandbox s;
    const auto f = s.put("hang.yml", "%YAML:1.0\n---x:0\n-, -\ni");
    EXPECT_EQ(errorOf([&] { te::CameraModel::fromFile(f); }),
              "tracker.calibrationfile: '" + f.string() +
                  "':2: content after '---' on the same line; put it on the next line");
    // "---" alone, or with a comment, is what OpenCV writes and reads.
    const auto ok = s.put("ok.yml", "%YAML:1.0\n--- # calibration\ncamera_matrix: !!opencv-matrix\n"
                                    "   rows: 3\n   cols: 3\n   dt: d\n"
                                    "   data: [ 500., 0., 320., 0., 500., 240., 0., 0., 1. ]\n");
    EXPECT_DOUBLE_EQ(te::CameraModel::fromFile(ok).intrinsics().fx(), 500.0);
}

// tinygltf converts `extras` recursively: 100000 nested arrays overflowed the stack.
TEST(Hostile, DeeplyNestedGltfJsonIsRefusedBeforeTinygltfParsesIt) {
    Sandbox s;
    const std::string deep = repeat("[", 100000) + repeat("]", 100000);
    const auto f =
        s.put("deep.gltf", R"({"asset":{"version":"2.0"},"nodes":[{"extras":)" + deep + "}]}");
    EXPECT_EQ(errorOf([&] { te::ModelData::loadGltf(f); }),
              "model '" + f.string() +
                  "': its JSON nests 100003 levels deep; ThirdEye reads glTF nested at most 128 "
                  "levels (is it a glTF file?)");
    // Brackets inside strings do not count; a .glb's binary chunk is not JSON.
    const auto ok =
        s.put("brackets.gltf", gltf("3", R"([{"mesh":0,"name":")" + repeat("[", 500) + R"(\""}])"));
    EXPECT_EQ(te::ModelData::loadGltf(ok).triangleCount(), 1u);
}

TEST(Hostile, GltfAccessorCountsThatWrapAreCaught) {
    Sandbox s;
    for (const std::string count : {"4611686018427387904", "4611686018427387903",
                                    "18446744073709551615", "1537228672809129302"}) {
        const auto f = s.put("wrap.gltf", gltf(count, R"([{"mesh":0}])"));
        const std::string e = errorOf([&] { te::ModelData::loadGltf(f); });
        EXPECT_THAT(e, HasSubstr("model '" + f.string() + "': ")) << count;
        EXPECT_THAT(e, Not(HasSubstr("(no error)"))) << count;
    }
    // The honest file still loads.
    EXPECT_EQ(
        te::ModelData::loadGltf(s.put("ok.gltf", gltf("3", R"([{"mesh":0}])"))).triangleCount(),
        1u);
}

TEST(Hostile, GltfInstanceBombNamesTheBound) {
    Sandbox s;
    // 60 levels, each node listing the next twice: 2^60 instances.
    std::string nodes = "[";
    for (int i = 0; i < 60; ++i)
        nodes += R"({"mesh":0,"children":[)" + std::to_string(i + 1) + "," + std::to_string(i + 1) +
                 "]},";
    nodes += R"({"mesh":0}])";
    const auto f = s.put("bomb.gltf", gltf("3", nodes));
    EXPECT_THAT(errorOf([&] { te::ModelData::loadGltf(f); }),
                HasSubstr("the scene expands to more than 100000 node instances"));
}

TEST(Hostile, ObjFaceOfManyCornersIsRefusedAtOnce) {
    Sandbox s;
    std::string obj;
    for (int i = 0; i < 300000; ++i)
        obj += "v " + std::to_string(i) + " 0 0\n";
    obj += "f";
    for (int i = 1; i <= 300000; ++i)
        obj += " " + std::to_string(i);
    obj += "\n";
    const auto f = s.put("huge-face.obj", obj);
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_EQ(errorOf([&] { te::ModelData::loadObj(f); }),
              "model '" + f.string() +
                  "':300001: a face with 300000 corners; ThirdEye reads faces of at most 255, "
                  "the most its OBJ parser (tinyobjloader) can record (triangulate it in a "
                  "modelling tool)");
    EXPECT_LT(seconds(t0), 5.0); // was 174 s; 0.2 s on an idle machine
}

// Faces within the bound are triangulated in linear time: 20 000 faces of
// 255 corners (5 million corners) spent 7.2 s in tinyobjloader's ear
// clipping (1.9 s now in all), and a 512 MiB file of them minutes. Timed
// against the same triangles given as triangles, so that a busy machine
// slows both: linear, the polygons take 0.4 times as long (a shorter file);
// with tinyobjloader's ear clipping they took 2.3 times as long.
TEST(Hostile, ObjFacesAreTriangulatedInLinearTime) {
    Sandbox s;
    const int n = 255, faces = 10000;
    std::string circle;
    for (int i = 0; i < n; ++i)
        circle += "v " + std::to_string(std::cos(2 * M_PI * i / n)) + " " +
                  std::to_string(std::sin(2 * M_PI * i / n)) + " 0\n";
    std::string face = "f", fan;
    for (int i = 1; i <= n; ++i)
        face += " " + std::to_string(i);
    face += "\n";
    for (int i = 2; i < n; ++i)
        fan += "f 1 " + std::to_string(i) + " " + std::to_string(i + 1) + "\n";
    std::string polygons = circle, triangles = circle;
    for (int k = 0; k < faces; ++k) {
        polygons += face;
        triangles += fan;
    }
    const auto p = s.put("polygons.obj", polygons);
    const auto t = s.put("triangles.obj", triangles);
    auto t0 = std::chrono::steady_clock::now();
    const std::size_t fromTriangles = te::ModelData::loadObj(t).triangleCount();
    const double triangleSeconds = seconds(t0);
    t0 = std::chrono::steady_clock::now();
    const std::size_t fromPolygons = te::ModelData::loadObj(p).triangleCount();
    const double polygonSeconds = seconds(t0);
    EXPECT_EQ(fromPolygons, static_cast<std::size_t>(faces) * (n - 2));
    EXPECT_EQ(fromTriangles, fromPolygons);
    EXPECT_LT(polygonSeconds, triangleSeconds);

    // A convex pentagon is a fan from its first corner; a quad is split along
    // its shorter diagonal (here 2-4, so the triangles are 1 2 4 and 2 3 4).
    const auto g = s.put("shapes.obj", "v 0 0 0\nv 4 0 0\nv 5 1 0\nv 0 1 0\nv 2 3 0\n"
                                       "f 1 2 3 5 4\nf 1 2 3 4\n");
    const te::ModelData shapes = te::ModelData::loadObj(g);
    ASSERT_EQ(shapes.parts.size(), 1u);
    const auto& mesh = shapes.parts[0].mesh;
    ASSERT_EQ(mesh.indices.size(), 15u);
    std::vector<glm::vec3> corners;
    for (auto i : mesh.indices)
        corners.push_back(mesh.positions[i]);
    EXPECT_EQ(corners[0], glm::vec3(0, 0, 0)); // fan: 1 2 3, 1 3 5, 1 5 4
    EXPECT_EQ(corners[4], glm::vec3(5, 1, 0));
    EXPECT_EQ(corners[5], glm::vec3(2, 3, 0));
    EXPECT_EQ(corners[6], glm::vec3(0, 0, 0));
    EXPECT_EQ(corners[8], glm::vec3(0, 1, 0));
    EXPECT_EQ(corners[9], glm::vec3(0, 0, 0)); // quad: 1 2 4, 2 3 4
    EXPECT_EQ(corners[11], glm::vec3(0, 1, 0));
    EXPECT_EQ(corners[12], glm::vec3(4, 0, 0));
}

TEST(Hostile, ObjNonFiniteVerticesAreErrors) {
    Sandbox s;
    const auto f = s.put("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 inf 0\nf 1 2 3\n");
    EXPECT_EQ(errorOf([&] { te::ModelData::loadObj(f); }),
              "model '" + f.string() + "': vertex 2 is not a finite number (NaN or infinity)");
}

TEST(Hostile, ImagesDeclaringTooManyPixelsAreRefusedBeforeDecoding) {
    // PNG signature + IHDR of 30000 x 30000, nothing after.
    std::string png = "\x89PNG\r\n\x1a\n";
    png += std::string("\x00\x00\x00\x0dIHDR", 8);
    png += std::string("\x00\x00\x75\x30\x00\x00\x75\x30\x08\x02\x00\x00\x00", 13);
    png += std::string(4, '\0');
    cv::Mat out;
    EXPECT_EQ(te::decodeImage({reinterpret_cast<const unsigned char*>(png.data()), png.size()},
                              cv::IMREAD_COLOR, out),
              "declares 30000x30000 pixels; the limit is 100000000 pixels (raise it with "
              "limits.imagepixels)");
    EXPECT_TRUE(out.empty());
}

// Found while fuzzing image decoding: OpenCV's decoders for these formats
// allocate what the header declares (up to 2^30 pixels) before reading any
// data, so each 100-byte file cost 2.7 GB. Formats whose header ThirdEye does
// not read are now refused before OpenCV sees them.
TEST(Hostile, ImagesInFormatsWithoutAHeaderCheckAreRefused) {
    const std::string pad(64, '\0');
    const std::string sun =
        std::string("\x59\xa6\x6a\x95\x00\x00\x75\x30\x00\x00\x75\x30\x00\x00\x00\x18"
                    "\x00\x00\x00\x00\x00\x00\x00\x01\x00\x00\x00\x00\x00\x00\x00\x00",
                    32) +
        pad;
    for (const std::string& bytes :
         {std::string(
              "P7\nWIDTH 30000\nHEIGHT 30000\nDEPTH 3\nMAXVAL 255\nTUPLTYPE RGB\nENDHDR\n") +
              pad,
          std::string("PF\n30000 30000\n-1.0\n") + pad,
          std::string("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 30000 +X 30000\n") + pad, sun}) {
        cv::Mat out;
        EXPECT_EQ(
            te::decodeImage({reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size()},
                            cv::IMREAD_COLOR, out),
            "it is not an image OpenCV can decode (corrupt, truncated or an unsupported "
            "format)")
            << bytes.substr(0, 2);
        EXPECT_TRUE(out.empty());
    }
}

// Found by fuzz_image: a file starting like a WebP that libwebp declines, with
// "DICM" at byte 128, went to OpenCV's DICOM decoder, which allocated 4 GB.
TEST(Hostile, ADicomSignatureIsRefusedWhateverTheFileStartsWith) {
    // A PNM header to ThirdEye; OpenCV's PNM decoder wants a space after "P6",
    // declines, and DICOM's (next in OpenCV's order) would take it.
    std::string polyglot = "P6#\n4 3\n255\n";
    polyglot.resize(128, '\0');
    polyglot += "DICM" + std::string(64, '\xff');
    const std::span<const unsigned char> bytes(
        reinterpret_cast<const unsigned char*>(polyglot.data()), polyglot.size());
    EXPECT_FALSE(te::readImageHeader(bytes).has_value());
    cv::Mat out;
    EXPECT_EQ(te::decodeImage(bytes, cv::IMREAD_COLOR, out),
              "it is not an image OpenCV can decode (corrupt, truncated or an unsupported format)");
    polyglot[129] = 'X'; // without the signature it is the PNM it says it is
    EXPECT_EQ(te::readImageHeader(bytes)->format, "PNM");
}

TEST(Hostile, ImageHeadersAreReadAsTheDecodersReadThem) {
    cv::Mat out;
    const auto decode = [&](const std::string& b) {
        return te::decodeImage({reinterpret_cast<const unsigned char*>(b.data()), b.size()},
                               cv::IMREAD_COLOR, out);
    };
    // A PNM width of 17 digits is 110000 for OpenCV; reading 12 digits made it 1 x 10000.
    EXPECT_EQ(decode("P6\n00000000000110000 9000\n255\n" + std::string(64, '\0')),
              "declares 110000x9000 pixels; the limit is 100000000 pixels (raise it with "
              "limits.imagepixels)");
    // A TIFF width stored as a LONG8 at an offset is not guessed from the offset.
    std::string tiff("II\x2a\x00\x08\x00\x00\x00", 8);
    tiff += std::string("\x01\x00", 2);                                          // 1 entry
    tiff += std::string("\x00\x01\x10\x00\x01\x00\x00\x00\x1a\x00\x00\x00", 12); // 256, LONG8
    tiff += std::string(4 + 8 + 16, '\0');
    EXPECT_EQ(decode(tiff),
              "it is not an image OpenCV can decode (corrupt, truncated or an unsupported format)");
    // An OS/2 bitmap (12-byte header, 16-bit sizes) of 2 x 2 pixels decodes.
    std::string bmp("BM\x3a\x00\x00\x00\x00\x00\x00\x00\x1a\x00\x00\x00", 14);
    bmp += std::string("\x0c\x00\x00\x00\x02\x00\x02\x00\x01\x00\x18\x00", 12);
    bmp += std::string(16, '\x7f');
    EXPECT_EQ(decode(bmp), "");
    EXPECT_EQ(out.size(), cv::Size(2, 2));
    bmp[18] = bmp[20] = '\x30'; // 30000 x 30000: refused from its header
    bmp[19] = bmp[21] = '\x75';
    EXPECT_THAT(decode(bmp), HasSubstr("declares 30000x30000 pixels"));
}

TEST(Hostile, TruncatedJpegIsAnError) {
    cv::Mat img(64, 64, CV_8UC3, cv::Scalar(10, 200, 30));
    std::vector<unsigned char> jpg;
    ASSERT_TRUE(cv::imencode(".jpg", img, jpg));
    cv::Mat out;
    EXPECT_EQ(te::decodeImage(jpg, cv::IMREAD_COLOR, out), "");
    jpg.resize(jpg.size() * 2 / 3);
    EXPECT_EQ(te::decodeImage(jpg, cv::IMREAD_COLOR, out),
              "the JPEG data is truncated (no end-of-image marker)");
}

// ---- the caps are configuration keys, named in their errors ----------------

TEST(Hostile, CapsComeFromTheLimitsKeysAndTheirErrorsNameThem) {
    Sandbox s;
    const auto obj = s.put("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    {
        CapsFor caps([](te::Limits& l) { l.modelVertices = 2; });
        EXPECT_EQ(errorOf([&] { te::ModelData::loadObj(obj); }),
                  "model '" + obj.string() +
                      "': more than 2 vertices (raise the limit with limits.modelvertices)");
    }
    EXPECT_EQ(te::ModelData::loadObj(obj).triangleCount(), 1u); // the default again
    const auto yml = s.put("cam.yml", "%YAML:1.0\n" + std::string(200, '#') + "\n");
    CapsFor caps([](te::Limits& l) { l.calibrationBytes = 100; });
    EXPECT_THAT(errorOf([&] { te::CameraModel::fromFile(yml); }),
                HasSubstr("the limit is 100 bytes (raise it with limits.calibrationbytes)"));
}

// ---- signals ----------------------------------------------------------------

// Every stage of loading a model polls the interrupt flag: a signal that came
// before or during the load ends it with te::Interrupted.
TEST(Hostile, ModelLoadersStopOnAnInterrupt) {
    Sandbox s;
    const auto obj = s.put("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const auto gl = s.put("tri.gltf", gltf("3", R"([{"mesh":0}])"));
    {
        te::InterruptScope scope;
        te::requestInterrupt(SIGTERM);
        for (const auto& f : {obj, gl}) {
            try {
                te::ModelData::load(f);
                ADD_FAILURE() << "no te::Interrupted for " << f;
            } catch (const te::Interrupted& e) {
                EXPECT_EQ(e.exitCode(), 143);
                EXPECT_EQ(std::string(e.what()),
                          "interrupted (SIGTERM) while loading model '" + f.string() + "'");
            }
        }
    }
    EXPECT_FALSE(te::interruptRequested()); // the scope ended: the flag with it
    te::InterruptScope fresh;
    EXPECT_EQ(te::ModelData::load(obj).triangleCount(), 1u);
}

// During the one long call into tinyobjloader: the text is handed to it in
// chunks and ends at the next one.
TEST(Hostile, ObjLoadingStopsPromptlyMidParse) {
    Sandbox s;
    std::string obj;
    obj.reserve(124u << 20); // 2 million triangles: seconds to load
    for (int i = 0; i < 2000000; ++i)
        obj += "v 0.123456 1.234567 2.345678\nvn 0 0 1\nf -1//-1 -1//-1 -1//-1\n";
    const auto f = s.put("big.obj", obj);
    std::string().swap(obj);
    te::InterruptScope scope;
    std::thread signaller([] {
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        te::requestInterrupt(SIGINT);
    });
    const auto t0 = std::chrono::steady_clock::now();
    std::string message = "(finished)";
    try {
        te::ModelData::loadObj(f);
    } catch (const te::Interrupted& e) {
        message = e.what();
    }
    const double took = seconds(t0);
    signaller.join();
    EXPECT_THAT(message, HasSubstr("interrupted (SIGINT) while "));
    EXPECT_THAT(message, HasSubstr("model '" + f.string() + "'"));
    EXPECT_LT(took, 3.0); // 0.5 s on an idle machine; the whole load takes 8 s
}

#ifdef THIRDEYE_CLI
TEST(Hostile, DevicesAndFifosAreNotReadAsConfigurations) {
    const Result r = cli("config check /dev/zero");
    EXPECT_EQ(r.code, 1);
    EXPECT_THAT(r.out, HasSubstr("cannot read configuration file '/dev/zero': is a character "
                                 "device, not a regular file"));
}

TEST(Hostile, ConfigurationSizeIsCappedWithItsKey) {
    Sandbox s;
    const auto f = s.put("big.plf", "# " + std::string(3000, 'x') + "\n");
    const Result r = cli("config check '" + f.string() + "'", "THIRDEYE_MAX_CONFIG_BYTES=1000");
    EXPECT_EQ(r.code, 1);
    EXPECT_THAT(r.out,
                HasSubstr("the limit is 1000 bytes (raise it with THIRDEYE_MAX_CONFIG_BYTES)"));
}

TEST(Hostile, AByteOrderMarkIsAccepted) {
    Sandbox s;
    const auto f = s.put("bom.plf", "\xEF\xBB\xBFwindowtitle = \"x\";\n");
    const Result r = cli("config check '" + f.string() + "'");
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_THAT(r.out, Not(HasSubstr("invalid parameter name")));
}

TEST(Hostile, ALoopingSourceCannotWriteAnEndlessOutput) {
    Sandbox s;
    const auto img = s.work / "a.png";
    cv::imwrite(img.string(), cv::Mat(48, 64, CV_8UC3, cv::Scalar(255, 255, 255)));
    const Result r = cli("track '" + img.string() + "' --set input.loop=true --output '" +
                         (s.work / "x.jsonl").string() + "'");
    EXPECT_EQ(r.code, 1);
    EXPECT_THAT(r.out, HasSubstr("has no end (input.loop is true); give --frames N"));
    EXPECT_EQ(s.names(), std::vector<std::string>{"a.png"});
}

TEST(Hostile, LengthsMustBePositiveNumbers) {
    Sandbox s;
    const std::string out = " -o '" + (s.work / "m.pdf").string() + "'";
    for (const std::string bad : {"--size 0", "--size nan", "--square -20"}) {
        const Result r = cli("markers " + bad + out);
        EXPECT_NE(r.code, 0) << bad;
        EXPECT_THAT(r.out, HasSubstr("must be a length in mm greater than 0")) << bad;
    }
    const Result c = cli("calibrate --square 0" + out + " '" + s.work.string() + "'");
    EXPECT_NE(c.code, 0);
    EXPECT_THAT(c.out, HasSubstr("must be a length in mm greater than 0, got '0'"));
    EXPECT_TRUE(s.names().empty());
}

TEST(Hostile, TrackStopsOnSigtermAndKeepsItsOutputWhole) {
    Sandbox s;
    const auto out = s.work / "x.jsonl";
    const std::string cmd = "'" + std::string(THIRDEYE_CLI) +
                            "' track --frames 100000 --set input.size.width=160 --set "
                            "input.size.height=120 --output '" +
                            out.string() +
                            "' >/dev/null 2>&1 & pid=$!; sleep 3; kill -TERM $pid; "
                            "wait $pid; echo rc=$?";
    std::FILE* p = ::popen(cmd.c_str(), "r");
    ASSERT_TRUE(p);
    char buf[64] = {};
    const std::size_t n = std::fread(buf, 1, sizeof buf - 1, p);
    ::pclose(p);
    EXPECT_EQ(std::string(buf, n), "rc=0\n");
    EXPECT_EQ(s.names(), std::vector<std::string>{"x.jsonl"}); // no partial left
    const std::string text = read(out);
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '\n'); // whole lines only
}

// `thirdeye run` on a model whose loading takes for ever (an instance bomb
// with the cap raised): SIGTERM ends it within a second, with the reason,
// exit code 143 and no output.
TEST(Hostile, RunStopsOnSigtermWhileLoadingAModel) {
    Sandbox s;
    std::string nodes = "[";
    for (int i = 0; i < 40; ++i)
        nodes += R"({"children":[)" + std::to_string(i + 1) + "," + std::to_string(i + 1) + "]},";
    nodes += R"({"mesh":0}])";
    const auto model = s.put("slow.gltf", gltf("3", nodes));
    const auto out = s.work / "x.mp4";
    const std::string cmd =
        "'" + std::string(THIRDEYE_CLI) +
        "' run --demo model --headless --frames 5 --set input.size.width=160 --set "
        "input.size.height=120 --set limits.modelinstances=100000000000000 --set model.file='" +
        model.string() + "' --output '" + out.string() + "' >'" + (s.root / "log").string() +
        "' 2>&1 & pid=$!; sleep 3; kill -TERM $pid; t0=$(date +%s%N); wait $pid; rc=$?; "
        "echo rc=$rc ms=$(( ($(date +%s%N) - t0) / 1000000 ))";
    const Result r = te::test::runCommand(cmd);
    const std::string log = read(s.root / "log");
    EXPECT_THAT(r.out, HasSubstr("rc=143 ")) << log;
    const auto ms = std::stol(r.out.substr(r.out.find("ms=") + 3));
    EXPECT_LT(ms, 3000) << log; // without polling it never ends
    EXPECT_THAT(log,
                HasSubstr("interrupted (SIGTERM) while loading model '" + model.string() + "'"));
    EXPECT_EQ(s.names(), std::vector<std::string>{"slow.gltf"}); // no video, no temporary
}

// A command without a handler (bench, calibrate, markers) ends at once by
// the signal's default action, and publishes nothing it had not finished.
TEST(Hostile, BenchStopsOnSigtermAtOnceWithoutAReport) {
    Sandbox s;
    const auto out = s.work / "bench";
    const Result r = te::test::runCommand(
        "'" + std::string(THIRDEYE_CLI) + "' bench --quick --out '" + out.string() +
        "' >/dev/null 2>&1 & pid=$!; sleep 2; kill -TERM $pid; t0=$(date +%s%N); wait $pid; "
        "rc=$?; echo rc=$rc ms=$(( ($(date +%s%N) - t0) / 1000000 ))");
    EXPECT_THAT(r.out, HasSubstr("rc=143 "));
    EXPECT_LT(std::stol(r.out.substr(r.out.find("ms=") + 3)), 2000);
    EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out));
}

TEST(Hostile, ALimitsKeyRaisesOrLowersACapFromTheCommandLine) {
    Sandbox s;
    const auto img = s.work / "a.png";
    cv::imwrite(img.string(), cv::Mat(48, 64, CV_8UC3, cv::Scalar(255, 255, 255)));
    const Result low =
        cli("track -q --frames 1 '" + img.string() + "' --set limits.imagepixels=100");
    EXPECT_EQ(low.code, 1);
    EXPECT_THAT(low.out, HasSubstr("declares 64x48 pixels; the limit is 100 pixels (raise it with "
                                   "limits.imagepixels)"));
    const Result ok =
        cli("track -q --frames 1 '" + img.string() + "' --set limits.imagepixels=3072");
    EXPECT_EQ(ok.code, 0) << ok.out;
    const Result bad = cli("config check --set limits.imagepixels=0");
    EXPECT_EQ(bad.code, 1);
    EXPECT_THAT(bad.out, HasSubstr("limits.imagepixels"));
}

// A full disk (here the file size limit, RLIMIT_FSIZE through `ulimit -f`,
// with SIGXFSZ ignored so that write() fails with EFBIG): every output of the
// commands keeps the old file and exits 1 with the system's reason.
TEST(Hostile, AFullDiskFailsEveryCommandsOutputAndKeepsTheOldFile) {
    Sandbox s;
    const std::string small = " --set input.size.width=320 --set input.size.height=240";
    const std::string run = "run --demo model --headless" + small;
    struct Case {
        std::string name, args;
        int blocks; // of 512 bytes
    };
    const std::vector<Case> cases = {
        {"x.mp4", run + " --frames 30", 100},
        {"x.avi", run + " --frames 30 --set output.codec=MJPG", 100},
        {"x.png", run + " --frames 2", 2},
        {"x.jsonl", "track -q --frames 300" + small, 4},
    };
    for (const auto& c : cases) {
        const auto out = s.put(c.name, "the old file");
        const Result r = te::test::runCommand(
            "trap '' XFSZ; ulimit -f " + std::to_string(c.blocks) + "; '" +
            std::string(THIRDEYE_CLI) + "' " + c.args + " --output '" + out.string() + "' 2>&1");
        EXPECT_EQ(r.code, 1) << c.name << ": " << r.out;
        EXPECT_THAT(r.out, HasSubstr("'" + out.string() + "'")) << c.name;
        EXPECT_THAT(r.out, HasSubstr(std::strerror(EFBIG))) << c.name;
        EXPECT_THAT(r.out, Not(HasSubstr("wrote"))) << c.name;
        EXPECT_EQ(read(out), "the old file") << c.name;
        EXPECT_EQ(s.names(), std::vector<std::string>{c.name}) << c.name; // no temporary left
        fs::remove(out);
    }
}

#endif

// ---- files outside their folder -------------------------------------------

TEST(Hostile, GltfBufferUrisOutsideTheFolderAreRefused) {
    Sandbox s;
    for (const std::string uri : {"/etc/passwd", "../canary.txt", "..%2Fcanary.txt",
                                  "%2E%2E/canary.txt", "sub/../../canary.txt"}) {
        const auto f = s.put("m.gltf", gltf("3", R"([{"mesh":0}])", uri));
        const std::string e = errorOf([&] { te::ModelData::loadGltf(f); });
        EXPECT_THAT(e, HasSubstr("is refused")) << uri;
        EXPECT_THAT(e, Not(HasSubstr(kCanary))) << uri;
        EXPECT_THAT(e, Not(HasSubstr("size"))) << uri; // nothing about the refused file
    }
    // A buffer inside the folder is fine.
    std::string bin(36, '\0');
    const float one = 1.0f;
    std::memcpy(&bin[12], &one, 4);
    std::memcpy(&bin[28], &one, 4);
    s.put("data/tri.bin", bin);
    EXPECT_EQ(
        te::ModelData::loadGltf(s.put("in.gltf", gltf("3", R"([{"mesh":0}])", "data/tri.bin")))
            .triangleCount(),
        1u);
}

TEST(Hostile, ObjMtllibAndTexturesOutsideTheFolderAreRefused) {
    Sandbox s;
    for (const std::string ref : {"/etc/passwd", "../canary.txt", "../../etc/shadow"}) {
        const auto f = s.put("m.obj", "mtllib " + ref + "\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        const std::string e = errorOf([&] { te::ModelData::loadObj(f); });
        EXPECT_THAT(e, HasSubstr("mtllib '" + ref + "' is refused")) << ref;
        EXPECT_THAT(e, Not(HasSubstr(kCanary)));
    }
    s.put("m.mtl", "newmtl a\nKd 1 0 0\nmap_Kd ../canary.txt\n");
    const auto f = s.put("t.obj", "mtllib m.mtl\nusemtl a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_THAT(errorOf([&] { te::ModelData::loadObj(f); }),
                HasSubstr("texture '../canary.txt' is refused"));
}

TEST(Hostile, ShaderIncludesOutsideTheFolderAreRefused) {
    Sandbox s;
    s.put("m.frag", "#include \"../canary.txt\"\n");
    const std::string e =
        errorOf([&] { te::expandShader("m.frag", "#include \"../canary.txt\"\n", s.work); });
    EXPECT_THAT(e, HasSubstr("'../canary.txt' is refused: '..' leads out of the folder"));
    EXPECT_THAT(e, Not(HasSubstr(kCanary)));
}

TEST(Hostile, AMissingShaderFolderIsAnErrorNotASilentFallback) {
    Sandbox s;
    EXPECT_EQ(errorOf([&] {
                  te::Shader::load("model.vert", "model.frag", {.directory = s.work / "nope"});
              }),
              "render.shaderdir '" + (s.work / "nope").string() + "': no such folder");
    s.put("file", "x");
    EXPECT_EQ(errorOf([&] {
                  te::Shader::load("model.vert", "model.frag", {.directory = s.work / "file"});
              }),
              "render.shaderdir '" + (s.work / "file").string() + "': is not a folder");
}

TEST(Hostile, ResolveInsideChecksAfterDecoding) {
    Sandbox s;
    EXPECT_EQ(te::resolveInside(s.work, "a/b.png"), s.work / "a/b.png");
    EXPECT_EQ(te::resolveInside(s.work, "a%20b.png", true), s.work / "a b.png");
    for (const std::string bad :
         {"..%2f..%2fetc%2fpasswd", "%2fetc%2fpasswd", "a%00b", "%zz", "..\\..\\x", ""})
        EXPECT_THAT(errorOf([&] { te::resolveInside(s.work, bad, true); }), HasSubstr("is refused"))
            << bad;
    fs::create_symlink(s.root / "canary.txt", s.work / "link.txt");
    EXPECT_THAT(errorOf([&] { te::resolveInside(s.work, "link.txt"); }),
                HasSubstr("a symbolic link leads out of the folder"));
}

// ---- outputs ----------------------------------------------------------------

TEST(Hostile, TemporariesAreUniqueAndStaleOnesAreCleaned) {
    Sandbox s;
    const auto target = s.work / "v.mp4";
    te::PendingFile a(target, "t"), b(target, "t");
    EXPECT_NE(a.temp(), b.temp());
    EXPECT_THAT(a.temp().filename().string(),
                testing::StartsWith("v.partial-" + std::to_string(::getpid()) + "-"));
    // A temporary of a process that is gone (a reaped child) is removed.
    const pid_t child = ::fork();
    if (child == 0)
        ::_exit(0);
    ::waitpid(child, nullptr, 0);
    s.put("v.partial-" + std::to_string(child) + "-abcdef.mp4", "stale");
    s.put("v.partial.mp4", "old-style stale");
    s.put("other.partial-1-abcdef.mp4", "not ours");
    EXPECT_EQ(te::removeStalePartials(target), 2u);
    a.write("A");
    b.write("B");
    a.commit();
    b.commit();
    EXPECT_EQ(read(target), "B");
    EXPECT_EQ(s.names(), (std::vector<std::string>{"other.partial-1-abcdef.mp4", "v.mp4"}));
}

TEST(Hostile, AFullDiskKeepsTheOldFileAndSaysWhy) {
    Sandbox s;
    const auto target = s.work / "out.plf";
    te::writeFileAtomically(target, "good");
    rlimit old{};
    ::getrlimit(RLIMIT_FSIZE, &old);
    auto previous = std::signal(SIGXFSZ, SIG_IGN);
    rlimit small = old;
    small.rlim_cur = 4096;
    ::setrlimit(RLIMIT_FSIZE, &small);
    const std::string e =
        errorOf([&] { te::writeFileAtomically(target, std::string(100000, 'x'), "ui.savefile"); });
    ::setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, previous);
    EXPECT_EQ(e, "ui.savefile: cannot write '" + target.string() + "': " + std::strerror(EFBIG));
    EXPECT_EQ(read(target), "good");
    EXPECT_EQ(s.names(), std::vector<std::string>{"out.plf"});
}

TEST(Hostile, SymlinksAreWrittenThroughAndDevicesInPlace) {
    Sandbox s;
    const auto real = s.put("real.txt", "old");
    fs::create_symlink(real, s.work / "link.txt");
    te::writeFileAtomically(s.work / "link.txt", "new");
    EXPECT_TRUE(fs::is_symlink(s.work / "link.txt"));
    EXPECT_EQ(read(real), "new");
    // A link to a file not made yet (relative, through a second link) too.
    fs::create_symlink("second.txt", s.work / "first.txt");
    fs::create_symlink("made.txt", s.work / "second.txt");
    te::writeFileAtomically(s.work / "first.txt", "made");
    EXPECT_TRUE(fs::is_symlink(s.work / "first.txt"));
    EXPECT_TRUE(fs::is_symlink(s.work / "second.txt"));
    EXPECT_EQ(read(s.work / "made.txt"), "made");
    te::writeFileAtomically("/dev/null", "discarded"); // not replaced by a regular file
    struct stat st {};
    ASSERT_EQ(::stat("/dev/null", &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode));
    EXPECT_THAT(errorOf([&] { te::writeFileAtomically(s.work, "x", "--output"); }),
                HasSubstr("it is a directory"));
}
