// parse → toPlf → parse gives an equal tree, and toPlf is stable.
#include <gtest/gtest.h>
#include <thirdeye/config/ParameterList.hpp>

namespace {

void expectRoundTrip(const te::ParameterList& pl) {
    const std::string text = pl.toPlf();
    const auto again = te::ParameterList::fromString(text, "round-trip");
    EXPECT_EQ(again, pl) << text;
    EXPECT_EQ(again.toPlf(), text);
}

} // namespace

TEST(RoundTrip, TrickyFile) {
    const auto pl = te::ParameterList::fromString(R"(# comment line
title = ThirdEye Sample Application;   # trailing comment
quoted = "semi; colon, comma = equals {brace} [bracket] #hash";
spaces = "  leading and trailing  ";
inner = "two  spaces";
numberlike = "0042";
boollike = "false";
empty = "";
escapes = "tab\tnewline\nquote\"backslash\\ctrl\x01";
utf8 = ünïcødé straße;
path = C:/videos/a-b_c.mp4;
nums = -1, +2, 3.5, -0.0, 1e10, 1E-5;
nested = [a, [b, c]], [];
single = [only];
empty_list = [];
g = {
    h = { i = { j = deep; } };
    empty = {}
    x.y = dotted;
}
)");
    expectRoundTrip(pl);
    EXPECT_EQ(pl.get<std::string>("g.x.y"), "dotted");
    EXPECT_EQ(pl.get<std::string>("g.h.i.j"), "deep");
    EXPECT_TRUE(pl.isGroup("g.empty"));
}

TEST(RoundTrip, BuiltInCode) {
    te::ParameterList pl;
    pl.set("a.b.c", std::string("with\nnewline and \"quotes\""));
    pl.set("a.f", 0.1);
    pl.set("a.f2", 1e-300);
    pl.set("a.big", std::int64_t{9223372036854775807LL});
    pl.set("l", te::Value::List{1, "x y", 2.0, false});
    expectRoundTrip(pl);
}
