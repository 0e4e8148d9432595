// How scalars are written in .plf: which bare words are numbers or booleans,
// how floats are printed so they read back exactly, and when a string needs
// quotes. Shared by the parser and Value::toPlf so the two always agree.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <thirdeye/config/Value.hpp>

namespace te::plf {

/// The value of bare text: int, float or bool when the whole text is one,
/// otherwise the string itself. Returns false and sets `error` for a number
/// that does not fit (integers are 64-bit, floats double).
bool classifyBare(std::string_view text, Value& out, std::string& error);

/// Shortest text that parses back to exactly `v`, always with '.' or 'e'.
std::string formatFloat(double v);
/// Shortest text for a number in messages and docs (no forced ".0").
std::string formatNumber(double v);

/// True when `s` can be written without quotes and reads back as the same
/// string (not a number, not a boolean, no delimiters, no edge spaces).
bool canBeBare(std::string_view s);
/// `s` in double quotes with \" \\ \n \t \r and \xHH escapes.
std::string quote(std::string_view s);

/// True for a valid path segment: a letter or '_', then letters, digits,
/// '_' or '-'.
bool isValidSegment(std::string_view s);
/// True for segments joined by '.'.
bool isValidPath(std::string_view s);

} // namespace te::plf
