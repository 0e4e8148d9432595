// Diagnostic: the shape of every configuration error message —
// "file:line:column: what went wrong", then the offending line quoted with a
// caret under the column, as compilers do.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <thirdeye/config/Value.hpp>

namespace te::plf {

/// Line and column (1-based, column in bytes) of a byte offset in `text`.
SourceLocation locate(std::string_view text, std::size_t offset, std::string file);

/// "    4 |     width = 1280\n      |                 ^" for line/column of
/// `text`; empty when the line does not exist.
std::string quoteLine(std::string_view text, int line, int column);

/// "where: message" plus the quoted line when `text` is known.
std::string formatAt(const SourceLocation& where, std::string_view message, std::string_view text);

/// For one-line texts without a file (a --set argument, Value::fromPlf):
/// "origin: message" then the text with a caret under `offset`.
std::string formatInline(std::string_view origin, std::string_view message, std::string_view text,
                         std::size_t offset);

} // namespace te::plf
