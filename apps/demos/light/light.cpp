// The `light` demo (thesis §6.2.2, and ARCore-style environment light): the
// light of the virtual object is estimated from each camera frame — its
// intensity from the mean luma (straight from the Y plane of YUV frames),
// its colour from a grey-world white balance, its ambient shape and
// dominant direction from second-order spherical harmonics of the frame —
// and the shadow turns with the estimated direction. The numbers and an
// arrow towards the estimated light are drawn on the image.
#include "Demos.hpp"

#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <thirdeye/app/Overlay.hpp>
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/scene/EffectsScene.hpp>

namespace te::demos {

namespace {

/// lightdemo.*: the read-out.
struct LightDemoOptions {
    bool readout = true;
};

void describe(Binder& b, LightDemoOptions& o) {
    auto l = b.group("lightdemo", "The light demo's read-out");
    l.field("readout", &o.readout, "Write the estimate and draw its direction on the image");
}

class LightDemo : public App {
protected:
    void declareParameters(Schema& s) override {
        EffectsScene::declareParameters(s, "sphere", 0.05);
        declareOptions<LightDemoOptions>(s);
    }

    void initialize() override {
        m_scene.initialize({.effect = EffectsScene::Effect::Shadow,
                            .estimate = EffectsScene::Estimate::Always, // the read-out shows it
                            .liveGroups = {"light", "shadow"}});
        m_readout = readOptions<LightDemoOptions>(config()).readout;
    }

    void render(double elapsed) override {
        m_scene.update();
        if (m_readout)
            drawReadout(m_scene.lightEstimate(), m_scene.view() ? &*m_scene.view() : nullptr);
        drawBackground();
        m_scene.draw(elapsed);
        m_scene.drawPanel();
    }

    void drawReadout(const LightEstimate& e, const glm::mat4* view) {
        Overlay o = overlay();
        const float scale = static_cast<float>(image().cols) / 1280.0f;
        LabelStyle style;
        style.scale = 0.6 * scale;
        style.thickness = std::max(1, static_cast<int>(std::lround(1.5 * scale)));
        char line[160];
        std::snprintf(line, sizeof line,
                      "luma %.3f  smoothed %.3f  scale %.2f  %.0f K  direction %+.2f %+.2f %+.2f "
                      "(%.0f %%)",
                      e.frameLuma, e.intensity, e.scale, e.colorTemperature, e.direction.x,
                      e.direction.y, e.direction.z, 100.0 * e.directionality);
        o.text(line, {10 * scale, 10 * scale}, style);
        if (!view)
            return;
        // An arrow from the anchor's origin towards the light used (world).
        auto toImage = [&](const glm::vec3& w) {
            const glm::vec4 c = *view * glm::vec4(w, 1.0f);
            return m_scene.camera().project({c.x, -c.y, -c.z});
        };
        const glm::vec3 d = m_scene.lightDirection();
        const float length = 1.5f * m_scene.object().bounds.size().z + 0.02f;
        const cv::Point2d a = toImage(glm::vec3(0)), b = toImage(d * length);
        o.line(cv::Point2f(a), cv::Point2f(b), {0, 220, 255}, std::max(2, style.thickness + 1));
        cv::circle(o.image(), cv::Point2f(b), static_cast<int>(6 * scale + 2), {0, 220, 255},
                   cv::FILLED);
    }

private:
    EffectsScene m_scene{*this};
    bool m_readout = true;
};

} // namespace

DemoInfo lightDemo() {
    return {"light",
            "light estimated from the image (intensity, colour temperature, SH ambient and "
            "direction) lighting a virtual object, its shadow following the estimate",
            [] { return std::unique_ptr<App>(new LightDemo); }};
}

} // namespace te::demos
