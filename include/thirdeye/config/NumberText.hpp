// NumberText: floating-point numbers to and from text, the way
// std::from_chars / std::to_chars do it (no locale, no leading '+' or space,
// shortest text that reads back exactly): std::from_chars/to_chars where the
// standard library has them for floating point, else the same written on
// strtod and snprintf (libc++ 13, the browser build's emscripten, lacks them).
//
//   double v;
//   te::parseDouble("0.1", v);        // true, v == 0.1
//   te::parseDouble("1e400", v);      // false: out of range
//   te::shortestText(0.1);            // "0.1"
//   te::shortestText(1e22);           // "1e+22", as std::to_chars writes it
//   te::shortestText(0.67f);          // "0.67": the float's shortest text
#pragma once

#include <string>
#include <string_view>

namespace te {

/// True when the whole of `text` is a number in std::from_chars's general
/// syntax ([-]digits[.digits][e[+-]digits], inf, infinity, nan, nan(...))
/// whose value is in range (not rounded to infinity or to zero); sets `out`.
bool parseDouble(std::string_view text, double& out);
bool parseFloat(std::string_view text, float& out);

/// What std::to_chars(first, last, v) writes: the fewest significant digits
/// that read back as `v`, fixed or scientific (e+NN) whichever is shorter.
std::string shortestText(double v);
std::string shortestText(float v);

namespace detail {
/// The same on strtod/snprintf alone: what the functions above are where
/// the standard library lacks them; public so the desktop can test it.
bool portableParseDouble(std::string_view text, double& out);
bool portableParseFloat(std::string_view text, float& out);
std::string portableShortestText(double v);
std::string portableShortestText(float v);
} // namespace detail

} // namespace te
