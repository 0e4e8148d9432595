// One test per syntax error: the message text, the location and the quoted line.
#include <gtest/gtest.h>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/core/Error.hpp>

namespace {

std::string firstLine(const std::string& s) {
    return s.substr(0, s.find('\n'));
}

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

TEST(SyntaxError, UnterminatedString) {
    EXPECT_EQ(errorOf("title = \"ThirdEye;\nnext = 1;\n"),
              "screen.plf:1:9: unterminated string: missing closing '\"' on this line (a string "
              "cannot span lines; write a line break as \\n)\n"
              "    1 | title = \"ThirdEye;\n"
              "      |         ^");
}

TEST(SyntaxError, UnterminatedGroup) {
    EXPECT_EQ(errorOf("screen = {\n    width = 1280;\n"),
              "screen.plf:1:10: unterminated group 'screen': this '{' has no matching '}' before "
              "the end of the file\n"
              "    1 | screen = {\n"
              "      |          ^");
    EXPECT_EQ(firstLine(errorOf("a = { b = { c = 1; }\n")),
              "screen.plf:1:5: unterminated group 'a': this '{' has no matching '}' before the end "
              "of the file");
}

TEST(SyntaxError, StrayClosingBrace) {
    EXPECT_EQ(errorOf("a = 1;\n}\n"), "screen.plf:2:1: unexpected '}': no group is open here\n"
                                      "    2 | }\n"
                                      "      | ^");
}

TEST(SyntaxError, DuplicateKeyInOneFileNamesBothLines) {
    EXPECT_EQ(errorOf("screen = {\n    width = 1280;\n    width = 1920;\n}\n"),
              "screen.plf:3:5: 'screen.width' is set twice in this file (first at line 2); remove "
              "one of them\n"
              "    3 |     width = 1920;\n"
              "      |     ^");
    // Dotted and nested spellings are the same key.
    EXPECT_EQ(firstLine(errorOf("screen = { width = 1; }\nscreen.width = 2;\n")),
              "screen.plf:2:1: 'screen.width' is set twice in this file (first at line 1); remove "
              "one of them");
}

TEST(SyntaxError, GroupMayBeReopened) {
    const auto pl = te::ParameterList::fromString("g = { a = 1; }\ng = { b = 2; }\ng.c = 3;");
    EXPECT_EQ(pl.keys(), (std::vector<std::string>{"g.a", "g.b", "g.c"}));
}

TEST(SyntaxError, GroupUsedAsValue) {
    EXPECT_EQ(errorOf("screen = { width = 1; }\nscreen = 5;\n"),
              "screen.plf:2:1: 'screen' is a group (opened at line 1) and cannot also be a value\n"
              "    2 | screen = 5;\n"
              "      | ^");
}

TEST(SyntaxError, ValueUsedAsGroup) {
    EXPECT_EQ(errorOf("screen = 5;\nscreen = { width = 1; }\n"),
              "screen.plf:2:1: 'screen' is a value (set at line 1) and cannot also be a group\n"
              "    2 | screen = { width = 1; }\n"
              "      | ^");
    EXPECT_EQ(firstLine(errorOf("screen = 5;\nscreen.width = 1;\n")),
              "screen.plf:2:1: 'screen' is a value (set at line 1) and cannot also be a group");
}

TEST(SyntaxError, MissingEquals) {
    EXPECT_EQ(errorOf("width 1280;\n"), "screen.plf:1:7: expected '=' after 'width'\n"
                                        "    1 | width 1280;\n"
                                        "      |       ^");
}

TEST(SyntaxError, MissingValue) {
    EXPECT_EQ(errorOf("width = ;\n"), "screen.plf:1:9: missing value after 'width ='\n"
                                      "    1 | width = ;\n"
                                      "      |         ^");
}

TEST(SyntaxError, MissingName) {
    EXPECT_EQ(errorOf("= 3;\n"), "screen.plf:1:1: expected a parameter name, found '='\n"
                                 "    1 | = 3;\n"
                                 "      | ^");
}

TEST(SyntaxError, InvalidName) {
    EXPECT_EQ(errorOf("2nd = 3;\n"),
              "screen.plf:1:1: invalid parameter name '2nd': a name is letters, digits, '_' and "
              "'-', starting with a letter or '_' (groups joined by '.')\n"
              "    1 | 2nd = 3;\n"
              "      | ^");
}

TEST(SyntaxError, TrailingComma) {
    EXPECT_EQ(errorOf("imagelist = a.jpg, ;\n"), "screen.plf:1:20: expected a value, found ';'\n"
                                                 "    1 | imagelist = a.jpg, ;\n"
                                                 "      |                    ^");
}

TEST(SyntaxError, UnclosedBracket) {
    EXPECT_EQ(errorOf("l = [1, 2;\n"),
              "screen.plf:1:10: expected ']' to close the list opened at line 1, column 5\n"
              "    1 | l = [1, 2;\n"
              "      |          ^");
}

TEST(SyntaxError, MixedQuotedAndBare) {
    EXPECT_EQ(errorOf("title = My \"App\";\n"),
              "screen.plf:1:11: expected ';' after value of 'title' (to mix quoted and bare text, "
              "quote the whole value)\n"
              "    1 | title = My \"App\";\n"
              "      |           ^");
}

TEST(SyntaxError, DelimiterInBareValue) {
    EXPECT_EQ(errorOf("url = a=b;\n"),
              "screen.plf:1:8: expected ';' after value of 'url' (found '='; quote a value that "
              "contains it)\n"
              "    1 | url = a=b;\n"
              "      |        ^");
}

TEST(SyntaxError, UnknownEscape) {
    EXPECT_EQ(errorOf("p = \"C:\\data\";\n"),
              "screen.plf:1:8: unknown escape '\\d' in a string (known: \\\" \\\\ \\n \\t \\r "
              "\\xHH)\n"
              "    1 | p = \"C:\\data\";\n"
              "      |        ^");
    EXPECT_EQ(firstLine(errorOf("p = \"\\x4\";\n")),
              "screen.plf:1:6: '\\x' must be followed by two hexadecimal digits");
}

TEST(SyntaxError, ControlCharacter) {
    EXPECT_EQ(errorOf("a = b\x01;\n"),
              "screen.plf:1:6: unexpected control character 0x01 (write it inside a quoted string "
              "as \\x01)\n"
              "    1 | a = b?;\n"
              "      |      ^");
}

TEST(SyntaxError, NumberOutOfRange) {
    EXPECT_EQ(firstLine(errorOf("n = 99999999999999999999;\n")),
              "screen.plf:1:5: integer 99999999999999999999 is out of range (integers are 64-bit: "
              "-9223372036854775808 to 9223372036854775807)");
    EXPECT_EQ(firstLine(errorOf("x = 1e999;\n")),
              "screen.plf:1:5: number 1e999 is out of the range of a double-precision float");
}

TEST(SyntaxError, TooDeep) {
    std::string text;
    for (int i = 0; i < 300; ++i)
        text += "a = {";
    EXPECT_EQ(firstLine(errorOf(text)), "screen.plf:1:1001: groups nested deeper than 200 levels");
    std::string list = "l = ";
    for (int i = 0; i < 300; ++i)
        list += "[";
    EXPECT_EQ(firstLine(errorOf(list)), "screen.plf:1:204: lists nested deeper than 200 levels");
}

TEST(SyntaxError, TabsAndUtf8KeepTheCaretAligned) {
    EXPECT_EQ(errorOf("\tname = ünï\n"), "screen.plf:1:14: expected ';' after value of 'name'\n"
                                         "    1 | \tname = ünï\n"
                                         "      | \t          ^");
}

TEST(SyntaxError, CommentsAndCrLfAreFine) {
    const auto pl = te::ParameterList::fromString("# top\r\na = 1; # one\r\nb = x y;\r");
    EXPECT_EQ(pl.get<int>("a"), 1);
    EXPECT_EQ(pl.get<std::string>("b"), "x y");
}

TEST(SyntaxError, EmptyInputIsAnEmptyTree) {
    EXPECT_TRUE(te::ParameterList::fromString("").keys().empty());
    EXPECT_TRUE(te::ParameterList::fromString("# only a comment").keys().empty());
    EXPECT_TRUE(te::ParameterList::fromString(";;").keys().empty());
}
