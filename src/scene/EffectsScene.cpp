#include <glm/trigonometric.hpp>
#include <thirdeye/app/App.hpp>
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/effects/EffectsOptions.hpp>
#include <thirdeye/effects/gl/LitPass.hpp>
#include <thirdeye/effects/gl/RefractionRenderer.hpp>
#include <thirdeye/effects/gl/ShadowCatcher.hpp>
#include <thirdeye/effects/gl/ShadowMap.hpp>
#include <thirdeye/render/GlState.hpp>
#include <thirdeye/scene/EffectsScene.hpp>
#include <thirdeye/scene/SceneOptions.hpp>
#include <thirdeye/ui/ParameterPanel.hpp>
#include <thirdeye/ui/gl/TuningPanel.hpp>

namespace te {

namespace {

/// Shadow pass, catcher and lit objects: what the shadow and light demos draw.
class ShadowedScene {
public:
    ShadowedScene(const ShadowOptions& options, const ShaderLoadOptions& shaders)
        : m_shadows(options, shaders), m_catcher(shaders), m_lit(shaders) {}

    void setOptions(const ShadowOptions& options) { m_shadows.setOptions(options); }
    const ShadowMap& shadows() const { return m_shadows; }
    /// The light's direction used in the last draw (world, towards the light).
    const glm::vec3& lightDirection() const { return m_direction; }

    void draw(const SceneObject& object, const std::vector<glm::mat4>& placements,
              const glm::mat4& turn, const glm::mat4& projection, const glm::mat4& view,
              const LightEstimationOptions& lightOptions, const LightEstimate& estimate,
              const SceneAnchor& anchor) {
        const ShadowOptions& so = m_shadows.options();
        ShadowLight light = so.light;
        if (so.followEstimate && light.type == LightType::Directional)
            light.direction = followEstimatedLight(light.direction, estimate, view);
        const Bounds casters = object.placedBounds(placements, turn);
        m_shadows.setLight(light, casters);
        m_direction = m_shadows.towardLight(casters.center());
        m_shadows.begin();
        for (const auto& p : placements) {
            m_shadows.drawCaster(object.model, object.transform(p, turn));
            if (object.hasCompanion)
                m_shadows.drawCaster(object.companion, p * object.companionFit);
        }
        m_shadows.end();

        gl::setDepthTest(true);
        if (so.catcherEnabled) {
            glm::vec2 size = so.catcherSize;
            if (so.catcherFromBoard)
                if (auto e = anchor.boardExtent())
                    size = *e + glm::vec2(2 * so.catcherMargin);
            m_catcher.draw(m_shadows, projection, view, ShadowCatcher::planeTransform(so), size,
                           so.color, so.opacity);
        }
        m_lit.begin(projection, view, m_direction, lightUniforms(lightOptions, estimate),
                    &m_shadows);
        for (const auto& p : placements) {
            m_lit.draw(object.model, object.transform(p, turn));
            if (object.hasCompanion)
                m_lit.draw(object.companion, p * object.companionFit);
        }
        gl::setDepthTest(false);
    }

private:
    ShadowMap m_shadows;
    ShadowCatcher m_catcher;
    LitPass m_lit;
    glm::vec3 m_direction{0, 0, 1};
};

/// The tuning panel, when a window shows it.
class PanelHost final : public InputHandler {
public:
    void create(const Schema& schema, const ParameterList& config, bool window,
                std::vector<std::string> live) {
        if (!window || !readOptions<SceneOptions>(config).panel)
            return;
        m_model = std::make_unique<ParameterPanel>(
            schema, config, std::move(live),
            std::vector<std::string>{"tracker.backend", "tracker.aruco", "tracker.filter",
                                     "tracker.video"});
        m_panel = std::make_unique<TuningPanel>(
            *m_model, TuningPanelOptions{.saveFile = readOptions<SceneOptions>(config).saveFile});
        m_seen = m_model->revision();
    }
    bool active() const { return m_panel != nullptr; }
    /// The panel's values when they changed since the last call.
    const ParameterList* changed() {
        if (!m_model || m_model->revision() == m_seen)
            return nullptr;
        m_seen = m_model->revision();
        return &m_model->values();
    }
    void draw(cv::Size target, cv::Size window, const Stats& stats, double fps) {
        if (!m_panel)
            return;
        const Viewport r = Background::fitRect(target, window, FitMode::Fit);
        m_panel->setWindowMapping(window, target, cv::Rect(r.x, r.y, r.width, r.height));
        m_panel->draw(target, stats, fps);
    }
    bool mouseMove(double x, double y) override { return m_panel && m_panel->mouseMove(x, y); }
    bool mouseButton(MouseButton b, bool pressed) override {
        return m_panel && m_panel->mouseButton(b, pressed);
    }
    bool scroll(double dx, double dy) override { return m_panel && m_panel->scroll(dx, dy); }
    bool key(Key k, KeyAction a, int mods) override { return m_panel && m_panel->key(k, a, mods); }

private:
    std::unique_ptr<ParameterPanel> m_model;
    std::unique_ptr<TuningPanel> m_panel;
    std::uint64_t m_seen = 0;
};

} // namespace

struct EffectsScene::Impl {
    explicit Impl(App& a) : app(a) {}
    App& app;
    Setup setup;
    EffectsOptions options;
    SceneObject object;
    SceneAnchor anchor;
    PanelHost panel;
    std::unique_ptr<ShadowedScene> shadowed;   // Effect::Shadow
    std::unique_ptr<RefractionRenderer> glass; // Effect::Refraction
    LightEstimator light;
    CameraModel camera;
    std::vector<glm::mat4> placements;
    std::optional<glm::mat4> view;
    glm::vec3 lightDirection{0, 0, 1};
    cv::Mat empty;
    Stats::StageId effectStage{}, lightStage{};
};

EffectsScene::EffectsScene(App& app) : d(std::make_unique<Impl>(app)) {}
EffectsScene::~EffectsScene() = default;

void EffectsScene::declareParameters(Schema& schema, const std::string& shape, double size) {
    declareSceneParameters(schema, shape, size);
}

void EffectsScene::initialize(const Setup& setup) {
    App& app = d->app;
    d->setup = setup;
    d->options = effectsOptions(app.config());
    d->object.load(app.config());
    d->anchor.configure(app.config(), app.camera(), app.frame().size);
    const ShaderLoadOptions shaders{.directory = app.renderOptions().shaderDirectory};
    if (setup.effect == Effect::Shadow) {
        d->shadowed = std::make_unique<ShadowedScene>(d->options.shadow, shaders);
        d->effectStage = app.stats().stage("shadow");
    } else {
        d->glass = std::make_unique<RefractionRenderer>(d->options.refraction, shaders);
        d->effectStage = app.stats().stage("refraction");
    }
    d->camera = app.camera().scaledTo(app.frame().size);
    d->light.setOptions(d->options.light);
    d->light.setCamera(d->camera.intrinsics().K, app.frame().size);
    if (setup.effect == Effect::Shadow || setup.estimate == Estimate::Always)
        d->lightStage = app.stats().stage("light");
    d->panel.create(app.schema(), app.config(), app.context().isWindow(), setup.liveGroups);
    app.addInputHandler(d->panel);
}

void EffectsScene::update() {
    App& app = d->app;
    if (const ParameterList* tuned = d->panel.changed()) {
        d->options = effectsOptions(*tuned);
        if (d->shadowed)
            d->shadowed->setOptions(d->options.shadow);
        if (d->glass)
            d->glass->setOptions(d->options.refraction);
        d->light.setOptions(d->options.light);
        d->object.spin = glm::radians(readOptions<SceneOptions>(*tuned).spin);
    }
    const bool lit = d->setup.effect == Effect::Shadow;
    if (d->setup.estimate == Estimate::Always || (lit && d->options.light.enabled)) {
        ScopedTimer t(app.stats(), d->lightStage);
        d->light.update(app.frame()); // the Y plane straight from YUV frames
    }
    glm::mat4 view;
    if (d->anchor.update(app.markers(), app.boardPose(), view, d->placements))
        d->view = view;
    else
        d->view.reset();
}

bool EffectsScene::draw(double elapsed) {
    App& app = d->app;
    const glm::mat4 turn = d->object.turn(elapsed);
    if (!d->view)
        return false;
    ScopedTimer t(app.stats(), d->effectStage);
    if (d->shadowed) {
        d->shadowed->draw(d->object, d->placements, turn, app.projection(), *d->view,
                          d->options.light, d->light.estimate(), d->anchor);
        d->lightDirection = d->shadowed->lightDirection();
    } else {
        // The cube (cubemap mode, reflections) is made from the BGR image.
        const RefractionOptions& r = d->options.refraction;
        const bool cube = r.mode == RefractionMode::Cubemap || r.reflection;
        const CameraModel cam = app.camera().scaledTo(app.frame().size);
        d->glass->prepare(cube ? app.image() : d->empty, cam.intrinsics().K, app.targetSize(),
                          app.imageViewport());
        gl::setDepthTest(true);
        for (const auto& p : d->placements) {
            d->glass->draw(d->object.model, app.projection(), *d->view,
                           d->object.transform(p, turn));
            if (d->object.hasCompanion)
                d->glass->draw(d->object.companion, app.projection(), *d->view,
                               p * d->object.companionFit);
        }
        gl::setDepthTest(false);
    }
    if (app.options().finishStages)
        gl::finish(); // the GPU's part counts in this stage (app.finishstages)
    return true;
}

void EffectsScene::drawPanel() {
    App& app = d->app;
    d->panel.draw(app.targetSize(), app.context().framebufferSize(), app.stats(), app.fps());
}

const LightEstimate& EffectsScene::lightEstimate() const {
    return d->light.estimate();
}
const std::optional<glm::mat4>& EffectsScene::view() const {
    return d->view;
}
glm::vec3 EffectsScene::lightDirection() const {
    return d->lightDirection;
}
const SceneObject& EffectsScene::object() const {
    return d->object;
}
const CameraModel& EffectsScene::camera() const {
    return d->camera;
}

} // namespace te
