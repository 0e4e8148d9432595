#include <algorithm>
#include <bench/BenchApp.hpp>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/render/GlState.hpp>

namespace te {

namespace {

// Cubes of 1 cm on a 1.25 cm grid: every count draws objects of the same
// size, and 1000 of them (32 x 32) still cover about 40 cm of the table.
constexpr float kCube = 0.01f, kSpacing = 0.0125f;

} // namespace

BenchApp::BenchApp(BenchCase benchCase, int objects) : m_case(benchCase), m_objects(objects) {}
BenchApp::~BenchApp() = default;

void BenchApp::initialize() {
    const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(m_objects))));
    const float half = 0.5f * static_cast<float>(columns - 1) * kSpacing;
    Bounds bounds;
    for (int i = 0; i < m_objects; ++i) {
        const glm::vec3 at(static_cast<float>(i % columns) * kSpacing - half,
                           static_cast<float>(i / columns) * kSpacing - half, 0.5f * kCube);
        m_instances.push_back(glm::rotate(glm::translate(glm::mat4(1.0f), at),
                                          0.3f * static_cast<float>(i), glm::vec3(0, 0, 1)));
        bounds.extend(at - glm::vec3(kCube));
        bounds.extend(at + glm::vec3(kCube));
    }
    m_cube = std::make_unique<Model>(
        ModelData::fromMesh(MeshData::cube(kCube), Material{.name = "bench",
                                                            .diffuse = {0.85f, 0.55f, 0.2f, 1.0f},
                                                            .specular = glm::vec3(0.3f),
                                                            .shininess = 32.0f}));
    const ShaderLoadOptions shaders{.directory = renderOptions().shaderDirectory, .defines = {}};
    m_shadows = std::make_unique<ShadowMap>(ShadowOptions{}, shaders);
    m_shadows->setLight(ShadowLight{}, bounds);
    m_lit = std::make_unique<LitPass>(shaders);
    // Until a marker is found: the grid 40 cm in front of the camera, tilted like a table.
    m_anchor = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0, -0.05f, -0.4f)),
                           glm::radians(-60.0f), glm::vec3(1, 0, 0));
    m_background = stats().stage("background");
    m_shadowPass = stats().stage("shadow pass");
    m_mainPass = stats().stage("main pass");
    m_tracking = stats().stage("tracking");
}

void BenchApp::render(double /*elapsed*/) {
    if (m_case == BenchCase::Tracking && m_uploaded) {
        // App read no new frame (paused): track the same one again.
        ScopedTimer t(stats(), m_tracking);
        tracker().track(frame());
    }
    if (m_case == BenchCase::Still && m_uploaded) {
        const double t0 = nowSeconds();
        background().draw(targetSize(), renderOptions().samples);
        gl::finish();
        stats().add(m_background, (nowSeconds() - t0) * 1e3);
    } else {
        const double t0 = nowSeconds();
        drawBackground(); // converts and uploads (timed by App), then draws
        gl::finish();     // the draw's GPU work
        stats().add(m_background, std::max(0.0, (nowSeconds() - t0) * 1e3 - lastUploadMs()));
        m_uploaded = true;
    }
    const auto& found = markers();
    if (!found.empty())
        m_anchor = found.front().modelMatrix;

    {
        ScopedTimer t(stats(), m_shadowPass);
        m_shadows->begin();
        m_shadows->drawCasterInstanced(*m_cube, m_instances);
        m_shadows->end();
        gl::finish();
    }
    {
        ScopedTimer t(stats(), m_mainPass);
        gl::setDepthTest(true);
        gl::setCull(gl::Cull::Back);
        m_lit->begin(projection(), m_anchor, m_shadows->towardLight(glm::vec3(0.0f)),
                     LightUniforms{}, m_shadows.get());
        m_lit->shader().set("uModel", glm::mat4(1.0f));
        m_cube->drawInstanced(m_lit->shader(), m_instances);
        gl::setCull(gl::Cull::None);
        gl::setDepthTest(false);
        gl::finish();
    }
}

void BenchApp::shutdown() {
    m_lit.reset();
    m_shadows.reset();
    m_cube.reset();
}

} // namespace te
