// The `refraction` demo (thesis §6.1.2): a transparent, reflective object on
// the marker bends the camera image behind it — through the image itself
// with the refracted lookup clamped inside it (refraction.mode = screen), or
// through an environment cube made from the image (cubemap) — with a
// Fresnel mix of the reflected environment. Index 1.0 makes it vanish.
#include "Demos.hpp"

#include <thirdeye/scene/EffectsScene.hpp>

namespace te::demos {

namespace {

class RefractionDemo : public App {
protected:
    void declareParameters(Schema& s) override {
        EffectsScene::declareParameters(s, "sphere", 0.05);
    }

    void initialize() override {
        m_scene.initialize({.effect = EffectsScene::Effect::Refraction,
                            .liveGroups = {"refraction", "scene.spin"}});
    }

    void render(double elapsed) override {
        m_scene.update();
        drawBackground();
        m_scene.draw(elapsed); // refracts the image drawn behind it
        m_scene.drawPanel();
    }

private:
    EffectsScene m_scene{*this};
};

} // namespace

DemoInfo refractionDemo() {
    return {"refraction",
            "a glass object refracting and reflecting the camera image (screen space or an "
            "environment cube made from the frame)",
            [] { return std::unique_ptr<App>(new RefractionDemo); }};
}

} // namespace te::demos
