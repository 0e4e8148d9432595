// The `shadow` demo (thesis §6.1.1): a virtual object on the marker casts a
// soft shadow onto the real table through an invisible shadow catcher, and
// onto itself and a companion ball; the light can follow the direction
// estimated from the image (shadow.light.followestimate), and its intensity
// the image's brightness (light.*). In a window, Tab shows the tuning panel.
#include "Demos.hpp"
#include "shadow/EffectsDemo.hpp"

namespace te::demos {

namespace {

class ShadowDemo : public App {
protected:
    void declareParameters(Schema& s) override { fx::declareSceneParameters(s, "torus", 0.05); }

    void initialize() override {
        m_options = effectsOptions(config());
        m_object.load(config());
        m_anchor.configure(config(), camera(), frame().size);
        m_scene = std::make_unique<fx::ShadowedScene>(
            m_options.shadow, ShaderLoadOptions{.directory = renderOptions().shaderDirectory});
        m_light.setOptions(m_options.light);
        const CameraModel cam = camera().scaledTo(frame().size);
        m_light.setCamera(cam.intrinsics().K, frame().size);
        m_shadowStage = stats().stage("shadow");
        m_lightStage = stats().stage("light");
        m_panel.create(schema(), config(), context().isWindow(), {"shadow", "light", "scene.spin"});
    }

    void render(double elapsed) override {
        if (const ParameterList* tuned = m_panel.changed()) {
            m_options = effectsOptions(*tuned);
            m_scene->setOptions(m_options.shadow);
            m_light.setOptions(m_options.light);
            m_object.spin = glm::radians(tuned->get<float>("scene.spin"));
        }
        if (m_options.light.enabled) {
            ScopedTimer t(stats(), m_lightStage);
            m_light.update(frame()); // the Y plane straight from YUV frames
        }
        drawBackground();
        const glm::mat4 turn = m_object.turn(elapsed);
        glm::mat4 view;
        if (m_anchor.update(markers(), boardPose(), view, m_placements)) {
            ScopedTimer t(stats(), m_shadowStage);
            m_scene->draw(m_object, m_placements, turn, projection(), view, m_options.light,
                          m_light.estimate(), m_anchor);
            if (options().finishStages)
                gl::finish(); // the GPU's part counts in this stage (app.finishstages)
        }
        m_panel.draw(targetSize(), context().framebufferSize(), stats(), fps());
    }

    TE_EFFECTS_DEMO_PANEL_EVENTS(m_panel)

private:
    EffectsOptions m_options;
    fx::SceneObject m_object;
    fx::Anchor m_anchor;
    fx::PanelHost m_panel;
    std::unique_ptr<fx::ShadowedScene> m_scene;
    LightEstimator m_light;
    std::vector<glm::mat4> m_placements;
    Stats::StageId m_shadowStage{}, m_lightStage{};
};

} // namespace

DemoInfo shadowDemo() {
    return {"shadow",
            "a virtual object casting soft shadows on the real table (shadow catcher), on itself "
            "and on a companion",
            [] { return std::unique_ptr<App>(new ShadowDemo); }};
}

} // namespace te::demos
