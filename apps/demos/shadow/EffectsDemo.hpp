// What the effects' demos (shadow, refraction, light) share, by
// composition (each demo still derives from te::App alone):
//  - SceneObject: the virtual object — a model file or a procedural shape —
//    fitted onto the marker (scene.*);
//  - Anchor: the world the effects live in — the tracked board or marker,
//    or a pose given in the configuration (scene.pose.mode = fixed) or
//    computed from four image corners of a known rectangle (corners) for
//    photos whose markers cannot be decoded (gboriginal.png);
//  - PanelHost: the live tuning panel in windowed mode (ui.*).
// Header-only: the demo registry builds one source file per demo.
#pragma once

#include <algorithm>
#include <cmath>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <memory>
#include <opencv2/calib3d.hpp>
#include <optional>
#include <thirdeye/app/App.hpp>
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/effects/EffectsOptions.hpp>
#include <thirdeye/effects/LightEstimator.hpp>
#include <thirdeye/ui/ParameterPanel.hpp>
#include <thirdeye/markers/Board.hpp>
#include <thirdeye/render/GlState.hpp>
#include <thirdeye/render/Model.hpp>
#include <thirdeye/effects/gl/LitPass.hpp>
#include <thirdeye/effects/gl/ShadowCatcher.hpp>
#include <thirdeye/effects/gl/ShadowMap.hpp>
#include <thirdeye/ui/gl/TuningPanel.hpp>
#include <thirdeye/tracking/CameraModel.hpp>
#include <thirdeye/tracking/MarkerInfo.hpp>
#include <vector>

namespace te::demos::fx {

/// scene.* and ui.*: the object, where it stands, and the tuning panel.
struct SceneOptions {
    std::string file;            // OBJ or glTF; empty: the procedural `shape`
    std::string shape = "torus"; // cube, sphere, torus
    std::string up = "y";        // the file's up axis: y or z
    float size = 0.05f;          // largest extent, m
    float tilt = 0;              // deg about the marker's x axis
    float lift = 0;              // m above the marker
    std::vector<float> offset{0.0f, 0.0f};
    std::vector<float> color{0.85f, 0.55f, 0.2f};
    float spin = 20; // deg/s about the marker's normal
    bool companion = true;
    bool everyMarker = true;
    int anchor = -1;
    std::string poseMode = "tracked"; // tracked, fixed, corners
    std::vector<double> rvec{0.0, 0.0, 0.0}, tvec{0.0, 0.0, 0.5};
    std::vector<double> corners{}, poseSize{0.168, 0.238};
    bool panel = true;
    std::string saveFile = "thirdeye-tuned.plf";
};

inline void describe(Binder& b, SceneOptions& o) {
    auto s = b.group("scene", "The virtual object of the effects demos and where it stands");
    s.field("file", &o.file, "OBJ or glTF file (empty: the procedural scene.shape)");
    s.field("shape", &o.shape, "Procedural shape when scene.file is empty")
        .oneOf({"cube", "sphere", "torus"});
    s.field("up", &o.up, "The file's up axis, stood along the marker's z (shapes: z)")
        .oneOf({"y", "z"});
    s.field("size", &o.size, "Largest extent of the object").range(0.001, 100).unit("m");
    s.field("tilt", &o.tilt, "Rotation about the marker's x axis (a torus on its rim: 90)")
        .range(-180, 180)
        .unit("deg");
    s.field("lift", &o.lift, "Height of the object's base above the marker")
        .range(-10, 10)
        .unit("m");
    s.field("offset", &o.offset, "Where on the marker the object stands: x, y from its centre")
        .unit("m");
    s.field("color", &o.color,
            "Colour of shapes and of file parts without a material: r, g, b in 0..1")
        .range(0, 1);
    s.field("spin", &o.spin, "Rotation about the marker's normal").range(-3600, 3600).unit("deg/s");
    s.field("companion", &o.companion,
            "A small ball floating beside the object (objects shadowing each other)");
    s.field("everymarker", &o.everyMarker,
            "An object on every marker found (all in the anchor's world), not just the anchor");
    s.field("anchor", &o.anchor,
            "Marker whose coordinates are the effects' world (-1: the first found; a tracked "
            "board, tracker.board, takes precedence)")
        .atLeast(-1);
    s.field("pose.mode", &o.poseMode,
            "tracked: from the tracker; fixed: scene.pose.rvec/tvec; corners: solved from "
            "scene.pose.corners, the image of a scene.pose.size rectangle centred on the origin")
        .oneOf({"tracked", "fixed", "corners"});
    s.field("pose.rvec", &o.rvec, "fixed: rotation (Rodrigues) world -> OpenCV camera");
    s.field("pose.tvec", &o.tvec, "fixed: translation world -> OpenCV camera").unit("m");
    s.field("pose.corners", &o.corners,
            "corners: image positions x, y of the rectangle's top-left, top-right, "
            "bottom-right, bottom-left corners (8 values)")
        .unit("px");
    s.field("pose.size", &o.poseSize, "corners: width (x) and height (y) of that rectangle")
        .unit("m");
    auto ui = b.group("ui", "The live tuning panel (windowed mode)");
    ui.field("panel", &o.panel, "Show the tuning panel in a window (Tab hides it)");
    ui.field("savefile", &o.saveFile, "Where the panel's Save button writes");
}

inline void declareSceneParameters(Schema& s, const std::string& shape, double size) {
    SceneOptions o;
    o.shape = shape;
    o.size = static_cast<float>(size);
    declareEffectsParameters(s); // shadow.*, refraction.*, light.*: not in the framework schema
    Binder b = Binder::declaring(s);
    describe(b, o);
}

struct SceneObject {
    Model model;
    glm::mat4 fit{1.0f};   // model -> its spot, standing on z = 0
    glm::mat4 place{1.0f}; // its spot on the marker (scene.offset, scene.lift)
    Bounds bounds;         // after fit and place
    Model companion;
    glm::mat4 companionFit{1.0f};
    bool hasCompanion = false;
    float spin = 0, angle = 0;

    void load(const ParameterList& c) {
        const auto o = readOptions<SceneOptions>(c);
        const auto& colour = o.color;
        const Material base{.name = "scene.color",
                            .diffuse = {colour[0], colour[1], colour[2], 1.0f},
                            .specular = glm::vec3(0.3f),
                            .shininess = 48.0f};
        const std::string& file = o.file;
        ModelData data;
        bool zUp = true;
        if (file.empty()) {
            data = ModelData::fromMesh(MeshData::shape(o.shape), base);
        } else {
            try {
                data = ModelData::load(file);
            } catch (const Error& e) {
                throw Error(c.locationOf("scene.file").str() + ": scene.file: " + e.what());
            }
            data.materials.back() = base;
            zUp = o.up == "z";
        }
        glm::mat4 orient(1.0f);
        if (!zUp)
            orient = glm::rotate(glm::mat4(1), glm::half_pi<float>(), glm::vec3(1, 0, 0));
        orient = glm::rotate(glm::mat4(1), glm::radians(o.tilt), glm::vec3(1, 0, 0)) * orient;
        // Stand the oriented model on z = 0, centred, scaled to scene.size.
        const Bounds ob = worldBounds(data.bounds(), orient);
        const float extent = std::max({ob.size().x, ob.size().y, ob.size().z});
        const float scale = extent > 0 ? o.size / extent : 1.0f;
        const auto& offset = o.offset;
        const glm::vec2 at = offset.size() >= 2 ? glm::vec2(offset[0], offset[1]) : glm::vec2(0);
        place = glm::translate(glm::mat4(1), {at.x, at.y, o.lift});
        fit = glm::scale(glm::mat4(1), glm::vec3(scale)) *
              glm::translate(glm::mat4(1), -glm::vec3(ob.center().x, ob.center().y, ob.min.z)) *
              orient;
        model = Model(data);
        bounds = worldBounds(data.bounds(), place * fit);
        spin = glm::radians(o.spin);
        hasCompanion = o.companion;
        if (hasCompanion) {
            const float r = 0.18f * o.size;
            companion = Model(ModelData::fromMesh(
                MeshData::sphere(r), {.diffuse = {0.35f, 0.7f, 0.4f, 1.0f}, .shininess = 64.0f}));
            const glm::vec3 beside(bounds.max.x + 1.6f * r, bounds.center().y,
                                   0.75f * bounds.max.z + r);
            companionFit = glm::translate(glm::mat4(1), beside); // beside `bounds`, on the marker
        }
    }
    /// The spin about the marker's normal after `elapsed` more seconds.
    glm::mat4 turn(double elapsed) {
        angle += static_cast<float>(elapsed) * spin;
        return glm::rotate(glm::mat4(1), angle, glm::vec3(0, 0, 1));
    }
    /// The object's model -> world for a placement and the current turn.
    glm::mat4 transform(const glm::mat4& placement, const glm::mat4& turn) const {
        return placement * place * turn * fit;
    }
    /// World bounds of every placed copy (for the shadow map's frustum).
    Bounds placedBounds(const std::vector<glm::mat4>& placements, const glm::mat4& turn) const {
        Bounds all;
        for (const auto& p : placements) {
            all.extend(worldBounds(model.bounds(), transform(p, turn)));
            if (hasCompanion)
                all.extend(worldBounds(companion.bounds(), p * companionFit));
        }
        return all;
    }
};

/// The effects' world (world -> OpenGL camera) and where objects stand in it.
class Anchor {
public:
    void configure(const ParameterList& c, const CameraModel& camera, cv::Size frame) {
        const auto o = readOptions<SceneOptions>(c);
        m_anchorId = o.anchor;
        m_every = o.everyMarker;
        const std::string& mode = o.poseMode;
        m_board = boardDefinition(c, "tracker.board");
        if (mode == "tracked")
            return;
        cv::Vec3d rvec, tvec;
        if (mode == "fixed") {
            const auto& r = o.rvec;
            const auto& t = o.tvec;
            if (r.size() != 3 || t.size() != 3)
                throw Error("scene.pose.rvec and scene.pose.tvec: need 3 values each");
            rvec = {r[0], r[1], r[2]};
            tvec = {t[0], t[1], t[2]};
        } else {
            const auto& k = o.corners;
            const auto& sz = o.poseSize;
            if (k.size() != 8)
                throw Error("scene.pose.corners: needs 8 values (x, y of 4 corners), got " +
                            std::to_string(k.size()));
            if (sz.size() != 2 || sz[0] <= 0 || sz[1] <= 0)
                throw Error("scene.pose.size: needs 2 positive values (width, height in m)");
            const double w = sz[0] / 2, h = sz[1] / 2;
            const std::vector<cv::Point3d> object{{-w, h, 0}, {w, h, 0}, {w, -h, 0}, {-w, -h, 0}};
            std::vector<cv::Point2d> image;
            for (int i = 0; i < 4; ++i)
                image.emplace_back(k[2 * i], k[2 * i + 1]);
            const CameraModel cam = camera.scaledTo(frame);
            const cv::Mat K(cam.intrinsics().K);
            if (!cv::solvePnP(object, image, K, cam.intrinsics().distortion, rvec, tvec, false,
                              cv::SOLVEPNP_IPPE))
                throw Error("scene.pose.corners: no pose fits these corners");
        }
        cv::Matx33d R;
        cv::Rodrigues(rvec, R);
        glm::mat4 m(1.0f);
        for (int r = 0; r < 3; ++r) {
            for (int col = 0; col < 3; ++col)
                m[col][r] = static_cast<float>(R(r, col));
            m[3][r] = static_cast<float>(tvec[r]);
        }
        // OpenCV camera -> OpenGL camera: flip y and z.
        const glm::mat4 flip = glm::scale(glm::mat4(1), glm::vec3(1, -1, -1));
        m_fixed = flip * m;
    }

    /// This frame's world -> camera and the placements (world) of objects;
    /// false when there is no anchor in view.
    bool update(const std::vector<MarkerInfo>& markers, const BoardPose& board, glm::mat4& view,
                std::vector<glm::mat4>& placements) const {
        placements.clear(); // keeps capacity
        if (m_fixed) {
            view = *m_fixed;
            placements.push_back(glm::mat4(1.0f));
            return true;
        }
        if (board.found) {
            view = board.modelMatrix;
            placements.push_back(glm::mat4(1.0f));
            return true;
        }
        const MarkerInfo* anchor = nullptr;
        for (const auto& m : markers)
            if (!anchor && (m_anchorId < 0 || m.id == m_anchorId))
                anchor = &m;
        if (!anchor)
            return false;
        view = anchor->modelMatrix;
        const glm::mat4 toWorld = glm::inverse(view);
        for (const auto& m : markers)
            if (&m == anchor || m_every)
                placements.push_back(&m == anchor ? glm::mat4(1.0f) : toWorld * m.modelMatrix);
        return true;
    }
    /// The tracked board's extent (for shadow.catcher.fromboard), or none.
    std::optional<glm::vec2> boardExtent() const {
        if (m_board.type == BoardType::None)
            return std::nullopt;
        const cv::Size2d e = m_board.extent();
        return glm::vec2(static_cast<float>(e.width), static_cast<float>(e.height));
    }

private:
    int m_anchorId = -1;
    bool m_every = true;
    BoardDefinition m_board;
    std::optional<glm::mat4> m_fixed;
};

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
              const Anchor& anchor) {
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
class PanelHost {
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
    bool mouseMove(double x, double y) { return m_panel && m_panel->mouseMove(x, y); }
    bool mouseButton(MouseButton b, bool pressed) {
        return m_panel && m_panel->mouseButton(b, pressed);
    }
    bool scroll(double dx, double dy) { return m_panel && m_panel->scroll(dx, dy); }
    bool key(Key k, KeyAction a, int mods) { return m_panel && m_panel->key(k, a, mods); }

private:
    std::unique_ptr<ParameterPanel> m_model;
    std::unique_ptr<TuningPanel> m_panel;
    std::uint64_t m_seen = 0;
};

} // namespace te::demos::fx

/// The event handlers every effects demo forwards to its panel.
#define TE_EFFECTS_DEMO_PANEL_EVENTS(panel)                                                        \
    void onKey(Key k, KeyAction a, int mods) override {                                            \
        if (!panel.key(k, a, mods))                                                                \
            App::onKey(k, a, mods);                                                                \
    }                                                                                              \
    void onMouseButton(MouseButton b, bool pressed, double x, double y) override {                 \
        if (!panel.mouseButton(b, pressed))                                                        \
            App::onMouseButton(b, pressed, x, y);                                                  \
    }                                                                                              \
    void onMouseMove(double x, double y) override {                                                \
        if (!panel.mouseMove(x, y))                                                                \
            App::onMouseMove(x, y);                                                                \
    }                                                                                              \
    void onScroll(double dx, double dy) override {                                                 \
        if (!panel.scroll(dx, dy))                                                                 \
            App::onScroll(dx, dy);                                                                 \
    }
