// SchemaRules: what one declared parameter accepts — type, range, allowed
// values, custom check — as used by validation and by the generated docs.
#pragma once

#include <optional>
#include <string>
#include <thirdeye/config/Schema.hpp>

namespace te::schema {

/// "int", "float", ..., "list of string".
std::string typeName(const ParamSpec& spec);

/// Why `v` is not acceptable for `spec` (a message naming the key), or nullopt.
std::optional<std::string> checkValue(const ParamSpec& spec, const Value& v);

/// Throws std::logic_error when a declared default breaks its own rules
/// (a programmer error, caught by the tests that build the schema).
void checkDefaults(const Schema& schema);

/// The rules in words for the docs: "16 to 16384", "one of: a, b", ...
/// `code` wraps values in backticks (Markdown).
std::string allowedText(const ParamSpec& spec, bool code);

} // namespace te::schema
