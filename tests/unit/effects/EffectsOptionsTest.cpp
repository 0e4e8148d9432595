#include <gtest/gtest.h>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/effects/EffectsOptions.hpp>

using namespace te;

namespace {

Schema effectsSchema() {
    Schema s;
    declareEffectsParameters(s);
    return s;
}

ParameterList withDefaults(const std::string& text) {
    const Schema s = effectsSchema();
    ParameterList pl = ParameterList::fromString(text, "fx.plf");
    s.validate(pl);
    s.applyDefaults(pl);
    return pl;
}

std::string errorOf(const std::string& text) {
    try {
        withDefaults(text);
    } catch (const Error& e) {
        return e.what();
    }
    return "(accepted)";
}

} // namespace

TEST(EffectsOptions, SchemaDefaultsAreTheStructDefaults) {
    const EffectsOptions o = effectsOptions(withDefaults(""));
    const EffectsOptions d;
    EXPECT_EQ(o.shadow.mapSize, d.shadow.mapSize);
    EXPECT_EQ(o.shadow.filter, d.shadow.filter);
    EXPECT_FLOAT_EQ(o.shadow.opacity, d.shadow.opacity);
    EXPECT_FLOAT_EQ(o.shadow.bias, d.shadow.bias);
    EXPECT_EQ(o.shadow.light.direction, d.shadow.light.direction);
    EXPECT_EQ(o.shadow.catcherSize, d.shadow.catcherSize);
    EXPECT_EQ(o.refraction.mode, d.refraction.mode);
    EXPECT_FLOAT_EQ(o.refraction.index, d.refraction.index);
    EXPECT_EQ(o.refraction.cubeSize, d.refraction.cubeSize);
    EXPECT_FLOAT_EQ(o.light.reference, d.light.reference);
    EXPECT_EQ(o.light.stride, d.light.stride);
    EXPECT_LT(o.shadow.opacity, 1.0f); // the real surface stays visible
}

TEST(EffectsOptions, DefaultsPrintAsWrittenNotAsFloatNoise) {
    const std::string text = effectsSchema().defaultsText();
    EXPECT_NE(text.find("0.67"), std::string::npos);
    EXPECT_EQ(text.find("0.6700000"), std::string::npos) << text;
}

TEST(EffectsOptions, ConfiguredValuesAreRead) {
    const EffectsOptions o = effectsOptions(withDefaults(
        "shadow = { mapsize = 1024; filter = pcf; opacity = 0.4; color = 0.1, 0.0, 0.2;\n"
        "  light = { type = spot; position = 0.1, 0.2, 0.5; angle = 30; } }\n"
        "refraction = { mode = cubemap; index = 1.0; }\n"
        "light = { smoothing = 0; stride = 2; }\n"));
    EXPECT_EQ(o.shadow.mapSize, 1024);
    EXPECT_EQ(o.shadow.filter, ShadowFilter::Pcf);
    EXPECT_FLOAT_EQ(o.shadow.opacity, 0.4f);
    EXPECT_EQ(o.shadow.color, glm::vec3(0.1f, 0.0f, 0.2f));
    EXPECT_EQ(o.shadow.light.type, LightType::Spot);
    EXPECT_EQ(o.shadow.light.position, glm::vec3(0.1f, 0.2f, 0.5f));
    EXPECT_FLOAT_EQ(o.shadow.light.angle, 30.0f);
    EXPECT_EQ(o.refraction.mode, RefractionMode::Cubemap);
    EXPECT_FLOAT_EQ(o.refraction.index, 1.0f);
    EXPECT_FLOAT_EQ(o.light.smoothing, 0.0f);
    EXPECT_EQ(o.light.stride, 2);
}

TEST(EffectsOptions, ShadowMapSizeMustBeAPowerOfTwo) {
    const std::string e = errorOf("shadow = { mapsize = 1000; }");
    EXPECT_NE(e.find("fx.plf:1"), std::string::npos) << e;
    EXPECT_NE(e.find("'shadow.mapsize'"), std::string::npos) << e;
    EXPECT_NE(e.find("power of two: 512, 1024, 2048 or 4096"), std::string::npos) << e;
    const std::string big = errorOf("shadow = { mapsize = 8192; }");
    EXPECT_NE(big.find("'shadow.mapsize'"), std::string::npos) << big;
    EXPECT_NE(big.find("between 512 and 4096"), std::string::npos) << big;
    for (int n : {512, 1024, 2048, 4096})
        EXPECT_EQ(errorOf("shadow = { mapsize = " + std::to_string(n) + "; }"), "(accepted)");
}

TEST(EffectsOptions, IndexRatioMustBePositive) {
    for (const char* bad : {"0", "0.0", "-0.5", "-2"}) {
        const std::string e = errorOf(std::string("refraction = { index = ") + bad + "; }");
        EXPECT_NE(e.find("'refraction.index'"), std::string::npos) << e;
        EXPECT_NE(e.find("greater than 0 and at most 4"), std::string::npos) << e;
    }
    EXPECT_EQ(errorOf("refraction = { index = 1.0; }"), "(accepted)");
    EXPECT_EQ(errorOf("refraction = { index = 0.01; }"), "(accepted)");
}

TEST(EffectsOptions, UnknownFilterNameListsTheAllowedOnes) {
    const std::string e = errorOf("shadow = { filter = gaussian; }");
    EXPECT_NE(e.find("'shadow.filter'"), std::string::npos) << e;
    EXPECT_NE(e.find("none, pcf, poisson"), std::string::npos) << e;
    const std::string m = errorOf("refraction = { mode = raytrace; }");
    EXPECT_NE(m.find("'refraction.mode'"), std::string::npos) << m;
    EXPECT_NE(m.find("screen, cubemap"), std::string::npos) << m;
}

TEST(EffectsOptions, OtherBadValuesNameTheirKey) {
    EXPECT_NE(errorOf("shadow = { opacity = 1.5; }").find("'shadow.opacity'"), std::string::npos);
    EXPECT_NE(errorOf("shadow = { light = { direction = 0, 0, 0; } }").find("zero vector"),
              std::string::npos);
    EXPECT_NE(errorOf("shadow = { color = 1, 0; }").find("needs 3 values"), std::string::npos);
    EXPECT_NE(errorOf("refraction = { cubemap = { size = 100; } }").find("power of two: 16"),
              std::string::npos);
    try {
        lightEstimationOptions(withDefaults("light = { minscale = 3; maxscale = 2; }"));
        ADD_FAILURE() << "minscale > maxscale accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("light.minscale"), std::string::npos) << e.what();
    }
    EXPECT_THROW(shadowFilterFromString("blur"), Error);
}

TEST(EffectsOptions, StoredOptionsReadBackEqual) {
    EffectsOptions o;
    o.shadow.mapSize = 4096;
    o.shadow.filter = ShadowFilter::None;
    o.shadow.poissonRadius = 0.0075f;
    o.shadow.light.type = LightType::Spot;
    o.shadow.light.target = {0.01f, -0.02f, 0.0f};
    o.shadow.catcherSize = {0.25f, 0.75f};
    o.refraction.index = 0.9f;
    o.refraction.tint = {0.9f, 1.0f, 0.8f};
    o.light.whiteBalance = false;
    o.light.faceSize = 8;
    ParameterList pl = withDefaults("");
    storeEffectsOptions(o, pl);
    // Through text, as the tuning panel's save does.
    const ParameterList back = withDefaults(pl.toPlf());
    const EffectsOptions r = effectsOptions(back);
    EXPECT_EQ(r.shadow.mapSize, 4096);
    EXPECT_EQ(r.shadow.filter, ShadowFilter::None);
    EXPECT_FLOAT_EQ(r.shadow.poissonRadius, 0.0075f);
    EXPECT_EQ(r.shadow.light.type, LightType::Spot);
    EXPECT_EQ(r.shadow.light.target, o.shadow.light.target);
    EXPECT_EQ(r.shadow.catcherSize, o.shadow.catcherSize);
    EXPECT_FLOAT_EQ(r.refraction.index, 0.9f);
    EXPECT_EQ(r.refraction.tint, o.refraction.tint);
    EXPECT_FALSE(r.light.whiteBalance);
    EXPECT_EQ(r.light.faceSize, 8);
    EXPECT_NE(pl.toPlf().find("0.9"), std::string::npos);
}
