// Binder: one describe() declares the schema (the struct's defaults are its
// defaults), reads a validated list back and stores the struct again.
#include <filesystem>
#include <gtest/gtest.h>
#include <thirdeye/config/Binder.hpp>

namespace te {

enum class Weather { Sunny, Rainy, Foggy };
template <>
struct EnumNames<Weather> {
    static constexpr const char* kind = "weather";
    static constexpr EnumName<Weather> table[] = {
        {Weather::Sunny, "sunny"}, {Weather::Rainy, "rainy"}, {Weather::Foggy, "foggy"}};
};

struct TripOptions {
    std::string name = "walk";
    int days = 3;
    std::int64_t budget = 5000000000; // beyond int
    std::uint64_t seed = 7;
    double distance = 12.5;
    float speed = 0.67f;
    bool camping = false;
    std::filesystem::path map = "maps/alps.gpx";
    Weather weather = Weather::Rainy;
    std::vector<int> stops{1, 2};
    std::vector<double> heights{};
    std::vector<std::string> friends{"ann"};
    int checked = 0; // set by describe() after reading
};

void describe(Binder& b, TripOptions& o) {
    b.field("name", &o.name, "Name of the trip");
    auto t = b.group("trip", "The trip itself");
    t.field("days", &o.days, "Days away").range(1, 30).unit("d");
    t.field("budget", &o.budget, "Money").atLeast(0);
    t.field("seed", &o.seed, "Random seed");
    t.field("distance", &o.distance, "Per day").range(0, 100).unit("km");
    t.field("speed", &o.speed, "Walking speed").unit("m/s");
    t.field("camping", &o.camping, "Sleep in a tent");
    auto g = t.scope("gear");
    g.field("map", &o.map, "Map file");
    g.field("weather", &o.weather, "Expected weather");
    g.field("stops", &o.stops, "Stop ids").range(0, 9);
    g.field("heights", &o.heights, "Heights");
    g.field("friends", &o.friends, "Who comes along")
        .validate(
            [](const Value& v) -> std::optional<std::string> {
                if (v.isList() && v.asList().size() > 3)
                    return "at most 3 friends";
                return std::nullopt;
            },
            "at most 3");
    if (b.reading())
        o.checked = o.days * 10;
}

} // namespace te

namespace {

using te::TripOptions;
using te::Weather;

te::Schema tripSchema() {
    te::Schema s;
    te::declareOptions<TripOptions>(s);
    return s;
}

TEST(Binder, DeclaresEveryFieldWithTheStructsDefault) {
    const te::Schema s = tripSchema();
    std::vector<std::string> paths;
    for (const auto& p : s.params())
        paths.push_back(p.path);
    EXPECT_EQ(paths, (std::vector<std::string>{
                         "name", "trip.days", "trip.budget", "trip.seed", "trip.distance",
                         "trip.speed", "trip.camping", "trip.gear.map", "trip.gear.weather",
                         "trip.gear.stops", "trip.gear.heights", "trip.gear.friends"}));
    ASSERT_EQ(s.groups().size(), 1u);
    EXPECT_EQ(s.groups()[0].first, "trip");
    EXPECT_EQ(s.groups()[0].second, "The trip itself");

    EXPECT_EQ(s.find("name")->defaultValue, te::Value("walk"));
    EXPECT_EQ(s.find("trip.days")->type, te::ValueType::Int);
    EXPECT_EQ(s.find("trip.days")->defaultValue, te::Value(3));
    EXPECT_EQ(s.find("trip.budget")->defaultValue, te::Value(std::int64_t{5000000000}));
    EXPECT_EQ(s.find("trip.seed")->type, te::ValueType::Int);
    EXPECT_EQ(s.find("trip.seed")->defaultValue, te::Value(7));
    EXPECT_EQ(s.find("trip.distance")->type, te::ValueType::Float);
    EXPECT_EQ(s.find("trip.distance")->defaultValue, te::Value(12.5));
    // A float is declared as its shortest decimal, not 0.6700000166893005.
    EXPECT_EQ(s.find("trip.speed")->defaultValue.toPlf(), "0.67");
    EXPECT_EQ(s.find("trip.camping")->defaultValue, te::Value(false));
    EXPECT_EQ(s.find("trip.gear.map")->type, te::ValueType::String);
    EXPECT_EQ(s.find("trip.gear.map")->defaultValue, te::Value("maps/alps.gpx"));
    const te::ParamSpec* weather = s.find("trip.gear.weather");
    EXPECT_EQ(weather->type, te::ValueType::String);
    EXPECT_EQ(weather->defaultValue, te::Value("rainy"));
    EXPECT_EQ(weather->choices, (std::vector<std::string>{"sunny", "rainy", "foggy"}));
    const te::ParamSpec* stops = s.find("trip.gear.stops");
    EXPECT_EQ(stops->type, te::ValueType::List);
    EXPECT_EQ(stops->elementType, te::ValueType::Int);
    EXPECT_EQ(stops->defaultValue.toPlf(), "1, 2");
    EXPECT_EQ(s.find("trip.gear.heights")->elementType, te::ValueType::Float);
    EXPECT_TRUE(s.find("trip.gear.heights")->defaultValue.asList().empty());
    EXPECT_EQ(s.find("trip.gear.friends")->elementType, te::ValueType::String);
}

TEST(Binder, RangesUnitsAndChecksReachTheSchema) {
    const te::Schema s = tripSchema();
    const te::ParamSpec* days = s.find("trip.days");
    EXPECT_EQ(days->minValue, 1.0);
    EXPECT_EQ(days->maxValue, 30.0);
    EXPECT_EQ(days->unitName, "d");
    EXPECT_EQ(s.find("trip.budget")->minValue, 0.0);
    EXPECT_FALSE(s.find("trip.budget")->maxValue.has_value());
    EXPECT_EQ(s.find("trip.gear.stops")->maxValue, 9.0);
    EXPECT_EQ(s.find("trip.gear.friends")->checkDoc, "at most 3");

    auto pl = te::ParameterList::fromString("trip = { days = 31; }", "t.plf");
    try {
        s.validate(pl);
        FAIL() << "no exception";
    } catch (const te::Error& e) {
        EXPECT_NE(std::string(e.what()).find("t.plf:1:10:"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("trip.days"), std::string::npos) << e.what();
    }
    EXPECT_THROW(te::optionsFrom<TripOptions>({"trip.gear.friends=a, b, c, d"}), te::Error);
}

TEST(Binder, ReadsBackWhatWasDeclared) {
    const te::Schema s = tripSchema();
    te::ParameterList pl = te::ParameterList::fromString(
        "name = tour;\n"
        "trip = { days = 10; budget = 6000000000; seed = 99; distance = 20; speed = 1.5;\n"
        "         camping = true;\n"
        "         gear = { map = x/y.gpx; weather = foggy; stops = 4, 5, 6; heights = 1.5, 2;\n"
        "                  friends = bob, cy; } }\n",
        "t.plf");
    s.validate(pl);
    s.applyDefaults(pl);
    const auto o = te::readOptions<TripOptions>(pl);
    EXPECT_EQ(o.name, "tour");
    EXPECT_EQ(o.days, 10);
    EXPECT_EQ(o.budget, 6000000000);
    EXPECT_EQ(o.seed, 99u);
    EXPECT_DOUBLE_EQ(o.distance, 20.0); // an int where a float is declared
    EXPECT_FLOAT_EQ(o.speed, 1.5f);
    EXPECT_TRUE(o.camping);
    EXPECT_EQ(o.map, std::filesystem::path("x/y.gpx"));
    EXPECT_EQ(o.weather, Weather::Foggy);
    EXPECT_EQ(o.stops, (std::vector<int>{4, 5, 6}));
    EXPECT_EQ(o.heights, (std::vector<double>{1.5, 2.0}));
    EXPECT_EQ(o.friends, (std::vector<std::string>{"bob", "cy"}));
    EXPECT_EQ(o.checked, 100); // describe()'s reading-only code ran
}

TEST(Binder, DefaultsReadBackAsTheStructsDefaults) {
    const TripOptions d;
    const auto o = te::optionsFrom<TripOptions>();
    EXPECT_EQ(o.name, d.name);
    EXPECT_EQ(o.days, d.days);
    EXPECT_EQ(o.budget, d.budget);
    EXPECT_EQ(o.seed, d.seed);
    EXPECT_EQ(o.distance, d.distance);
    EXPECT_EQ(o.speed, d.speed);
    EXPECT_EQ(o.map, d.map);
    EXPECT_EQ(o.weather, d.weather);
    EXPECT_EQ(o.stops, d.stops);
    EXPECT_EQ(o.friends, d.friends);
}

TEST(Binder, StoreThenReadIsTheSameStruct) {
    TripOptions o;
    o.name = "climb";
    o.days = 2;
    o.speed = 0.3f;
    o.weather = Weather::Sunny;
    o.heights = {3.25};
    o.map = "m.gpx";
    te::ParameterList pl;
    te::storeOptions(o, pl);
    EXPECT_EQ(pl.value("trip.gear.weather"), te::Value("sunny"));
    EXPECT_EQ(pl.value("trip.speed").toPlf(), "0.3");
    tripSchema().validate(pl);
    const auto back = te::readOptions<TripOptions>(pl);
    EXPECT_EQ(back.name, "climb");
    EXPECT_EQ(back.days, 2);
    EXPECT_FLOAT_EQ(back.speed, 0.3f);
    EXPECT_EQ(back.weather, Weather::Sunny);
    EXPECT_EQ(back.heights, (std::vector<double>{3.25}));
    EXPECT_EQ(back.map, std::filesystem::path("m.gpx"));
}

TEST(Binder, OverridesReachTheStruct) {
    const auto o = te::optionsFrom<TripOptions>({"trip.days=5", "trip.gear.weather=sunny"});
    EXPECT_EQ(o.days, 5);
    EXPECT_EQ(o.weather, Weather::Sunny);
    EXPECT_EQ(o.checked, 50);
    try {
        te::optionsFrom<TripOptions>({"trip.dayz=5"});
        FAIL() << "no exception";
    } catch (const te::Error& e) {
        EXPECT_NE(std::string(e.what()).find("unknown parameter 'trip.dayz' (did you mean "
                                             "'trip.days'?)"),
                  std::string::npos)
            << e.what();
    }
}

TEST(Binder, EnumFieldRejectsABadNameListingTheValidOnes) {
    // Through the schema: the table's names are the allowed values.
    try {
        te::optionsFrom<TripOptions>({"trip.gear.weather=stormy"});
        FAIL() << "no exception";
    } catch (const te::Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("trip.gear.weather"), std::string::npos) << m;
        EXPECT_NE(m.find("sunny, rainy, foggy"), std::string::npos) << m;
    }
    // Reading an unvalidated list: the reader names the key, where it was
    // written and the valid names.
    const auto pl = te::ParameterList::fromString("trip.gear.weather = stormy;", "w.plf");
    try {
        te::readOptions<TripOptions>(pl);
        FAIL() << "no exception";
    } catch (const te::Error& e) {
        EXPECT_STREQ(e.what(), "w.plf:1:1: trip.gear.weather: unknown weather 'stormy'; valid: "
                               "sunny, rainy, foggy");
    }
}

TEST(Binder, MissingKeysKeepTheDefaultAndWrongTypesThrow) {
    const auto partial = te::ParameterList::fromString("trip.days = 4;");
    const auto o = te::readOptions<TripOptions>(partial);
    EXPECT_EQ(o.days, 4);
    EXPECT_EQ(o.name, "walk");
    EXPECT_EQ(o.stops, (std::vector<int>{1, 2}));
    const auto bad = te::ParameterList::fromString("trip.days = many;", "b.plf");
    EXPECT_THROW(te::readOptions<TripOptions>(bad), te::Error);
}

TEST(Binder, ScopesAndWhere) {
    te::Schema s;
    te::Binder b = te::Binder::declaring(s);
    EXPECT_TRUE(b.declaring());
    EXPECT_EQ(b.path("x"), "x");
    const te::Binder in = b.scope("tracker.board");
    EXPECT_EQ(in.prefix(), "tracker.board");
    EXPECT_EQ(in.path("type"), "tracker.board.type");
    EXPECT_TRUE(s.groups().empty()); // scope() documents nothing

    const auto pl = te::ParameterList::fromString("a = { b = 1; }", "w.plf");
    const te::Binder r = te::Binder::reading(pl).scope("a");
    EXPECT_TRUE(r.reading());
    EXPECT_EQ(r.list(), &pl);
    EXPECT_EQ(r.where("b"), "w.plf:1:7: a.b");
    EXPECT_EQ(r.where("c"), "a.c");
    EXPECT_EQ(b.list(), nullptr);
}

} // namespace
