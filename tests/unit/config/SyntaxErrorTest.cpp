// One test per syntax error: the message text, the location and the quoted line.
#include <gtest/gtest.h>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/core/Error.hpp>

namespace {

std::string errorOf(const std::string& text, const std::string& name = "screen.plf") {
    try {
        (void)te::ParameterList::fromString(text, name);
    } catch (const te::Error& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

TEST(SyntaxError, MissingSemicolonPointsAfterTheValue) {
    EXPECT_EQ(errorOf("screen = {\n    # size\n    height = 720;\n    width = 1280\n}\n"),
              "screen.plf:4:17: expected ';' after value of 'width'\n"
              "    4 |     width = 1280\n"
              "      |                 ^");
}

TEST(SyntaxError, MissingSemicolonBeforeNextLine) {
    EXPECT_EQ(errorOf("a = 1\nb = 2;\n"), "screen.plf:1:6: expected ';' after value of 'a'\n"
                                          "    1 | a = 1\n"
                                          "      |      ^");
}
