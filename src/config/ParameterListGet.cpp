// ParameterList::get<T>: the typed reads, with the conversions the header
// promises (int → floating point, a single value → a one-element vector) and
// nothing else.
#include "Scalar.hpp"

#include <cfloat>
#include <limits>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/core/Error.hpp>

namespace te {

namespace {

std::string shown(const Value& v) {
    std::string text = v.toPlf();
    if (text.size() > 60)
        text = text.substr(0, 57) + "...";
    return text;
}

std::string describeFound(const Value& v) {
    return std::string(toString(v.type())) + " " + shown(v);
}

// Reads one scalar as T, or throws naming the key (with the element number
// inside a list) and where it was written.
template <class T>
T convert(const ParameterList& pl, std::string_view path, const Value& v, const std::string& what) {
    const SourceLocation where = pl.locationOf(path);
    auto fail = [&](const std::string& message) -> T {
        const std::string quoted = pl.excerpt(where);
        throw Error(where.str() + ": " + message + (quoted.empty() ? "" : "\n" + quoted));
    };
    auto wrongType = [&](const char* expected) -> T {
        std::string hint;
        if (std::string_view(expected) == "string" && v.type() != ValueType::List)
            hint = " (write \"" + shown(v) + "\" in quotes for a string)";
        return fail("wrong type for " + what + ": expected " + expected + ", found " +
                    describeFound(v) + hint);
    };
    if constexpr (std::is_same_v<T, bool>) {
        if (v.type() != ValueType::Bool)
            return wrongType("bool");
        return v.asBool();
    } else if constexpr (std::is_same_v<T, std::string>) {
        if (v.type() != ValueType::String)
            return wrongType("string");
        return v.asString();
    } else if constexpr (std::is_integral_v<T>) {
        if (v.type() != ValueType::Int)
            return wrongType("int");
        const std::int64_t i = v.asInt();
        if (i < std::numeric_limits<T>::min() || i > std::numeric_limits<T>::max())
            return fail("value " + std::to_string(i) + " of " + what + " does not fit in a " +
                        std::to_string(sizeof(T) * 8) + "-bit integer");
        return static_cast<T>(i);
    } else {
        if (v.type() == ValueType::Int)
            return static_cast<T>(v.asInt());
        if (v.type() != ValueType::Float)
            return wrongType("float");
        const double d = v.asFloat();
        if constexpr (std::is_same_v<T, float>) {
            if (d > FLT_MAX || d < -FLT_MAX)
                return fail("value " + plf::formatNumber(d) + " of " + what +
                            " is too large for a single-precision float");
        }
        return static_cast<T>(d);
    }
}

template <class T>
T getScalar(const ParameterList& pl, std::string_view path) {
    const Value& v = pl.value(path);
    return convert<T>(pl, path, v, "'" + std::string(path) + "'");
}

template <class T>
std::vector<T> getVector(const ParameterList& pl, std::string_view path) {
    const Value& v = pl.value(path);
    std::vector<T> out;
    if (!v.isList()) {
        out.push_back(convert<T>(pl, path, v, "'" + std::string(path) + "'"));
        return out;
    }
    const auto& list = v.asList();
    out.reserve(list.size());
    for (std::size_t i = 0; i < list.size(); ++i)
        out.push_back(
            convert<T>(pl, path, list[i],
                       "element " + std::to_string(i + 1) + " of '" + std::string(path) + "'"));
    return out;
}

} // namespace

template <>
int ParameterList::get<int>(std::string_view p) const {
    return getScalar<int>(*this, p);
}
template <>
std::int64_t ParameterList::get<std::int64_t>(std::string_view p) const {
    return getScalar<std::int64_t>(*this, p);
}
template <>
float ParameterList::get<float>(std::string_view p) const {
    return getScalar<float>(*this, p);
}
template <>
double ParameterList::get<double>(std::string_view p) const {
    return getScalar<double>(*this, p);
}
template <>
bool ParameterList::get<bool>(std::string_view p) const {
    return getScalar<bool>(*this, p);
}
template <>
std::string ParameterList::get<std::string>(std::string_view p) const {
    return getScalar<std::string>(*this, p);
}
template <>
std::vector<int> ParameterList::get<std::vector<int>>(std::string_view p) const {
    return getVector<int>(*this, p);
}
template <>
std::vector<std::int64_t> ParameterList::get<std::vector<std::int64_t>>(std::string_view p) const {
    return getVector<std::int64_t>(*this, p);
}
template <>
std::vector<float> ParameterList::get<std::vector<float>>(std::string_view p) const {
    return getVector<float>(*this, p);
}
template <>
std::vector<double> ParameterList::get<std::vector<double>>(std::string_view p) const {
    return getVector<double>(*this, p);
}
template <>
std::vector<bool> ParameterList::get<std::vector<bool>>(std::string_view p) const {
    return getVector<bool>(*this, p);
}
template <>
std::vector<std::string> ParameterList::get<std::vector<std::string>>(std::string_view p) const {
    return getVector<std::string>(*this, p);
}

} // namespace te
