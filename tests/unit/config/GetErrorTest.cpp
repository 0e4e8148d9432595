// get<T> errors: wrong type (key, expected, found, where), missing keys,
// numbers that do not fit, unreadable and unwritable files.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <gtest/gtest.h>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/core/Error.hpp>

namespace {

std::string firstLine(const std::string& s) {
    return s.substr(0, s.find('\n'));
}

template <class T>
std::string getError(const std::string& text, const std::string& key) {
    const auto pl = te::ParameterList::fromString(text, "app.plf");
    try {
        (void)pl.get<T>(key);
    } catch (const te::Error& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

TEST(GetError, WrongTypeNamesKeyExpectedFoundAndWhere) {
    EXPECT_EQ(getError<int>("screen = {\n    width = wide;\n}\n", "screen.width"),
              "app.plf:2:5: wrong type for 'screen.width': expected int, found string wide\n"
              "    2 |     width = wide;\n"
              "      |     ^");
    EXPECT_EQ(getError<int>("f = 2.5;", "f"),
              "app.plf:1:1: wrong type for 'f': expected int, found float 2.5\n"
              "    1 | f = 2.5;\n"
              "      | ^");
    EXPECT_EQ(firstLine(getError<bool>("b = yes;", "b")),
              "app.plf:1:1: wrong type for 'b': expected bool, found string yes");
    EXPECT_EQ(firstLine(getError<std::string>("s = 2018;", "s")),
              "app.plf:1:1: wrong type for 's': expected string, found int 2018 (write \"2018\" in "
              "quotes for a string)");
    EXPECT_EQ(firstLine(getError<double>("l = 1, 2;", "l")),
              "app.plf:1:1: wrong type for 'l': expected float, found list 1, 2");
    EXPECT_EQ(firstLine(getError<std::vector<int>>("l = 1, x, 3;", "l")),
              "app.plf:1:1: wrong type for element 2 of 'l': expected int, found string x");
}

TEST(GetError, GroupIsNotAValue) {
    EXPECT_EQ(getError<int>("screen = { width = 1; }", "screen"),
              "app.plf:1:1: 'screen' is a group, not a value\n"
              "    1 | screen = { width = 1; }\n"
              "      | ^");
}

TEST(GetError, MissingKeySuggests) {
    EXPECT_EQ(getError<int>("screen = { width = 1; }", "screen.widht"),
              "no parameter 'screen.widht' in the configuration (did you mean 'screen.width'?)");
    EXPECT_EQ(getError<int>("a = 1;", "zzz"), "no parameter 'zzz' in the configuration");
}

TEST(GetError, NumbersThatDoNotFit) {
    EXPECT_EQ(firstLine(getError<int>("n = 5000000000;", "n")),
              "app.plf:1:1: value 5000000000 of 'n' does not fit in a 32-bit integer");
    EXPECT_EQ(firstLine(getError<float>("x = 1e300;", "x")),
              "app.plf:1:1: value 1e+300 of 'x' is too large for a single-precision float");
}

TEST(GetError, UnreadableFileNamesPathAndOsReason) {
    const auto missing = std::filesystem::path("no/such/config.plf");
    try {
        te::ParameterList pl(missing);
        FAIL();
    } catch (const te::Error& e) {
        EXPECT_EQ(std::string(e.what()), "cannot read configuration file 'no/such/config.plf': " +
                                             std::string(std::strerror(ENOENT)));
    }
}

TEST(GetError, UnwritableFileNamesPathAndOsReason) {
    const auto pl = te::ParameterList::fromString("a = 1;");
    try {
        pl.save("no/such/dir/out.plf");
        FAIL();
    } catch (const te::Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  "configuration file: cannot write 'no/such/dir/out.plf': " +
                      std::string(std::strerror(ENOENT)) +
                      "; check that the folder exists and is writable");
    }
}

TEST(GetError, ValueAndTypeOfMissingThrow) {
    const auto pl = te::ParameterList::fromString("a = 1;");
    EXPECT_THROW((void)pl.value("b"), te::Error);
    EXPECT_THROW((void)pl.typeOf("b"), te::Error);
    EXPECT_THROW((void)pl.locationOf("b"), te::Error);
}
