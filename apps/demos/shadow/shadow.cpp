// The `shadow` demo (thesis §6.1.1): a virtual object on the marker casts a
// soft shadow onto the real table through an invisible shadow catcher, and
// onto itself and a companion ball; the light can follow the direction
// estimated from the image (shadow.light.followestimate), and its intensity
// the image's brightness (light.*). In a window, Tab shows the tuning panel.
#include "Demos.hpp"

#include <thirdeye/scene/EffectsScene.hpp>

namespace te::demos {

namespace {

class ShadowDemo : public App {
protected:
    void declareParameters(Schema& s) override {
        EffectsScene::declareParameters(s, "torus", 0.05);
    }

    void initialize() override {
        m_scene.initialize({.effect = EffectsScene::Effect::Shadow,
                            .liveGroups = {"shadow", "light", "scene.spin"}});
    }

    void render(double elapsed) override {
        m_scene.update(); // panel edits, the light from the image, the anchor
        drawBackground();
        m_scene.draw(elapsed);
        m_scene.drawPanel();
    }

private:
    EffectsScene m_scene{*this};
};

} // namespace

DemoInfo shadowDemo() {
    return {"shadow",
            "a virtual object casting soft shadows on the real table (shadow catcher), on itself "
            "and on a companion",
            [] { return std::unique_ptr<App>(new ShadowDemo); }};
}

} // namespace te::demos
