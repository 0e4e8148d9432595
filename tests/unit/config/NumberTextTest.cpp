// te::parseDouble / te::shortestText against what std::from_chars and
// std::to_chars give: a table that runs everywhere (the browser build has no
// floating-point <charconv> and runs the portable code), and on the desktop
// the portable code against the standard library itself on many values.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <gtest/gtest.h>
#include <limits>
#include <random>
#include <string>
#include <thirdeye/config/NumberText.hpp>

namespace {

// What GCC 12's std::to_chars writes for these (the desktop build's).
TEST(NumberText, ShortestTextIsWhatToCharsWrites) {
    EXPECT_EQ(te::shortestText(0.1), "0.1");
    EXPECT_EQ(te::shortestText(1.0 / 3), "0.3333333333333333");
    EXPECT_EQ(te::shortestText(100.0), "100");
    EXPECT_EQ(te::shortestText(123456.0), "123456");
    EXPECT_EQ(te::shortestText(0.001), "0.001");
    EXPECT_EQ(te::shortestText(0.0001), "1e-04"); // shorter than 0.0001
    EXPECT_EQ(te::shortestText(1e-5), "1e-05");
    EXPECT_EQ(te::shortestText(1e15), "1e+15");
    EXPECT_EQ(te::shortestText(1e22), "1e+22");
    EXPECT_EQ(te::shortestText(1e23), "1e+23");
    EXPECT_EQ(te::shortestText(9007199254740992.0), "9007199254740992");
    // A fixed-notation integer is written exactly, not padded with zeros.
    EXPECT_EQ(te::shortestText(1.2345678901234568e20), "123456789012345683968");
    EXPECT_EQ(te::shortestText(5e-324), "5e-324");
    EXPECT_EQ(te::shortestText(-2.5), "-2.5");
    EXPECT_EQ(te::shortestText(0.0), "0");
    EXPECT_EQ(te::shortestText(-0.0), "-0");
    EXPECT_EQ(te::shortestText(std::numeric_limits<double>::infinity()), "inf");
    EXPECT_EQ(te::shortestText(-std::numeric_limits<double>::infinity()), "-inf");
    EXPECT_EQ(te::shortestText(std::numeric_limits<double>::quiet_NaN()), "nan");
    EXPECT_EQ(te::shortestText(std::numeric_limits<double>::max()), "1.7976931348623157e+308");
    EXPECT_EQ(te::shortestText(0.1f), "0.1");
    EXPECT_EQ(te::shortestText(0.67f), "0.67");
    EXPECT_EQ(te::shortestText(1e20f), "1e+20");
    EXPECT_EQ(te::shortestText(16777216.f), "16777216");
    EXPECT_EQ(te::shortestText(1e-45f), "1e-45");
    EXPECT_EQ(te::shortestText(std::numeric_limits<float>::max()), "3.4028235e+38");
}

TEST(NumberText, ParseTakesFromCharsSyntaxAndRange) {
    double v = -7;
    EXPECT_TRUE(te::parseDouble("1.", v));
    EXPECT_EQ(v, 1.0);
    EXPECT_TRUE(te::parseDouble(".5", v));
    EXPECT_EQ(v, 0.5);
    EXPECT_TRUE(te::parseDouble("1e+5", v));
    EXPECT_EQ(v, 1e5);
    EXPECT_TRUE(te::parseDouble("-0.0", v));
    EXPECT_TRUE(std::signbit(v));
    EXPECT_TRUE(te::parseDouble("0e99999", v));
    EXPECT_EQ(v, 0.0);
    EXPECT_TRUE(te::parseDouble("1e-310", v)); // subnormal: in range
    EXPECT_EQ(v, 1e-310);
    EXPECT_TRUE(te::parseDouble("1.7976931348623157e308", v));
    EXPECT_TRUE(te::parseDouble("inf", v));
    EXPECT_TRUE(std::isinf(v));
    EXPECT_TRUE(te::parseDouble("nan", v));
    EXPECT_TRUE(std::isnan(v));
    v = 3;
    for (const char* bad : {"1e400", "-1e400", "1e-400", "2e-324", "1.7976931348623159e308", "+1",
                            " 1", "1 ", "0x10", "1e", "e5", ".", "-", "", "infin", "1,5"}) {
        EXPECT_FALSE(te::parseDouble(bad, v)) << bad;
        EXPECT_EQ(v, 3) << bad;
    }
    float f = 0;
    EXPECT_TRUE(te::parseFloat("3.4028235e38", f));
    EXPECT_EQ(f, std::numeric_limits<float>::max());
    EXPECT_FALSE(te::parseFloat("3.4028236e38", f));
    EXPECT_FALSE(te::parseFloat("1e-46", f));
}

#if defined(__cpp_lib_to_chars)
template <class T>
std::string stdText(T v) {
    char buf[128];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

template <class T>
void expectSameAsStd(T v) {
    const std::string text = stdText(v);
    ASSERT_EQ(te::detail::portableShortestText(v), text) << "bits of " << text;
    T mine = 0, theirs = 0;
    bool ok = false;
    if constexpr (std::is_same_v<T, float>)
        ok = te::detail::portableParseFloat(text, mine);
    else
        ok = te::detail::portableParseDouble(text, mine);
    const auto r = std::from_chars(text.data(), text.data() + text.size(), theirs);
    ASSERT_EQ(ok, r.ec == std::errc()) << text;
    ASSERT_EQ(std::memcmp(&mine, &theirs, sizeof mine), 0) << text;
}

TEST(NumberText, SameAsTheStandardLibraryOnRandomValues) {
    std::mt19937_64 rng(11);
    for (int i = 0; i < 4000; ++i) {
        const std::uint64_t bits = rng();
        double d;
        std::memcpy(&d, &bits, sizeof d);
        expectSameAsStd(d);
        const auto low = static_cast<std::uint32_t>(bits);
        float f;
        std::memcpy(&f, &low, sizeof f);
        expectSameAsStd(f);
        // Decimals as people write them, powers of two and of ten.
        const double nice =
            static_cast<double>(static_cast<std::int64_t>(rng() % 2000001) - 1000000) /
            std::pow(10.0, static_cast<int>(rng() % 12));
        expectSameAsStd(nice);
        expectSameAsStd(static_cast<float>(nice));
        expectSameAsStd(std::ldexp(1.0, static_cast<int>(rng() % 2100) - 1075));
        expectSameAsStd(std::pow(10.0, static_cast<int>(rng() % 640) - 325));
    }
}
#endif

} // namespace
