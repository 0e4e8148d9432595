// docs/configuration.md is generated from the schema; this fails when a
// component's parameters changed and the file was not regenerated.
#include <Demos.hpp>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <thirdeye/config/ParameterList.hpp>

namespace {

std::string firstDifference(const std::string& a, const std::string& b) {
    std::istringstream sa(a), sb(b);
    std::string la, lb;
    for (int line = 1;; ++line) {
        const bool ga = static_cast<bool>(std::getline(sa, la));
        const bool gb = static_cast<bool>(std::getline(sb, lb));
        if (!ga && !gb)
            return "(files differ only in the final line break)";
        if (!ga || !gb || la != lb)
            return "first difference at line " + std::to_string(line) +
                   ":\n  committed: " + (ga ? la : "(end of file)") +
                   "\n  generated: " + (gb ? lb : "(end of file)");
    }
}

} // namespace

TEST(ConfigurationDoc, IsUpToDate) {
    const std::string path = std::string(THIRDEYE_SOURCE_DIR) + "/docs/configuration.md";
    std::ifstream in(path, std::ios::binary);
    ASSERT_TRUE(in) << path << " is missing: run `make docs` and commit it";
    std::stringstream committed;
    committed << in.rdbuf();
    const std::string generated = te::demos::referenceMarkdown();
    EXPECT_TRUE(committed.str() == generated)
        << "docs/configuration.md is out of date with the declared parameters: run `make docs` "
           "and commit the result.\n"
        << firstDifference(committed.str(), generated);
}

TEST(FrameworkSchema, DefaultsTextIsValidPlfOfTheDefaults) {
    const te::Schema schema = te::demos::documentedSchema();
    const auto fromText = te::ParameterList::fromString(schema.defaultsText(), "defaults");
    schema.validate(fromText);
    te::ParameterList filled;
    schema.applyDefaults(filled);
    EXPECT_EQ(fromText, filled);
}
