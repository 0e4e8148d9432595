// Value: one configuration value of a .plf file — integer, floating point,
// boolean, string, or a list of those — plus where it came from.
//
//   te::Value v = te::Value::fromPlf("a.jpg, b.png");  // List of two strings
//   v.type() == te::ValueType::List
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <thirdeye/core/EnumNames.hpp>
#include <variant>
#include <vector>

namespace te {

enum class ValueType { Int, Float, Bool, String, List, Group };

template <>
struct EnumNames<ValueType> {
    static constexpr const char* kind = "value type";
    static constexpr EnumName<ValueType> table[] = {
        {ValueType::Int, "int"},       {ValueType::Float, "float"}, {ValueType::Bool, "bool"},
        {ValueType::String, "string"}, {ValueType::List, "list"},   {ValueType::Group, "group"}};
};

/// Where a value was written: a file position, or a pseudo-file such as
/// "--set" or "<default>" (line 0 when there is no position).
struct SourceLocation {
    std::string file;
    int line = 0;
    int column = 0;
    /// "file:line:column", or just "file" when line is 0.
    std::string str() const;
};

class Value {
public:
    using List = std::vector<Value>;

    Value() : m_data(std::int64_t{0}) {}
    Value(int v) : m_data(std::int64_t{v}) {}
    Value(std::int64_t v) : m_data(v) {}
    Value(double v) : m_data(v) {}
    Value(float v) : m_data(double{v}) {}
    Value(bool v) : m_data(v) {}
    Value(const char* v) : m_data(std::string(v)) {}
    Value(std::string v) : m_data(std::move(v)) {}
    Value(List v) : m_data(std::move(v)) {}
    template <class T>
    Value(const std::vector<T>& v) : m_data(List(v.begin(), v.end())) {}

    ValueType type() const;
    bool isList() const { return std::holds_alternative<List>(m_data); }

    std::int64_t asInt() const { return std::get<std::int64_t>(m_data); }
    double asFloat() const { return std::get<double>(m_data); }
    bool asBool() const { return std::get<bool>(m_data); }
    const std::string& asString() const { return std::get<std::string>(m_data); }
    const List& asList() const { return std::get<List>(m_data); }

    /// The value written as .plf text (strings quoted when they must be), such
    /// that parsing it back gives an equal Value.
    std::string toPlf() const;
    /// Parses the right-hand side of a statement ("1920", "a.jpg, b.png",
    /// "\"x y\""); throws te::Error naming `origin` on bad syntax.
    static Value fromPlf(std::string_view text, std::string_view origin = "<value>");

    bool operator==(const Value& other) const = default;

private:
    std::variant<std::int64_t, double, bool, std::string, List> m_data;
};

} // namespace te
