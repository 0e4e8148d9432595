#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <thirdeye/config/Value.hpp>
#include <thirdeye/core/Error.hpp>

using te::Value;
using te::ValueType;

TEST(Value, BareWordsAreTypedByTheirWholeText) {
    EXPECT_EQ(Value::fromPlf("1920").type(), ValueType::Int);
    EXPECT_EQ(Value::fromPlf("-3").asInt(), -3);
    EXPECT_EQ(Value::fromPlf("+3").asInt(), 3);
    EXPECT_EQ(Value::fromPlf("2.0").type(), ValueType::Float);
    EXPECT_EQ(Value::fromPlf(".5").asFloat(), 0.5);
    EXPECT_EQ(Value::fromPlf("1e-3").asFloat(), 1e-3);
    EXPECT_EQ(Value::fromPlf("true").asBool(), true);
    EXPECT_EQ(Value::fromPlf("false").asBool(), false);
    // Anything else is a string, spaces inside kept as written.
    EXPECT_EQ(Value::fromPlf("True").asString(), "True");
    EXPECT_EQ(Value::fromPlf("1.2.3").asString(), "1.2.3");
    EXPECT_EQ(Value::fromPlf("1920 1080").asString(), "1920 1080");
    EXPECT_EQ(Value::fromPlf("  a   b  ").asString(), "a   b");
    EXPECT_EQ(Value::fromPlf("videos/video_01.mp4").asString(), "videos/video_01.mp4");
    EXPECT_EQ(Value::fromPlf("C:/data/x.png").asString(), "C:/data/x.png");
    EXPECT_EQ(Value::fromPlf("inf").asString(), "inf");
    // Quotes make a string of anything.
    EXPECT_EQ(Value::fromPlf("\"1920\"").asString(), "1920");
    EXPECT_EQ(Value::fromPlf("\"\"").asString(), "");
}

TEST(Value, QuotedEscapes) {
    EXPECT_EQ(Value::fromPlf(R"("a\"b\\c\nd\te\rf\x41\x7f")").asString(), "a\"b\\c\nd\te\rfA\x7f");
    EXPECT_EQ(Value::fromPlf("\"# not a comment; {}\"").asString(), "# not a comment; {}");
}

TEST(Value, Lists) {
    const Value v = Value::fromPlf("a.jpg, b.png");
    ASSERT_EQ(v.type(), ValueType::List);
    EXPECT_EQ(v.asList(), (Value::List{"a.jpg", "b.png"}));
    EXPECT_EQ(Value::fromPlf("1, 2.5, x, true").asList(), (Value::List{1, 2.5, "x", true}));
    EXPECT_EQ(Value::fromPlf("[]").asList(), Value::List{});
    EXPECT_EQ(Value::fromPlf("[7]").asList(), Value::List{7});
    EXPECT_EQ(Value::fromPlf("[1, 2], [3]").asList(),
              (Value::List{Value::List{1, 2}, Value::List{3}}));
    EXPECT_EQ(Value::fromPlf("a,\n b").asList(),
              (Value::List{"a", "b"})); // lines may break after ','
}

TEST(Value, ToPlfReadsBackEqual) {
    const std::vector<Value> values = {0,
                                       -7,
                                       std::int64_t{-9223372036854775807LL - 1},
                                       1.0,
                                       -0.5,
                                       1e300,
                                       5e-324,
                                       0.1,
                                       true,
                                       false,
                                       "plain",
                                       "two words",
                                       "",
                                       " edge ",
                                       "a  b",
                                       "1920",
                                       "true",
                                       "x;y",
                                       "q\"uote",
                                       "back\\slash",
                                       "tab\there",
                                       "new\nline",
                                       std::string("nul\0byte", 8),
                                       "\x01\x7f",
                                       "hash # sign",
                                       "ünïcødé",
                                       Value::List{},
                                       Value::List{1},
                                       Value::List{"a", "b c"},
                                       Value::List{Value::List{}, 2},
                                       Value::List{Value::List{Value::List{"deep"}}}};
    for (const auto& v : values) {
        const std::string text = v.toPlf();
        EXPECT_EQ(Value::fromPlf(text), v) << text;
    }
    EXPECT_EQ(Value(1.0).toPlf(), "1.0");
    EXPECT_EQ(Value(0.1).toPlf(), "0.1");
    EXPECT_EQ(Value("two words").toPlf(), "two words");
    EXPECT_EQ(Value("1920").toPlf(), "\"1920\"");
    EXPECT_EQ(Value(Value::List{"a", "b"}).toPlf(), "a, b");
    EXPECT_EQ(Value(Value::List{"a"}).toPlf(), "[a]");
}

// Paths from the command line become overrides: whatever their text, they
// must read back as that string, never as a number, list or group.
TEST(Value, PlfQuoteReadsBackAsTheSameString) {
    for (const std::string s : {"1.5", "true", "a,b.png", "x y.mp4", "{c}", "q\"uote\\d.png",
                                "line\nbreak", "", "tab\there", "# not a comment"}) {
        const std::string text = te::plfQuote(s);
        EXPECT_EQ(text.front(), '"') << text;
        const te::Value v = te::Value::fromPlf(text);
        ASSERT_EQ(v.type(), te::ValueType::String) << text;
        EXPECT_EQ(v.asString(), s) << text;
    }
}

TEST(Value, TypeNames) {
    EXPECT_STREQ(te::toString(ValueType::Int), "int");
    EXPECT_STREQ(te::toString(ValueType::Float), "float");
    EXPECT_STREQ(te::toString(ValueType::Bool), "bool");
    EXPECT_STREQ(te::toString(ValueType::String), "string");
    EXPECT_STREQ(te::toString(ValueType::List), "list");
    EXPECT_STREQ(te::toString(ValueType::Group), "group");
    EXPECT_EQ((te::SourceLocation{"a.plf", 3, 7}.str()), "a.plf:3:7");
    EXPECT_EQ((te::SourceLocation{"--set x=1", 0, 0}.str()), "--set x=1");
}

TEST(Value, FromPlfErrorsNameTheOrigin) {
    try {
        Value::fromPlf("\"abc", "size");
        FAIL();
    } catch (const te::Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  "size: unterminated string: missing closing '\"' on this line (a string cannot "
                  "span lines; write a line break as \\n)\n    \"abc\n    ^");
    }
    EXPECT_THROW(Value::fromPlf(""), te::Error);
    EXPECT_THROW(Value::fromPlf("a;"), te::Error);
    EXPECT_THROW(Value::fromPlf("a,"), te::Error);
    EXPECT_THROW(Value::fromPlf("99999999999999999999"), te::Error);
    EXPECT_THROW(Value::fromPlf("1e999"), te::Error);
}

TEST(Value, AnyFiniteDoubleReadsBackExactly) {
    std::uint64_t state = 0x9E3779B97F4A7C15ULL; // xorshift: fixed, reproducible
    int checked = 0;
    for (int i = 0; i < 200000; ++i) {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        double d;
        std::memcpy(&d, &state, sizeof d);
        if (!std::isfinite(d))
            continue;
        const Value v(d);
        ASSERT_EQ(Value::fromPlf(v.toPlf()), v) << v.toPlf();
        ++checked;
    }
    EXPECT_GT(checked, 190000);
}
