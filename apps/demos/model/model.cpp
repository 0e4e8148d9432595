// The `model` demo: a lit 3D model standing on every marker found — an OBJ or
// glTF file (model.file, e.g. ../shared/data/models/bunny.obj) or a
// procedural shape (model.shape) — drawn with depth testing over the camera
// image. All markers and copies go into one instanced draw per model part.
#include "Demos.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <thirdeye/app/App.hpp>
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/render/GlState.hpp>
#include <thirdeye/render/Model.hpp>

namespace te::demos {

namespace {

/// model.*: what stands on the markers.
struct ModelOptions {
    std::string file;            // OBJ or glTF; empty: the procedural `shape`
    std::string shape = "torus"; // cube, sphere, torus, plane
    std::string up = "y";        // the file's up axis: y or z
    float size = 0.04f;          // largest extent, m (0: as in the file)
    std::vector<float> color{0.85f, 0.55f, 0.2f};
    float spin = 30;                             // deg/s about the marker's normal
    int copies = 1;                              // per marker, on a ring
    int marker = -1;                             // only on this id (-1: every marker)
    std::vector<float> light{-0.4f, 0.6f, 0.7f}; // towards the light, camera space
    float ambient = 0.3f;
};

void describe(Binder& b, ModelOptions& o) {
    auto m = b.group("model", "The model demo: what stands on the markers");
    m.field("file", &o.file, "OBJ or glTF file to show (empty: the procedural model.shape)");
    m.field("shape", &o.shape, "Procedural shape when model.file is empty")
        .oneOf({"cube", "sphere", "torus", "plane"});
    m.field("up", &o.up, "The file's up axis, stood along the marker's z (shapes: z)")
        .oneOf({"y", "z"});
    m.field("size", &o.size, "Largest extent of the model on the marker (0: as in the file)")
        .range(0, 100)
        .unit("m");
    m.field("color", &o.color,
            "Colour of shapes and of file parts without a material: r, g, b in 0..1")
        .range(0, 1);
    m.field("spin", &o.spin, "Rotation about the marker's normal").range(-3600, 3600).unit("deg/s");
    m.field("copies", &o.copies, "Copies per marker, on a ring (one instanced draw)")
        .range(1, 10000);
    m.field("marker", &o.marker, "Only on the marker with this id (-1: every marker)").atLeast(-1);
    m.field("light", &o.light,
            "Direction towards the light in camera space (x right, y up, z to the viewer)");
    m.field("ambient", &o.ambient, "Ambient light level").range(0, 1);
}

class ModelDemo : public App {
protected:
    void declareParameters(Schema& s) override { declareOptions<ModelOptions>(s); }

    void initialize() override {
        const auto& c = config();
        const auto o = readOptions<ModelOptions>(c);
        const std::string& file = o.file;
        const auto& colour = o.color;
        const Material base{.name = "model.color",
                            .diffuse = {colour[0], colour[1], colour[2], 1.0f},
                            .specular = glm::vec3(0.35f),
                            .shininess = 48.0f};
        ModelData data;
        bool zUp = true;
        if (file.empty()) {
            data = ModelData::fromMesh(MeshData::shape(o.shape), base);
        } else {
            try {
                data = ModelData::load(file);
            } catch (const Error& e) {
                throw Error(c.locationOf("model.file").str() + ": model.file: " + e.what());
            }
            // Parts without a material of their own (the last, default one) get model.color.
            data.materials.back() = base;
            zUp = o.up == "z";
        }
        const Bounds b = data.bounds();
        // Fit: base centre to the origin, up axis to the marker's z, scale to model.size.
        glm::mat4 orient(1.0f);
        glm::vec3 base0(b.center().x, b.center().y, b.min.z);
        if (!zUp) {
            orient = glm::rotate(glm::mat4(1), glm::half_pi<float>(), glm::vec3(1, 0, 0));
            base0 = {b.center().x, b.min.y, b.center().z};
        }
        const float size = o.size;
        const float extent = std::max({b.size().x, b.size().y, b.size().z});
        const float scale = size > 0 && extent > 0 ? size / extent : 1.0f;
        m_fit = glm::scale(glm::mat4(1), glm::vec3(scale)) * orient *
                glm::translate(glm::mat4(1), -base0);
        m_radius = o.copies > 1 ? 0.6f * std::max(size, extent * scale) : 0.0f;
        m_model = Model(data);
        m_shader = loadShader("model.vert", "model.frag");
        const auto& light = o.light;
        m_light = glm::normalize(glm::vec3(light[0], light[1], light[2]));
        m_spin = glm::radians(o.spin);
        m_only = o.marker;
        m_copies = o.copies;
        m_ambient = o.ambient;
        logInfo("model demo: " + (file.empty() ? o.shape : file) + ", " +
                std::to_string(data.triangleCount()) + " triangles");
    }

    void render(double elapsed) override {
        drawBackground();
        m_angle += static_cast<float>(elapsed) * m_spin;
        m_instances.clear(); // keeps its capacity: no allocation per frame
        for (const MarkerInfo& m : markers()) {
            if (m_only >= 0 && m.id != m_only)
                continue;
            for (int i = 0; i < m_copies; ++i) {
                const float a = m_angle + glm::two_pi<float>() * static_cast<float>(i) /
                                              static_cast<float>(m_copies);
                glm::mat4 place = glm::rotate(glm::mat4(1), a, glm::vec3(0, 0, 1));
                if (m_radius > 0)
                    place = glm::translate(place, glm::vec3(m_radius, 0, 0));
                m_instances.push_back(m.modelMatrix * place);
            }
        }
        if (m_instances.empty())
            return;
        m_shader.reloadIfChanged();
        gl::setDepthTest(true);
        m_shader.use();
        m_shader.set("uProjection", projection());
        m_shader.set("uView", glm::mat4(1.0f)); // the marker poses are in the instances
        m_shader.set("uModel", m_fit);
        m_shader.set("uLightDirection", m_light);
        m_shader.set("uLightColor", glm::vec3(0.85f));
        m_shader.set("uAmbient", glm::vec3(m_ambient));
        m_model.drawInstanced(m_shader, m_instances);
        gl::setDepthTest(false);
    }

private:
    Model m_model;
    Shader m_shader;
    glm::mat4 m_fit{1.0f};
    glm::vec3 m_light{0, 0, 1};
    float m_radius = 0, m_angle = 0, m_spin = 0, m_ambient = 0.3f;
    int m_only = -1, m_copies = 1;
    std::vector<glm::mat4> m_instances;
};

} // namespace

DemoInfo modelDemo() {
    return {"model", "a lit 3D model (OBJ/glTF file or procedural shape) standing on each marker",
            [] { return std::unique_ptr<App>(new ModelDemo); }};
}

} // namespace te::demos
