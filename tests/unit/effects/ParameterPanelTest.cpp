#include <filesystem>
#include <gtest/gtest.h>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/effects/EffectsOptions.hpp>
#include <thirdeye/ui/ParameterPanel.hpp>
#include <unistd.h>

using namespace te;

namespace {

Schema panelSchema() {
    Schema s;
    s.add("demo", "shadow", "Demo");
    declareEffectsParameters(s);
    s.group("tracker", "Tracker");
    s.add("tracker.backend", "aruco", "Detector").oneOf({"aruco", "apriltag"});
    s.add("other.key", 3, "Not shown");
    return s;
}

ParameterList configured(const Schema& s, const std::string& text = "") {
    ParameterList pl = ParameterList::fromString(text, "app.plf");
    s.validate(pl);
    s.applyDefaults(pl);
    return pl;
}

std::filesystem::path tempFile(const std::string& name) {
    return std::filesystem::temp_directory_path() /
           ("te-panel-" + std::to_string(::getpid()) + "-" + name);
}

} // namespace

TEST(ParameterPanel, ShowsEveryParameterOfItsGroupsAndNothingElse) {
    const Schema s = panelSchema();
    ParameterPanel panel(s, configured(s), {"shadow", "refraction", "light"}, {"tracker"});
    std::size_t effects = 0;
    for (const auto& p : s.params())
        effects += (p.path.rfind("shadow.", 0) == 0 || p.path.rfind("refraction.", 0) == 0 ||
                    p.path.rfind("light.", 0) == 0)
                       ? 1
                       : 0;
    ASSERT_EQ(panel.entries().size(), effects + 1);
    EXPECT_EQ(panel.entries().back().spec->path, "tracker.backend");
    EXPECT_TRUE(panel.entries().back().restart);
    for (const auto& e : panel.entries())
        EXPECT_NE(e.spec->path, "other.key");
}

TEST(ParameterPanel, EditsAreCheckedWithTheSchemasMessages) {
    const Schema s = panelSchema();
    ParameterPanel panel(s, configured(s), {"shadow", "refraction"});
    auto bad = panel.set("shadow.mapsize", Value(1000));
    ASSERT_TRUE(bad);
    EXPECT_NE(bad->find("'shadow.mapsize'"), std::string::npos) << *bad;
    EXPECT_NE(bad->find("512, 1024, 2048 or 4096"), std::string::npos) << *bad;
    EXPECT_EQ(panel.value("shadow.mapsize"), Value(2048)); // unchanged
    EXPECT_EQ(panel.revision(), 0u);
    bad = panel.set("shadow.filter", Value("box"));
    ASSERT_TRUE(bad);
    EXPECT_NE(bad->find("none, pcf, poisson"), std::string::npos) << *bad;
    bad = panel.set("refraction.index", Value(0.0));
    ASSERT_TRUE(bad);
    EXPECT_NE(bad->find("'refraction.index'"), std::string::npos) << *bad;
    EXPECT_TRUE(panel.set("other.key", Value(4))); // not shown: refused
    EXPECT_FALSE(panel.set("shadow.mapsize", Value(1024)));
    EXPECT_EQ(panel.revision(), 1u);
    EXPECT_FALSE(panel.set("shadow.mapsize", Value(1024))); // same value: no change
    EXPECT_EQ(panel.revision(), 1u);
    EXPECT_EQ(shadowOptions(panel.values()).mapSize, 1024);
}

TEST(ParameterPanel, SavedValuesLoadBackThroughTheSchema) {
    const Schema s = panelSchema();
    ParameterPanel panel(s, configured(s, "demo = light;"), {"shadow", "refraction", "light"},
                         {"tracker"});
    ASSERT_FALSE(panel.set("shadow.filter", Value("pcf")));
    ASSERT_FALSE(panel.set("shadow.opacity", Value(0.35)));
    ASSERT_FALSE(panel.set("shadow.color", Value(Value::List{0.1, 0.2, 0.3})));
    ASSERT_FALSE(panel.set("refraction.mode", Value("cubemap")));
    ASSERT_FALSE(panel.set("light.whitebalance", Value(false)));
    ASSERT_FALSE(panel.set("tracker.backend", Value("apriltag")));
    EXPECT_TRUE(panel.restartPending());
    const auto file = tempFile("saved.plf");
    panel.save(file);
    const ParameterList back = loadConfiguration(s, {file}, {});
    std::filesystem::remove(file);
    EXPECT_EQ(back.get<std::string>("demo"), "light");
    const EffectsOptions o = effectsOptions(back);
    EXPECT_EQ(o.shadow.filter, ShadowFilter::Pcf);
    EXPECT_FLOAT_EQ(o.shadow.opacity, 0.35f);
    EXPECT_EQ(o.shadow.color, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(o.refraction.mode, RefractionMode::Cubemap);
    EXPECT_FALSE(o.light.whiteBalance);
    EXPECT_EQ(back.get<std::string>("tracker.backend"), "apriltag");
    // Everything shown is in the file, so it reproduces the panel exactly.
    for (const auto& e : panel.entries())
        EXPECT_EQ(back.value(e.spec->path), panel.value(e.spec->path)) << e.spec->path;
}

TEST(ParameterPanel, SavingToAnUnwritablePlaceNamesTheFile) {
    const Schema s = panelSchema();
    ParameterPanel panel(s, configured(s), {"shadow"});
    try {
        panel.save("/nonexistent-dir/x/tuned.plf");
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("tuned.plf"), std::string::npos) << e.what();
    }
}
