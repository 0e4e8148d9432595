// The configurations a user is handed must validate as written: every file
// in configs/ against the schema of the demo it names (what `thirdeye run`
// and `thirdeye config check` use), and every ```plf block the documents
// show (against the schema of the demo it names, the model demo's otherwise).
#include <Demos.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <regex>
#include <sstream>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/core/Error.hpp>

namespace fs = std::filesystem;

namespace {

const fs::path kRoot = THIRDEYE_SOURCE_DIR;

std::string readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The demo a configuration names, or the `demo` default.
std::string demoOf(const te::ParameterList& raw) {
    return raw.has("demo") && !raw.isGroup("demo") ? raw.get<std::string>("demo", "model")
                                                   : "model";
}

void expectValid(const te::ParameterList& raw, const std::string& where) {
    const std::string demo = demoOf(raw);
    try {
        const te::Schema schema = te::demos::schemaOf(demo);
        te::ParameterList filled = raw;
        schema.validate(filled);
        schema.applyDefaults(filled);
    } catch (const te::Error& e) {
        ADD_FAILURE() << where << " (demo '" << demo << "'): " << e.what();
    }
}

} // namespace

TEST(ShippedConfigs, EveryFileInConfigsValidatesForItsDemo) {
    int checked = 0;
    for (const auto& entry : fs::directory_iterator(kRoot / "configs")) {
        if (entry.path().extension() != ".plf")
            continue;
        te::ParameterList raw;
        raw.load(entry.path());
        ASSERT_TRUE(raw.has("demo")) << entry.path() << " names no demo";
        expectValid(raw, entry.path().string());
        ++checked;
    }
    EXPECT_GE(checked, 5); // simple, model, shadow, refraction, light at least
}

TEST(ShippedConfigs, EveryDemoHasAConfig) {
    for (const auto& d : te::demos::all())
        EXPECT_TRUE(fs::exists(kRoot / "configs" / (d.name + ".plf"))) << d.name;
}

TEST(ShippedConfigs, EveryPlfBlockInTheDocsValidates) {
    std::vector<fs::path> docs{kRoot / "README.md"};
    for (const auto& entry : fs::directory_iterator(kRoot / "docs"))
        if (entry.path().extension() == ".md")
            docs.push_back(entry.path());
    const std::regex block("```plf\\n([\\s\\S]*?)```");
    int checked = 0;
    for (const auto& doc : docs) {
        const std::string text = readAll(doc);
        for (std::sregex_iterator it(text.begin(), text.end(), block), end; it != end; ++it) {
            const auto line = 1 + std::count(text.begin(), text.begin() + it->position(), '\n');
            const std::string where = doc.filename().string() + ":" + std::to_string(line);
            try {
                expectValid(te::ParameterList::fromString((*it)[1].str(), where), where);
            } catch (const te::Error& e) {
                ADD_FAILURE() << where << ": " << e.what();
            }
            ++checked;
        }
    }
    EXPECT_GE(checked, 5) << "the docs' .plf examples are fenced as ```plf";
}

TEST(ShippedConfigs, ADemosKeysAreRejectedByAnotherDemo) {
    // The check can fail: scene.* belongs to the effects demos, not to simple.
    const auto raw =
        te::ParameterList::fromString("demo = simple;\nscene = { shape = torus; }\n", "mixed.plf");
    EXPECT_THROW(te::demos::schemaOf("simple").validate(raw), te::Error);
    EXPECT_NO_THROW(te::demos::schemaOf("shadow").validate(raw));
}

TEST(ShippedConfigs, DemoNamedInReadsFilesThenOverrides) {
    const fs::path dir = fs::temp_directory_path() / "te_shipped_configs";
    fs::create_directories(dir);
    std::ofstream(dir / "a.plf") << "demo = light;\n";
    EXPECT_EQ(te::demos::demoNamedIn({dir / "a.plf"}, {}), "light");
    EXPECT_EQ(te::demos::demoNamedIn({dir / "a.plf"}, {"demo=shadow"}), "shadow");
    EXPECT_EQ(te::demos::demoNamedIn({}, {}), "model");
}
