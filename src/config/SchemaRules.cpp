#include "SchemaRules.hpp"

#include "Scalar.hpp"
#include "Suggest.hpp"

#include <stdexcept>

namespace te::schema {

std::string typeName(const ParamSpec& spec) {
    if (spec.type == ValueType::List)
        return std::string("list of ") + toString(spec.elementType);
    return toString(spec.type);
}

namespace {

bool typeMatches(ValueType declared, const Value& v) {
    if (declared == ValueType::Float)
        return v.type() == ValueType::Float || v.type() == ValueType::Int;
    return v.type() == declared;
}

std::string shown(const Value& v) {
    std::string text = v.toPlf();
    if (text.size() > 60)
        text = text.substr(0, 57) + "...";
    return text;
}

std::string rangeText(const ParamSpec& spec) {
    const std::string unit = spec.unitName.empty() ? "" : " " + spec.unitName;
    if (spec.minValue && spec.maxValue)
        return "between " + plf::formatNumber(*spec.minValue) + " and " +
               plf::formatNumber(*spec.maxValue) + unit;
    if (spec.minValue)
        return "at least " + plf::formatNumber(*spec.minValue) + unit;
    return "at most " + plf::formatNumber(*spec.maxValue) + unit;
}

std::string choicesText(const ParamSpec& spec) {
    std::string out;
    for (std::size_t i = 0; i < spec.choices.size(); ++i)
        out += (i ? ", " : "") + spec.choices[i];
    return out;
}

// One scalar against the element rules; `what` names it in the message.
std::optional<std::string> checkScalar(const ParamSpec& spec, ValueType declared, const Value& v,
                                       const std::string& what) {
    if (!typeMatches(declared, v)) {
        std::string msg = "wrong type for " + what + ": expected " + toString(declared) +
                          ", found " + toString(v.type()) + " " + shown(v);
        if (declared == ValueType::String && !v.isList())
            msg += " (write \"" + shown(v) + "\" in quotes for a string)";
        return msg;
    }
    if ((declared == ValueType::Int || declared == ValueType::Float) &&
        (spec.minValue || spec.maxValue)) {
        const double d = v.type() == ValueType::Int ? static_cast<double>(v.asInt()) : v.asFloat();
        if ((spec.minValue && d < *spec.minValue) || (spec.maxValue && d > *spec.maxValue))
            return "value " + shown(v) + " of " + what + " is out of range: must be " +
                   rangeText(spec);
    }
    if (declared == ValueType::String && !spec.choices.empty()) {
        bool found = false;
        for (const auto& c : spec.choices)
            found = found || c == v.asString();
        if (!found)
            return "value " + shown(v) + " of " + what +
                   " is not one of the allowed values: " + choicesText(spec) +
                   plf::didYouMean(v.asString(), spec.choices);
    }
    return std::nullopt;
}

} // namespace

std::optional<std::string> checkValue(const ParamSpec& spec, const Value& v) {
    const std::string key = "'" + spec.path + "'";
    if (spec.type != ValueType::List) {
        if (v.isList())
            return "wrong type for " + key + ": expected " + toString(spec.type) + ", found list " +
                   shown(v);
        if (auto problem = checkScalar(spec, spec.type, v, key))
            return problem;
    } else if (v.isList()) {
        const auto& list = v.asList();
        for (std::size_t i = 0; i < list.size(); ++i) {
            const std::string what = "element " + std::to_string(i + 1) + " of " + key;
            if (list[i].isList())
                return "wrong type for " + what + ": expected " + toString(spec.elementType) +
                       ", found list " + shown(list[i]);
            if (auto problem = checkScalar(spec, spec.elementType, list[i], what))
                return problem;
        }
    } else if (auto problem = checkScalar(spec, spec.elementType, v, key)) {
        return problem; // a single value stands for a one-element list
    }
    if (spec.check) {
        if (auto problem = spec.check(v))
            return "invalid value " + shown(v) + " for " + key + ": " + *problem;
    }
    return std::nullopt;
}

void checkDefaults(const Schema& schema) {
    for (const auto& p : schema.params())
        if (auto problem = checkValue(p, p.defaultValue))
            throw std::logic_error("Schema: the default of '" + p.path +
                                   "' breaks its own rules: " + *problem);
}

std::string allowedText(const ParamSpec& spec, bool code) {
    auto q = [&](const std::string& s) { return code ? "`" + s + "`" : s; };
    std::string out;
    if (spec.minValue && spec.maxValue)
        out = plf::formatNumber(*spec.minValue) + " to " + plf::formatNumber(*spec.maxValue);
    else if (spec.minValue)
        out = "at least " + plf::formatNumber(*spec.minValue);
    else if (spec.maxValue)
        out = "at most " + plf::formatNumber(*spec.maxValue);
    if (!spec.choices.empty()) {
        out += out.empty() ? "one of: " : "; one of: ";
        for (std::size_t i = 0; i < spec.choices.size(); ++i)
            out += (i ? ", " : "") + q(spec.choices[i]);
    }
    if (!spec.checkDoc.empty())
        out += (out.empty() ? "" : "; ") + spec.checkDoc;
    return out;
}

} // namespace te::schema
