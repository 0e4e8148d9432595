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
    std::string file; ///< file name, or "--set", "<default>", "<code>"
    int line = 0;     ///< 1-based; 0: no position
    int column = 0;   ///< 1-based
    /// "file:line:column", or just "file" when line is 0.
    std::string str() const;
};

/// One configuration value: int (64-bit), float (double), bool, string or a
/// list of values. Integers and floats stay distinct (the schema converts).
class Value {
public:
    using List = std::vector<Value>; ///< a list's elements

    /// The integer 0.
    Value() : m_data(std::int64_t{0}) {}
    ///@{
    /// A value of the argument's kind (float is stored as double, `const
    /// char*` as a string, a vector as a list of its elements).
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
    ///@}

    ValueType type() const; ///< what it holds (never Group)
    /// It holds a list.
    bool isList() const { return std::holds_alternative<List>(m_data); }

    ///@{
    /// The value, which must be of that kind (std::bad_variant_access
    /// otherwise: check type() first; ParameterList::get converts).
    std::int64_t asInt() const { return std::get<std::int64_t>(m_data); }
    double asFloat() const { return std::get<double>(m_data); }
    bool asBool() const { return std::get<bool>(m_data); }
    const std::string& asString() const { return std::get<std::string>(m_data); }
    const List& asList() const { return std::get<List>(m_data); }
    ///@}

    /// The value written as .plf text (strings quoted when they must be), such
    /// that parsing it back gives an equal Value.
    std::string toPlf() const;
    /// Parses the right-hand side of a statement ("1920", "a.jpg, b.png",
    /// "\"x y\""); throws te::Error naming `origin` on bad syntax.
    static Value fromPlf(std::string_view text, std::string_view origin = "<value>");

    /// Same kind and same value (1 and 1.0 differ).
    bool operator==(const Value& other) const = default;

private:
    std::variant<std::int64_t, double, bool, std::string, List> m_data;
};

/// `s` as a .plf string literal, always in quotes (with \" \\ and control
/// escapes), so that a file name such as `1.5` or `a,b.png` reads back as that
/// string: for building `key=value` overrides from paths.
std::string plfQuote(std::string_view s);

} // namespace te
