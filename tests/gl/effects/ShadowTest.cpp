#include "EffectsScene.hpp"
#include "Golden.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <opencv2/imgproc.hpp>
#include <thirdeye/effects/gl/LitPass.hpp>
#include <thirdeye/effects/gl/ShadowCatcher.hpp>
#include <thirdeye/effects/gl/ShadowMap.hpp>
#include <thirdeye/render/Model.hpp>

using namespace te;
using namespace te::test;

namespace {

// A 4 cm cube standing on the marker, on a 30 x 20 cm shadow catcher.
constexpr float kHalf = 0.02f;
const glm::vec3 kCubeLo(-kHalf, -kHalf, 0.0f), kCubeHi(kHalf, kHalf, 2 * kHalf);
const glm::vec2 kCatcher(0.30f, 0.20f);

class ShadowTest : public EffectsScene {
protected:
    void SetUp() override {
        EffectsScene::SetUp();
        if (HasFatalFailure())
            return;
        m_cube = Mesh(MeshData::cube(2 * kHalf));
        m_lit = std::make_unique<LitPass>();
        m_catcher = std::make_unique<ShadowCatcher>();
    }

    static glm::mat4 cubePlacement() {
        return glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, kHalf));
    }

    // Background, then (optionally) the catcher, then the lit cube.
    cv::Mat render(ShadowMap& shadows, bool catcher, bool cube = true) {
        beginFrame();
        shadows.begin();
        shadows.drawCaster(m_cube, cubePlacement());
        shadows.end();
        if (catcher)
            m_catcher->draw(shadows, m_projection, m_view, glm::mat4(1.0f), kCatcher,
                            shadows.options().color, shadows.options().opacity);
        if (cube) {
            m_lit->begin(m_projection, m_view, shadows.towardLight(glm::vec3(0)), LightUniforms{},
                         &shadows);
            m_lit->draw(m_cube, cubePlacement(), Material{});
        }
        return endFrame();
    }

    // Where the catcher should be in the cube's shadow, per pixel centre.
    cv::Mat expectedShadow(const ShadowLight& light) const {
        cv::Mat mask(kHeight, kWidth, CV_8U, cv::Scalar(0));
        for (int v = 0; v < kHeight; ++v)
            for (int u = 0; u < kWidth; ++u) {
                const auto p = hitPlane(pixelRay(u, v));
                if (!p || std::abs(p->x) > kCatcher.x / 2 || std::abs(p->y) > kCatcher.y / 2)
                    continue;
                bool shadow = false;
                if (light.type == LightType::Directional) {
                    shadow =
                        hitBox({*p, glm::normalize(light.direction)}, kCubeLo, kCubeHi).has_value();
                } else {
                    const glm::vec3 d = light.position - *p;
                    const float dist = glm::length(d);
                    const auto t = hitBox({*p, d / dist}, kCubeLo, kCubeHi);
                    const float cone =
                        glm::dot(-d / dist, glm::normalize(light.target - light.position));
                    shadow = t && *t < dist && cone > std::cos(glm::radians(light.angle));
                }
                mask.at<uchar>(v, u) = shadow ? 255 : 0;
            }
        return mask;
    }

    // 1 - rendered / background, averaged over channels, per pixel.
    static cv::Mat darkening(const cv::Mat& rendered, const cv::Mat& background) {
        cv::Mat r, b, d;
        rendered.convertTo(r, CV_32FC3);
        background.convertTo(b, CV_32FC3);
        cv::divide(r, b + cv::Scalar::all(1e-3), d);
        cv::Mat g;
        cv::transform(d, g, cv::Matx13f(1 / 3.f, 1 / 3.f, 1 / 3.f));
        return 1.0f - g;
    }

    Mesh m_cube;
    std::unique_ptr<LitPass> m_lit;
    std::unique_ptr<ShadowCatcher> m_catcher;
};

ShadowOptions hard() {
    ShadowOptions o;
    o.filter = ShadowFilter::None;
    o.opacity = 0.5f;
    o.color = {0, 0, 0};
    return o;
}

ShadowLight spot() {
    ShadowLight l;
    l.type = LightType::Spot;
    l.position = {-0.10f, 0.08f, 0.22f};
    l.target = {0.01f, -0.01f, 0.0f};
    l.angle = 35.0f;
    return l;
}

Bounds cubeBounds() {
    return Bounds{kCubeLo, kCubeHi};
}

} // namespace

TEST_F(ShadowTest, TheCatcherDarkensOnlyTheShadowAndLeavesEveryOtherPixel) {
    // Hard shadows: darkened exactly to the expected 50 % inside, untouched
    // outside (2 px of slack at the outline). Soft shadows (the default
    // Poisson filter, 4 mm = 3.4 px here): untouched beyond their penumbra.
    for (const bool soft : {false, true})
        for (const ShadowLight& light : {ShadowOptions{}.light, spot()}) {
            SCOPED_TRACE(std::string(soft ? "poisson " : "none ") + toString(light.type));
            ShadowOptions o = hard();
            if (soft)
                o.filter = ShadowOptions{}.filter;
            ShadowMap shadows(o);
            shadows.setLight(light, cubeBounds());
            const cv::Mat background = render(shadows, false, false);
            const cv::Mat withCube = render(shadows, false);
            const cv::Mat withShadow = render(shadows, true);
            const cv::Mat object = differs(withCube, background);
            const cv::Mat expected = expectedShadow(light);
            // Only the casters' footprint of the catcher is rasterised.
            glm::vec2 centre, clipped;
            ShadowCatcher::footprint(shadows, glm::mat4(1.0f), kCatcher, centre, clipped);
            EXPECT_GT(clipped.x * clipped.y, 0.0f);
            EXPECT_LT(clipped.x * clipped.y, 0.3f * kCatcher.x * kCatcher.y);
            cv::Mat inner, outer;
            cv::erode(expected, inner, cv::Mat(), {-1, -1}, 2);
            cv::dilate(expected, outer, cv::Mat(), {-1, -1}, soft ? 6 : 2);
            int unchanged = 0, darkened = 0, wrong = 0;
            for (int v = 0; v < kHeight; ++v)
                for (int u = 0; u < kWidth; ++u) {
                    if (object.at<uchar>(v, u))
                        continue;
                    const cv::Vec3b a = background.at<cv::Vec3b>(v, u);
                    const cv::Vec3b b = withShadow.at<cv::Vec3b>(v, u);
                    if (!outer.at<uchar>(v, u)) {
                        ++unchanged;
                        if (a != b && ++wrong < 5)
                            ADD_FAILURE()
                                << "pixel " << u << "," << v << " outside the shadow changed";
                    } else if (inner.at<uchar>(v, u) && !soft) {
                        ++darkened;
                        for (int c = 0; c < 3; ++c)
                            if (std::abs(b[c] - 0.5 * a[c]) > 2.0 && ++wrong < 5)
                                ADD_FAILURE() << "pixel " << u << "," << v << " in the shadow is "
                                              << int(b[c]) << " for background " << int(a[c]);
                    }
                }
            EXPECT_EQ(wrong, 0);
            if (!soft) {
                EXPECT_GT(darkened, 150); // the shadow is there and seen
            }
            EXPECT_GT(unchanged, 15000);
        }
}

TEST_F(ShadowTest, SoftShadowsHaveAWiderPenumbraThanHardOnes) {
    auto penumbra = [&](ShadowFilter filter) {
        ShadowOptions o = hard();
        o.filter = filter;
        o.poissonSamples = 32;
        o.poissonRadius = 0.008f;
        o.pcfRadius = 2;
        ShadowMap shadows(o);
        shadows.setLight(o.light, cubeBounds());
        const cv::Mat background = render(shadows, false, false);
        const cv::Mat object = differs(render(shadows, false), background);
        const cv::Mat d = darkening(render(shadows, true), background) / o.opacity;
        int partial = 0;
        for (int v = 0; v < kHeight; ++v)
            for (int u = 0; u < kWidth; ++u)
                if (!object.at<uchar>(v, u)) {
                    const float x = d.at<float>(v, u);
                    partial += (x > 0.15f && x < 0.85f) ? 1 : 0;
                }
        return partial;
    };
    const int none = penumbra(ShadowFilter::None);
    const int poisson = penumbra(ShadowFilter::Poisson);
    EXPECT_LT(none, 10);
    EXPECT_GT(poisson, 4 * std::max(none, 10)) << "none " << none;
}

TEST_F(ShadowTest, TheShadowTouchesItsObject) {
    // Catcher points 3 mm in front of the cube's base, on the shadow side,
    // are in full shadow with every filter at its defaults (no peter-panning).
    for (ShadowFilter f : {ShadowFilter::None, ShadowFilter::Pcf, ShadowFilter::Poisson}) {
        SCOPED_TRACE(toString(f));
        ShadowOptions o;
        o.filter = f;
        ShadowMap shadows(o);
        shadows.setLight(o.light, cubeBounds());
        const cv::Mat background = render(shadows, false, false);
        const cv::Mat d = darkening(render(shadows, true), background) / o.opacity;
        for (float x = -0.008f; x <= 0.012f; x += 0.004f) {
            const cv::Point2d p = project({x, -kHalf - 0.003f, 0.0f});
            EXPECT_GT(
                d.at<float>(static_cast<int>(std::lround(p.y)), static_cast<int>(std::lround(p.x))),
                0.85f)
                << x;
        }
    }
}

TEST_F(ShadowTest, NoAcneOnLitSurfacesAtTheDefaults) {
    // Lit from 25 degrees above the horizon: compare every pixel whose
    // surface faces the light (N.L > 0.25) with and without the shadow map.
    const glm::vec3 l = glm::normalize(glm::vec3(-0.7f, 0.55f, 0.47f));
    const Mesh sphere(MeshData::sphere(0.03f, 64, 32));
    const glm::vec3 centre(0, 0, 0.03f);
    for (ShadowFilter f : {ShadowFilter::None, ShadowFilter::Pcf, ShadowFilter::Poisson}) {
        SCOPED_TRACE(toString(f));
        ShadowOptions o;
        o.filter = f;
        o.light.direction = l;
        ShadowMap shadows(o);
        for (int shape = 0; shape < 2; ++shape) {
            const Mesh& mesh = shape == 0 ? sphere : m_cube;
            const glm::mat4 place =
                shape == 0 ? glm::translate(glm::mat4(1.0f), centre) : cubePlacement();
            shadows.setLight(o.light, worldBounds(mesh.bounds(), place));
            cv::Mat out[2];
            for (int withShadows = 0; withShadows < 2; ++withShadows) {
                beginFrame();
                shadows.begin();
                shadows.drawCaster(mesh, place);
                shadows.end();
                m_lit->begin(m_projection, m_view, l, LightUniforms{},
                             withShadows ? &shadows : nullptr);
                m_lit->draw(mesh, place, Material{});
                out[withShadows] = endFrame();
            }
            int checked = 0, acne = 0;
            for (int v = 0; v < kHeight; ++v)
                for (int u = 0; u < kWidth; ++u) {
                    const Ray r = pixelRay(u, v);
                    glm::vec3 n;
                    if (shape == 0) {
                        const glm::vec3 oc = r.origin - centre;
                        const float b = glm::dot(oc, r.direction);
                        const float disc = b * b - (glm::dot(oc, oc) - 0.03f * 0.03f);
                        if (disc <= 0)
                            continue;
                        n = glm::normalize(r.origin + (-b - std::sqrt(disc)) * r.direction -
                                           centre);
                    } else {
                        const auto t = hitBox(r, kCubeLo, kCubeHi);
                        if (!t)
                            continue;
                        const glm::vec3 p = r.origin + *t * r.direction;
                        const glm::vec3 q = (p - glm::vec3(0, 0, kHalf)) / kHalf;
                        const int axis = std::abs(q.x) > std::abs(q.y)
                                             ? (std::abs(q.x) > std::abs(q.z) ? 0 : 2)
                                             : (std::abs(q.y) > std::abs(q.z) ? 1 : 2);
                        if (std::abs(std::abs(q[axis]) - 1) > 1e-3f ||
                            std::max({std::abs(q.x), std::abs(q.y), std::abs(q.z)}) < 0.999f)
                            continue;
                        // Away from the cube's edges, where pixels mix faces.
                        int edge = 0;
                        for (int a = 0; a < 3; ++a)
                            edge += (a != axis && std::abs(q[a]) > 0.9f) ? 1 : 0;
                        if (edge)
                            continue;
                        n = glm::vec3(0);
                        n[axis] = q[axis] > 0 ? 1.0f : -1.0f;
                    }
                    if (glm::dot(n, l) < 0.25f)
                        continue;
                    ++checked;
                    const cv::Vec3b a = out[0].at<cv::Vec3b>(v, u), b = out[1].at<cv::Vec3b>(v, u);
                    if (std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]),
                                  std::abs(a[2] - b[2])}) > 2)
                        ++acne;
                }
            EXPECT_GT(checked, 300) << "shape " << shape;
            EXPECT_LE(acne, checked / 500)
                << "shape " << shape << ": " << acne << " of " << checked;
        }
    }
}

TEST_F(ShadowTest, ObjectsShadowEachOtherAndThemselves) {
    // A 2 cm cube floating above a 10 x 10 x 1 cm platform: its shadow on the
    // platform's top, as two objects and merged into one mesh.
    MeshData platformData = MeshData::cube(1.0f);
    platformData.transform(
        glm::scale(glm::translate(glm::mat4(1.0f), {0, 0, 0.005f}), {0.1f, 0.1f, 0.01f}));
    MeshData cubeData = MeshData::cube(0.02f);
    cubeData.transform(glm::translate(glm::mat4(1.0f), {0, 0, 0.04f}));
    MeshData merged = platformData;
    merged.append(cubeData);
    const Mesh platform(platformData), floating(cubeData), both(merged);
    ShadowOptions o = hard();
    o.light.direction = {-0.6f, 0.4f, 1.0f};
    const glm::vec3 l = glm::normalize(o.light.direction);
    // The cube's centre, projected along the light onto the platform's top.
    const glm::vec3 q = glm::vec3(0, 0, 0.04f) - l * (0.03f / l.z);
    const cv::Point2d px = project(q);
    const cv::Point2d lit = project({-0.03f, 0.03f, 0.01f}); // well away from the shadow
    for (int variant = 0; variant < 2; ++variant) {
        SCOPED_TRACE(variant ? "one mesh" : "two meshes");
        ShadowMap shadows(o);
        shadows.setLight(o.light, worldBounds(both.bounds(), glm::mat4(1.0f)));
        cv::Mat out[2];
        for (int withShadows = 0; withShadows < 2; ++withShadows) {
            beginFrame();
            shadows.begin();
            if (variant == 0) {
                shadows.drawCaster(platform, glm::mat4(1.0f));
                shadows.drawCaster(floating, glm::mat4(1.0f));
            } else {
                shadows.drawCaster(both, glm::mat4(1.0f));
            }
            shadows.end();
            m_lit->begin(m_projection, m_view, l, LightUniforms{},
                         withShadows ? &shadows : nullptr);
            if (variant == 0) {
                m_lit->draw(platform, glm::mat4(1.0f), Material{});
                m_lit->draw(floating, glm::mat4(1.0f), Material{});
            } else {
                m_lit->draw(both, glm::mat4(1.0f), Material{});
            }
            out[withShadows] = endFrame();
        }
        const auto at = [](const cv::Mat& m, cv::Point2d p) {
            const cv::Vec3b c = m.at<cv::Vec3b>(static_cast<int>(std::lround(p.y)),
                                                static_cast<int>(std::lround(p.x)));
            return c[0] + c[1] + c[2];
        };
        // In the shadow only the ambient part is left (0.35 of 0.35 + 0.75 cos).
        EXPECT_LT(at(out[1], px), 0.6 * at(out[0], px));
        EXPECT_EQ(at(out[1], lit), at(out[0], lit));
    }
}

TEST_F(ShadowTest, GoldenSoftShadowsOnTheCameraImage) {
    ShadowOptions o; // the defaults: poisson, opacity 0.6
    ShadowMap shadows(o);
    const Model cube(
        ModelData::fromMesh(MeshData::cube(0.03f), {.diffuse = {0.85f, 0.3f, 0.25f, 1}}));
    const Model ball(
        ModelData::fromMesh(MeshData::sphere(0.018f), {.diffuse = {0.3f, 0.75f, 0.35f, 1}}));
    const Model ring(
        ModelData::fromMesh(MeshData::torus(0.02f, 0.007f), {.diffuse = {0.3f, 0.4f, 0.9f, 1}}));
    const glm::mat4 mc = glm::translate(glm::mat4(1.0f), {-0.035f, 0.01f, 0.015f});
    const glm::mat4 mb = glm::translate(glm::mat4(1.0f), {0.0f, -0.01f, 0.045f}); // floating
    const glm::mat4 mr = glm::rotate(glm::translate(glm::mat4(1.0f), {0.04f, 0.0f, 0.027f}),
                                     glm::radians(80.0f), glm::vec3(1, 0, 0));
    Bounds all = worldBounds(cube.bounds(), mc);
    all.extend(worldBounds(ball.bounds(), mb));
    all.extend(worldBounds(ring.bounds(), mr));
    shadows.setLight(o.light, all);
    beginFrame();
    shadows.begin();
    shadows.drawCaster(cube, mc);
    shadows.drawCaster(ball, mb);
    shadows.drawCaster(ring, mr);
    shadows.end();
    ShadowCatcher(ShaderLoadOptions{}).draw(shadows, m_projection, m_view);
    m_lit->begin(m_projection, m_view, shadows.towardLight(all.center()), LightUniforms{},
                 &shadows);
    m_lit->draw(cube, mc);
    m_lit->draw(ball, mb);
    m_lit->draw(ring, mr);
    EXPECT_TRUE(matchesGolden(endFrame(), "effects/shadow"));
}
