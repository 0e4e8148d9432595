// Schema: the parameters components declare — path, type, default, allowed
// range or values, unit, one-line doc — and what follows from them: defaults
// filled in, values validated, `thirdeye config --defaults` and the Markdown
// reference docs/configuration.md.
//
// Components do not call add() themselves: each Options struct has one
// describe(Binder&, Options&) (config/Binder.hpp) that declares its fields
// here — the struct's defaults are the defaults — and reads them back from a
// validated ParameterList. add() is the primitive underneath:
//
//   s.group("input", "Where frames come from");
//   s.add("input.mode", "synthetic", "Frame source")
//       .oneOf({"camera", "video", "image", "synthetic"});
//   s.add("input.size.width", 1920, "Requested frame width").range(16, 16384).unit("px");
//
// The type of a parameter is the type of its default: `1920` declares an int,
// `30.0` a float (ints are accepted for it), `"x"` a string, `true` a bool, a
// Value::List a list (an empty one through addList). The ParamSpec& that add()
// returns is for chaining; it is invalidated by the next add().
//
// validate() reports, as te::Error, with file:line:column of the offending
// value and its line quoted: an unknown key (with "did you mean 'input.mode'?"
// for near misses), a wrong type (key, expected and found type), a value out
// of range or not among the allowed values (listing them), or a failed custom
// check. Mistakes in the declarations themselves (a path declared twice, a
// default outside its own range) are programmer errors: std::logic_error.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/config/Value.hpp>
#include <vector>

namespace te {

/// One declared parameter: type, default, documentation and rules.
struct ParamSpec {
    std::string path;                       ///< full dotted key ("tracker.aruco.dictionary")
    ValueType type = ValueType::Int;        ///< List for lists
    ValueType elementType = ValueType::Int; ///< element type when type == List
    Value defaultValue;   ///< what applyDefaults() sets; its type is the parameter's
    std::string doc;      ///< one line for the reference and `config --defaults`
    std::string unitName; ///< "px", "deg", ... (empty: none)
    ///@{
    /// Inclusive bounds, for Int and Float (and list elements).
    std::optional<double> minValue, maxValue;
    ///@} ///< inclusive, for Int and Float (and list elements)
    std::vector<std::string> choices; ///< allowed values for String (and list elements)
    /// Extra check: returns an error text (e.g. "must be a power of two") or nullopt.
    std::function<std::optional<std::string>(const Value&)> check;
    std::string checkDoc; ///< how the check reads in the docs

    /// Allows lo..hi (inclusive).
    ParamSpec& range(double lo, double hi) {
        minValue = lo;
        maxValue = hi;
        return *this;
    }
    /// Allows lo and above.
    ParamSpec& atLeast(double lo) {
        minValue = lo;
        return *this;
    }
    /// Allows only these strings.
    ParamSpec& oneOf(std::vector<std::string> values) {
        choices = std::move(values);
        return *this;
    }
    /// Sets the unit shown with the value.
    ParamSpec& unit(std::string u) {
        unitName = std::move(u);
        return *this;
    }
    /// Adds `fn` as the extra check, described as `description` in the docs.
    ParamSpec& validate(std::function<std::optional<std::string>(const Value&)> fn,
                        std::string description) {
        check = std::move(fn);
        checkDoc = std::move(description);
        return *this;
    }
};

/// Every parameter a program accepts (see the top of this file).
class Schema {
public:
    /// Declares a parameter; its type is the default's type. A list default
    /// fixes the element type from its first element; pass `elementType`
    /// for an empty list default.
    ParamSpec& add(std::string path, Value defaultValue, std::string doc);
    /// Declares a list parameter whose elements are `elementType` (so the
    /// default may be empty).
    ParamSpec& addList(std::string path, ValueType elementType, Value::List defaultValue,
                       std::string doc);
    /// Documents a group (shown as a heading in the reference).
    void group(std::string path, std::string doc);
    /// Declares that any key under `path` is accepted without a spec (for
    /// user data such as a demo's own free-form settings).
    void allowAnyUnder(std::string path);

    const ParamSpec* find(std::string_view path) const; ///< null when not declared
    /// Every parameter, in declaration order.
    const std::vector<ParamSpec>& params() const { return m_params; }
    /// Documented groups (path, doc) in declaration order.
    const std::vector<std::pair<std::string, std::string>>& groups() const { return m_groups; }
    /// Paths given to allowAnyUnder().
    const std::vector<std::string>& openGroups() const { return m_open; }
    /// Adds `other`'s parameters, groups and open groups (a path declared in
    /// both is a std::logic_error).
    void merge(const Schema& other);

    /// Adds every declared parameter missing from `pl` with its default.
    void applyDefaults(ParameterList& pl) const;
    /// Throws te::Error for the first problem found in `pl` (see above).
    void validate(const ParameterList& pl) const;

    /// Every parameter as commented .plf text (what `config --defaults` prints).
    std::string defaultsText() const;
    /// The Markdown reference (docs/configuration.md).
    std::string markdown() const;

private:
    ParamSpec& insert(ParamSpec spec);

    std::vector<ParamSpec> m_params;
    std::vector<std::pair<std::string, std::string>> m_groups;
    std::vector<std::string> m_open;
};

/// The usual pipeline: files in order, then "--set" overrides, validated
/// against the schema, then defaults filled for everything not given.
ParameterList loadConfiguration(const Schema& schema,
                                const std::vector<std::filesystem::path>& files,
                                const std::vector<std::string>& overrides);

} // namespace te
