// EffectsScene: what the effects demos (shadow, light, refraction) are made
// of, as one part a demo holds — the virtual object on the markers
// (SceneObject), the world it stands in (SceneAnchor), the effect that
// draws it (shadow pass + invisible shadow catcher + lit objects, or
// refraction through the camera image), the light estimated from the image,
// and the live tuning panel in a window. It works on the te::App it is
// given (configuration, frame, markers, camera, stats) and adds the stages
// it times ("shadow" or "refraction", and "light").
//
//   class ShadowDemo : public te::App {
//       te::EffectsScene m_scene{*this};
//       void declareParameters(te::Schema& s) override {
//           te::EffectsScene::declareParameters(s, "torus", 0.05);
//       }
//       void initialize() override {
//           m_scene.initialize({.effect = te::EffectsScene::Effect::Shadow,
//                               .liveGroups = {"shadow", "light", "scene.spin"}});
//       }
//       void render(double elapsed) override {
//           m_scene.update();       // panel edits, light estimate, anchor
//           drawBackground();
//           m_scene.draw(elapsed);  // the objects with their effect
//           m_scene.drawPanel();
//       }
//   };
//
// Errors a user can cause (a model file that does not load, a pose that
// cannot be solved) are te::Error from initialize(), naming the key.
#pragma once

#include <glm/mat4x4.hpp>
#include <memory>
#include <optional>
#include <string>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/effects/LightEstimator.hpp>
#include <thirdeye/scene/SceneAnchor.hpp>
#include <thirdeye/scene/SceneObject.hpp>
#include <vector>

namespace te {

class App;

/// A demo's AR scene: its objects on the tracked markers, lit by the
/// estimated light, with a shadow or refraction effect (see the top of this file).
class EffectsScene {
public:
    /// The effect the objects are drawn with.
    enum class Effect { Shadow, Refraction };
    /// When the light is estimated from the frame: only with light.enabled
    /// (it lights the object), or always (a demo shows the estimate).
    enum class Estimate { WhenEnabled, Always };
    /// What initialize() builds.
    struct Setup {
        Effect effect = Effect::Shadow;            ///< shadow or refraction
        Estimate estimate = Estimate::WhenEnabled; ///< when to estimate the light
        /// Groups (or keys) the panel edits live; the tracker's are shown
        /// as taking effect at the next start.
        std::vector<std::string> liveGroups;
    };

    /// Works on `app` (a member of the demo, constructed with *this).
    explicit EffectsScene(App& app);
    ~EffectsScene();
    EffectsScene(const EffectsScene&) = delete;
    EffectsScene& operator=(const EffectsScene&) = delete;

    /// Declares the effects' keys (shadow, refraction, light) and scene.* /
    /// ui.*, with `shape` and `size` as the demo's object; call from
    /// App::declareParameters().
    static void declareParameters(Schema& schema, const std::string& shape, double size);

    /// Builds everything from the app's configuration; call from
    /// App::initialize() (the GL context exists then).
    void initialize(const Setup& setup);
    /// Before drawBackground(): applies the panel's edits, estimates the
    /// light from the frame, finds the anchor of this frame.
    void update();
    /// After drawBackground(): the objects on their placements with the
    /// effect; false (nothing drawn) when no anchor is in view.
    bool draw(double elapsed);
    /// The panel (in a window with ui.panel), over everything.
    void drawPanel();

    /// The light estimate of the last update().
    const LightEstimate& lightEstimate() const;
    /// World -> OpenGL camera of the last update(), when an anchor was in view.
    const std::optional<glm::mat4>& view() const;
    /// The direction towards the light used in the last draw (world).
    glm::vec3 lightDirection() const;
    const SceneObject& object() const; ///< the demo's object as built by initialize()
    /// The camera scaled to the frame (for projecting world points).
    const CameraModel& camera() const;

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

} // namespace te
