// The `refraction` demo (thesis §6.1.2): a transparent, reflective object on
// the marker bends the camera image behind it — through the image itself
// with the refracted lookup clamped inside it (refraction.mode = screen), or
// through an environment cube made from the image (cubemap) — with a
// Fresnel mix of the reflected environment. Index 1.0 makes it vanish.
#include "Demos.hpp"
#include "shadow/EffectsDemo.hpp"

#include <thirdeye/render/GlState.hpp>
#include <thirdeye/effects/gl/RefractionRenderer.hpp>

namespace te::demos {

namespace {

class RefractionDemo : public App {
protected:
    void declareParameters(Schema& s) override { fx::declareSceneParameters(s, "sphere", 0.05); }

    void initialize() override {
        m_options = refractionOptions(config());
        m_object.load(config());
        m_anchor.configure(config(), camera(), frame().size);
        m_glass = std::make_unique<RefractionRenderer>(
            m_options, ShaderLoadOptions{.directory = renderOptions().shaderDirectory});
        m_stage = stats().stage("refraction");
        m_panel.create(schema(), config(), context().isWindow(), {"refraction", "scene.spin"});
    }

    void render(double elapsed) override {
        if (const ParameterList* tuned = m_panel.changed()) {
            m_options = refractionOptions(*tuned);
            m_glass->setOptions(m_options);
            m_object.spin = glm::radians(tuned->get<float>("scene.spin"));
        }
        drawBackground();
        const glm::mat4 turn = m_object.turn(elapsed);
        glm::mat4 view;
        if (m_anchor.update(markers(), boardPose(), view, m_placements)) {
            ScopedTimer t(stats(), m_stage);
            // The cube (cubemap mode, reflections) is made from the BGR image.
            const bool cube = m_options.mode == RefractionMode::Cubemap || m_options.reflection;
            const CameraModel cam = camera().scaledTo(frame().size);
            m_glass->prepare(cube ? image() : m_empty, cam.intrinsics().K, targetSize(),
                             imageViewport());
            gl::setDepthTest(true);
            for (const auto& p : m_placements) {
                m_glass->draw(m_object.model, projection(), view, m_object.transform(p, turn));
                if (m_object.hasCompanion)
                    m_glass->draw(m_object.companion, projection(), view,
                                  p * m_object.companionFit);
            }
            gl::setDepthTest(false);
            if (options().finishStages)
                gl::finish(); // the GPU's part counts in this stage (app.finishstages)
        }
        m_panel.draw(targetSize(), context().framebufferSize(), stats(), fps());
    }

    TE_EFFECTS_DEMO_PANEL_EVENTS(m_panel)

private:
    RefractionOptions m_options;
    fx::SceneObject m_object;
    fx::Anchor m_anchor;
    fx::PanelHost m_panel;
    std::unique_ptr<RefractionRenderer> m_glass;
    std::vector<glm::mat4> m_placements;
    cv::Mat m_empty;
    Stats::StageId m_stage{};
};

} // namespace

DemoInfo refractionDemo() {
    return {"refraction",
            "a glass object refracting and reflecting the camera image (screen space or an "
            "environment cube made from the frame)",
            [] { return std::unique_ptr<App>(new RefractionDemo); }};
}

} // namespace te::demos
