// NumberText: from_chars/to_chars semantics on strtod and snprintf (see the
// header), used where <charconv> lacks floating point; the desktop test
// compares it with std::to_chars/from_chars.
#include <cctype>
#include <cerrno>
#include <charconv>
#include <clocale>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thirdeye/config/NumberText.hpp>
#include <type_traits>
#if defined(__GLIBC__)
#include <locale.h>
#endif

namespace te {
namespace {

#if defined(__GLIBC__)
// glibc's strtod reads the decimal point of LC_NUMERIC: parse in "C".
locale_t cLocale() {
    static const locale_t loc = newlocale(LC_ALL_MASK, "C", nullptr);
    return loc;
}
double strToDouble(const char* s, char** end) {
    return strtod_l(s, end, cLocale());
}
float strToFloat(const char* s, char** end) {
    return strtof_l(s, end, cLocale());
}
#else
// musl (emscripten) always reads '.', whatever the locale.
double strToDouble(const char* s, char** end) {
    return std::strtod(s, end);
}
float strToFloat(const char* s, char** end) {
    return std::strtof(s, end);
}
#endif

bool isDigit(char c) {
    return c >= '0' && c <= '9';
}

bool equalsNoCase(std::string_view s, std::string_view word) {
    if (s.size() != word.size())
        return false;
    for (std::size_t i = 0; i < s.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(s[i])) != word[i])
            return false;
    return true;
}

// The whole text in from_chars's general syntax (strtod also takes '+',
// spaces and hexadecimal, which from_chars refuses).
bool isGeneralSyntax(std::string_view s) {
    if (!s.empty() && s[0] == '-')
        s.remove_prefix(1);
    if (equalsNoCase(s, "inf") || equalsNoCase(s, "infinity") || equalsNoCase(s, "nan"))
        return true;
    if (s.size() >= 5 && equalsNoCase(s.substr(0, 4), "nan(") && s.back() == ')') {
        for (char c : s.substr(4, s.size() - 5))
            if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
                return false;
        return true;
    }
    std::size_t i = 0;
    std::size_t mantissa = 0;
    while (i < s.size() && isDigit(s[i]))
        ++i, ++mantissa;
    if (i < s.size() && s[i] == '.') {
        ++i;
        while (i < s.size() && isDigit(s[i]))
            ++i, ++mantissa;
    }
    if (mantissa == 0)
        return false;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-'))
            ++i;
        std::size_t expDigits = 0;
        while (i < s.size() && isDigit(s[i]))
            ++i, ++expDigits;
        if (expDigits == 0)
            return false;
    }
    return i == s.size();
}

template <class T>
bool parseWhole(std::string_view text, T& out) {
    if (!isGeneralSyntax(text))
        return false;
    const std::string copy(text); // strtod needs the terminating NUL
    char* end = nullptr;
    errno = 0;
    const T v =
        std::is_same_v<T, float> ? strToFloat(copy.c_str(), &end) : strToDouble(copy.c_str(), &end);
    if (end != copy.c_str() + copy.size())
        return false;
    // ERANGE also marks subnormal results, which from_chars accepts: only
    // overflow to infinity and underflow to zero are out of range.
    if (errno == ERANGE && (std::isinf(v) || v == 0))
        return false;
    out = v;
    return true;
}

// The significant digits and decimal exponent of `v` rounded to `count`
// digits ("%.*e"); the radix character of the locale is skipped.
void roundedDigits(double v, int count, std::string& digits, int& exponent) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*e", count - 1, std::fabs(v));
    digits.clear();
    const char* p = buf;
    for (; *p && *p != 'e'; ++p)
        if (isDigit(*p))
            digits += *p;
    exponent = *p ? std::atoi(p + 1) : 0;
}

std::string scientific(const std::string& digits, int exponent) {
    std::string s(1, digits[0]);
    if (digits.size() > 1)
        s += "." + digits.substr(1);
    s += exponent < 0 ? "e-" : "e+";
    const int e = exponent < 0 ? -exponent : exponent;
    if (e < 10)
        s += '0';
    s += std::to_string(e);
    return s;
}

template <class T>
bool readsBack(const std::string& digits, int exponent, T v) {
    T back = 0;
    return parseWhole(scientific(digits, exponent), back) && back == v;
}

// One unit more or less in the last of the digits (same count of digits,
// the exponent adjusted on carry or borrow).
bool stepDigits(std::string& digits, int& exponent, int step) {
    int i = static_cast<int>(digits.size()) - 1;
    if (step > 0) {
        while (i >= 0 && digits[i] == '9')
            digits[i--] = '0';
        if (i < 0) {
            digits.insert(digits.begin(), '1');
            digits.pop_back();
            ++exponent;
        } else {
            ++digits[i];
        }
    } else {
        while (i >= 0 && digits[i] == '0')
            digits[i--] = '9';
        if (i < 0)
            return false;
        --digits[i];
        if (digits[0] == '0') {
            if (digits.size() == 1)
                return false;
            digits.erase(digits.begin());
            --exponent;
        }
    }
    return true;
}

// `count` digits that read back as `v`, the nearest ones if they do.
template <class T>
bool shortDigits(T v, int count, std::string& digits, int& exponent) {
    roundedDigits(v, count, digits, exponent);
    if (readsBack(digits, exponent, v))
        return true;
    // Near a power of two the interval that reads back is lopsided: the
    // nearest `count` digits can miss it while the next ones up hit it.
    for (int step : {1, -1}) {
        std::string d = digits;
        int e = exponent;
        if (stepDigits(d, e, step) && readsBack(d, e, v)) {
            digits = d, exponent = e;
            return true;
        }
    }
    return false;
}

template <class T>
std::string shortest(T v) {
    const bool negative = std::signbit(v);
    const std::string sign = negative ? "-" : "";
    if (std::isnan(v))
        return sign + "nan";
    if (std::isinf(v))
        return sign + "inf";
    if (v == 0)
        return sign + "0";
    constexpr int maxDigits = std::is_same_v<T, float> ? 9 : 17;
    const T magnitude = negative ? -v : v;
    // The fewest digits that read back, by bisection: when some `count`
    // digits read back, so do `count + 1` (the same with a 0 appended).
    std::string digits;
    int exponent = 0;
    int lo = 1, hi = maxDigits;
    roundedDigits(magnitude, maxDigits, digits, exponent); // always reads back
    while (lo < hi) {
        const int mid = (lo + hi) / 2;
        std::string d;
        int e = 0;
        if (shortDigits(magnitude, mid, d, e)) {
            digits = d, exponent = e;
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    while (digits.size() > 1 && digits.back() == '0')
        digits.pop_back();

    const std::string sci = scientific(digits, exponent);
    const int n = static_cast<int>(digits.size());
    std::string fixed;
    if (exponent >= n - 1) {
        // An integer: printed exactly, as printf("%.0f") does.
        char buf[400];
        std::snprintf(buf, sizeof buf, "%.0f", static_cast<double>(magnitude));
        fixed = buf;
    } else if (exponent >= 0) {
        fixed = digits.substr(0, exponent + 1) + "." + digits.substr(exponent + 1);
    } else {
        fixed = "0." + std::string(-exponent - 1, '0') + digits;
    }
    return sign + (fixed.size() <= sci.size() ? fixed : sci);
}

} // namespace

namespace detail {
bool portableParseDouble(std::string_view text, double& out) {
    return parseWhole(text, out);
}
bool portableParseFloat(std::string_view text, float& out) {
    return parseWhole(text, out);
}
std::string portableShortestText(double v) {
    return shortest(v);
}
std::string portableShortestText(float v) {
    return shortest(v);
}
} // namespace detail

#if defined(__cpp_lib_to_chars)
// The standard library has them (the desktop): the same results, faster.
namespace {
template <class T>
bool fromChars(std::string_view text, T& out) {
    T v{};
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size())
        return false;
    out = v;
    return true;
}
template <class T>
std::string toChars(T v) {
    char buf[400];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}
} // namespace
bool parseDouble(std::string_view text, double& out) {
    return fromChars(text, out);
}
bool parseFloat(std::string_view text, float& out) {
    return fromChars(text, out);
}
std::string shortestText(double v) {
    return toChars(v);
}
std::string shortestText(float v) {
    return toChars(v);
}
#else
bool parseDouble(std::string_view text, double& out) {
    return parseWhole(text, out);
}
bool parseFloat(std::string_view text, float& out) {
    return parseWhole(text, out);
}
std::string shortestText(double v) {
    return shortest(v);
}
std::string shortestText(float v) {
    return shortest(v);
}
#endif

} // namespace te
