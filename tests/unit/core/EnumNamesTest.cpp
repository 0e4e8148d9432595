// EnumNames: one table gives names, parsing, the allowed-value list and the
// error text.
#include <gtest/gtest.h>
#include <thirdeye/core/EnumNames.hpp>

namespace te {

enum class Fruit { Apple, Pear, Quince };
// Quince has a second name; Pear is listed before Apple on purpose (table
// order, not value order, is the listing order).
template <>
struct EnumNames<Fruit> {
    static constexpr const char* kind = "fruit";
    static constexpr EnumName<Fruit> table[] = {{Fruit::Pear, "pear"},
                                                {Fruit::Apple, "apple"},
                                                {Fruit::Quince, "quince"},
                                                {Fruit::Quince, "marmelo"}};
};

enum class Shape { Round, Square };
template <>
struct EnumNames<Shape> {
    static constexpr const char* kind = "shape";
    static constexpr const char* valid = "valid shapes";
    static constexpr EnumName<Shape> table[] = {{Shape::Round, "round"}, {Shape::Square, "square"}};
};

enum class Unnamed { A };

} // namespace te

namespace {

using te::Fruit;

static_assert(te::NamedEnum<Fruit>);
static_assert(!te::NamedEnum<te::Unnamed>);
static_assert(!te::NamedEnum<int>);
static_assert(te::toString(Fruit::Apple)[0] == 'a', "toString is usable in constant expressions");

TEST(EnumNames, ToStringGivesTheCanonicalName) {
    EXPECT_STREQ(te::toString(Fruit::Apple), "apple");
    EXPECT_STREQ(te::toString(Fruit::Pear), "pear");
    EXPECT_STREQ(te::toString(Fruit::Quince), "quince"); // the first of its names
    EXPECT_STREQ(te::toString(static_cast<Fruit>(42)), "?");
}

TEST(EnumNames, FromStringIgnoresCaseAndAcceptsEveryName) {
    EXPECT_EQ(te::fromString<Fruit>("apple"), Fruit::Apple);
    EXPECT_EQ(te::fromString<Fruit>("PEAR"), Fruit::Pear);
    EXPECT_EQ(te::fromString<Fruit>("Marmelo"), Fruit::Quince);
    EXPECT_EQ(te::tryFromString<Fruit>("quince"), Fruit::Quince);
    EXPECT_EQ(te::tryFromString<Fruit>("banana"), std::nullopt);
    EXPECT_EQ(te::tryFromString<Fruit>(""), std::nullopt);
    EXPECT_EQ(te::tryFromString<Fruit>("apples"), std::nullopt);
    for (const auto& e : te::EnumNames<Fruit>::table)
        EXPECT_EQ(te::fromString<Fruit>(te::toString(e.value)), e.value);
}

TEST(EnumNames, UnknownNameErrorListsTheValidNames) {
    try {
        te::fromString<Fruit>("banana");
        FAIL() << "no exception";
    } catch (const te::Error& e) {
        EXPECT_STREQ(e.what(), "unknown fruit 'banana'; valid: pear, apple, quince, marmelo");
    }
    try {
        te::fromString<te::Shape>("oval");
        FAIL() << "no exception";
    } catch (const te::Error& e) {
        EXPECT_STREQ(e.what(), "unknown shape 'oval'; valid shapes: round, square");
    }
}

TEST(EnumNames, NamesAreInTableOrder) {
    EXPECT_EQ(te::names<Fruit>(), (std::vector<std::string>{"pear", "apple", "quince", "marmelo"}));
    EXPECT_EQ(te::namesList<te::Shape>(), "round, square");
}

} // namespace
