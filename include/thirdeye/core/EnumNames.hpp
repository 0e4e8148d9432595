// EnumNames: one table of {value, "name"} per enum, from which its name
// (toString), its parse (fromString, case-insensitive), the schema's allowed
// values (names) and the error text listing the valid names all derive — so
// an enum's names are written exactly once.
//
// Specialise te::EnumNames<E> next to the enum (in the same header, so every
// user sees it): `table` in the order the names should be listed, `kind` for
// error messages. A value may appear under several names; the first is its
// canonical name. `valid` (optional) replaces the "valid" of the error text.
//
//   enum class FitMode { Fit, Crop, Stretch };
//   template <>
//   struct EnumNames<FitMode> {
//       static constexpr const char* kind = "fit mode";
//       static constexpr EnumName<FitMode> table[] = {
//           {FitMode::Fit, "fit"}, {FitMode::Crop, "crop"}, {FitMode::Stretch, "stretch"}};
//   };
//
//   te::toString(FitMode::Crop)            // "crop"
//   te::fromString<FitMode>("CROP")        // FitMode::Crop
//   te::fromString<FitMode>("zoom")        // throws te::Error:
//                                          //   "unknown fit mode 'zoom'; valid: fit, crop,
//                                          stretch"
//   te::tryFromString<FitMode>("zoom")     // std::nullopt
//   te::names<FitMode>()                   // {"fit", "crop", "stretch"} (Schema oneOf)
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <thirdeye/core/Error.hpp>
#include <type_traits>
#include <vector>

namespace te {

/// One row of an EnumNames<E> table.
template <class E>
struct EnumName {
    E value;          ///< the enumerator
    const char* name; ///< its name in configuration files and messages
};

/// Specialise for each enum (see above); the primary template has no table.
template <class E>
struct EnumNames;

/// An enum with an EnumNames<E> table.
template <class E>
concept NamedEnum = std::is_enum_v<E> && requires {
    EnumNames<E>::table[0].name;
    EnumNames<E>::kind;
};

namespace detail {

constexpr bool equalsIgnoringCase(std::string_view a, std::string_view b) {
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; };
        if (lower(a[i]) != lower(b[i]))
            return false;
    }
    return true;
}

template <class E>
constexpr const char* validLabel() {
    if constexpr (requires { EnumNames<E>::valid; })
        return EnumNames<E>::valid;
    else
        return "valid";
}

} // namespace detail

/// The canonical name of `value` ("?" for a value missing from the table).
template <NamedEnum E>
constexpr const char* toString(E value) {
    for (const auto& e : EnumNames<E>::table)
        if (e.value == value)
            return e.name;
    return "?";
}

/// The value named `name` (ASCII case-insensitive), or nullopt.
template <NamedEnum E>
constexpr std::optional<E> tryFromString(std::string_view name) {
    for (const auto& e : EnumNames<E>::table)
        if (detail::equalsIgnoringCase(name, e.name))
            return e.value;
    return std::nullopt;
}

/// Every name in table order (each value's names, canonical first).
template <NamedEnum E>
std::vector<std::string> names() {
    std::vector<std::string> out;
    for (const auto& e : EnumNames<E>::table)
        out.emplace_back(e.name);
    return out;
}

/// "a, b, c": the names as error messages list them.
template <NamedEnum E>
std::string namesList() {
    std::string out;
    for (const auto& e : EnumNames<E>::table)
        out += (out.empty() ? "" : ", ") + std::string(e.name);
    return out;
}

/// The value named `name` (ASCII case-insensitive); throws te::Error
/// "unknown <kind> '<name>'; valid: <names>".
template <NamedEnum E>
E fromString(std::string_view name) {
    if (const auto v = tryFromString<E>(name))
        return *v;
    throw Error("unknown " + std::string(EnumNames<E>::kind) + " '" + std::string(name) + "'; " +
                detail::validLabel<E>() + ": " + namesList<E>());
}

} // namespace te
