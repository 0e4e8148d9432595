#include "Diagnostic.hpp"
#include "Parser.hpp"
#include "Scalar.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>
#include <thirdeye/config/NumberText.hpp>
#include <thirdeye/config/Value.hpp>
#include <thirdeye/core/Error.hpp>

namespace te {

std::string SourceLocation::str() const {
    if (line <= 0)
        return file;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

ValueType Value::type() const {
    switch (m_data.index()) {
    case 0:
        return ValueType::Int;
    case 1:
        return ValueType::Float;
    case 2:
        return ValueType::Bool;
    case 3:
        return ValueType::String;
    default:
        return ValueType::List;
    }
}

namespace {

void writeValue(const Value& v, std::string& out, bool nested) {
    switch (v.type()) {
    case ValueType::Int:
        out += std::to_string(v.asInt());
        break;
    case ValueType::Float:
        out += plf::formatFloat(v.asFloat());
        break;
    case ValueType::Bool:
        out += v.asBool() ? "true" : "false";
        break;
    case ValueType::String:
        out += plf::canBeBare(v.asString()) ? v.asString() : plf::quote(v.asString());
        break;
    default: {
        // A top-level list of two or more plain elements is written as the
        // thesis does ("a.jpg, b.png"); the others need brackets to keep
        // their shape (empty, one element, nested).
        const auto& list = v.asList();
        bool plain = !nested && list.size() >= 2;
        for (const auto& e : list)
            if (e.isList())
                plain = false;
        if (!plain)
            out += '[';
        for (std::size_t i = 0; i < list.size(); ++i) {
            if (i)
                out += ", ";
            writeValue(list[i], out, true);
        }
        if (!plain)
            out += ']';
        break;
    }
    case ValueType::Group:
        break;
    }
}

} // namespace

std::string Value::toPlf() const {
    std::string out;
    writeValue(*this, out, false);
    return out;
}

std::string plfQuote(std::string_view s) {
    return plf::quote(s);
}

Value Value::fromPlf(std::string_view text, std::string_view origin) {
    try {
        return plf::parseValue(text);
    } catch (const plf::SyntaxError& e) {
        throw Error(plf::formatInline(origin, e.message, text, e.offset));
    }
}

namespace plf {

namespace {

bool isDigit(char c) {
    return c >= '0' && c <= '9';
}

// [+-]? digits
bool looksInt(std::string_view s) {
    std::size_t i = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
    if (i >= s.size())
        return false;
    for (; i < s.size(); ++i)
        if (!isDigit(s[i]))
            return false;
    return true;
}

// [+-]? (digits [. digits*] | . digits) ([eE] [+-]? digits)?  with '.' or an exponent
bool looksFloat(std::string_view s) {
    std::size_t i = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
    std::size_t intDigits = 0, fracDigits = 0;
    bool dot = false, exponent = false;
    while (i < s.size() && isDigit(s[i]))
        ++i, ++intDigits;
    if (i < s.size() && s[i] == '.') {
        dot = true;
        ++i;
        while (i < s.size() && isDigit(s[i]))
            ++i, ++fracDigits;
    }
    if (intDigits + fracDigits == 0)
        return false;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        exponent = true;
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-'))
            ++i;
        std::size_t expDigits = 0;
        while (i < s.size() && isDigit(s[i]))
            ++i, ++expDigits;
        if (expDigits == 0)
            return false;
    }
    return i == s.size() && (dot || exponent);
}

std::string_view unsign(std::string_view s) {
    return (!s.empty() && s[0] == '+') ? s.substr(1) : s;
}

} // namespace

bool classifyBare(std::string_view text, Value& out, std::string& error) {
    if (text == "true" || text == "false") {
        out = Value(text == "true");
        return true;
    }
    if (looksInt(text)) {
        const auto digits = unsign(text);
        std::int64_t v = 0;
        const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), v);
        if (r.ec != std::errc() || r.ptr != digits.data() + digits.size()) {
            error = "integer " + std::string(text) +
                    " is out of range (integers are 64-bit: -9223372036854775808 to "
                    "9223372036854775807)";
            return false;
        }
        out = Value(v);
        return true;
    }
    if (looksFloat(text)) {
        const auto digits = unsign(text);
        double v = 0;
        if (!parseDouble(digits, v) || !std::isfinite(v)) {
            error =
                "number " + std::string(text) + " is out of the range of a double-precision float";
            return false;
        }
        out = Value(v);
        return true;
    }
    out = Value(std::string(text));
    return true;
}

std::string formatNumber(double v) {
    return shortestText(v);
}

std::string formatFloat(double v) {
    std::string s = formatNumber(v);
    if (s.find_first_of(".eEn") == std::string::npos)
        s += ".0"; // 'n': inf/nan stay as is
    return s;
}

bool canBeBare(std::string_view s) {
    if (s.empty() || s.front() == ' ' || s.back() == ' ')
        return false;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (c < 0x20 || c == 0x7f)
            return false;
        if (c == ' ') {
            if (s[i + 1] == ' ')
                return false; // keep runs of spaces visible: quote
            continue;
        }
        if (isDelimiter(c))
            return false;
    }
    std::string error;
    Value v;
    return classifyBare(s, v, error) && v.type() == ValueType::String;
}

std::string quote(std::string_view s) {
    std::string out = "\"";
    for (const char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        switch (c) {
        case '"':
            out += "\\\"";
            break;
        case '\\':
            out += "\\\\";
            break;
        case '\n':
            out += "\\n";
            break;
        case '\t':
            out += "\\t";
            break;
        case '\r':
            out += "\\r";
            break;
        default:
            if (c < 0x20 || c == 0x7f) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\x%02X", c);
                out += buf;
            } else {
                out += ch;
            }
        }
    }
    out += '"';
    return out;
}

bool isValidSegment(std::string_view s) {
    if (s.empty())
        return false;
    auto alpha = [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    };
    if (!alpha(s[0]))
        return false;
    for (const char c : s)
        if (!alpha(c) && !isDigit(c) && c != '-')
            return false;
    return true;
}

bool isValidPath(std::string_view s) {
    std::size_t start = 0;
    while (true) {
        const auto dot = s.find('.', start);
        if (!isValidSegment(s.substr(start, dot == std::string_view::npos ? dot : dot - start)))
            return false;
        if (dot == std::string_view::npos)
            return true;
        start = dot + 1;
    }
}

} // namespace plf
} // namespace te
