// ParameterList: the configuration tree of a ThirdEye application, read from
// .plf files (thesis §5.2.3), command-line overrides and code.
//
// A tree of groups and values addressed by dotted paths ("input.size.width").
// Every node remembers where it was written (file:line:column) so that errors
// found later — a wrong type, a value out of range, an unknown key — can point
// at the line. Loading a second file merges it over the first: later wins,
// new keys are added.
//
//   te::ParameterList pl("config01.plf");
//   int width = pl.get<int>("screen.width");
//   pl.set("vsync", true);                // added: vsync was not in the list
//   pl.set("screen.isfullscreen", true);  // updated
//   pl.applyOverride("input.mode=video"); // what --set does
//
// get<T> supports int, std::int64_t, float, double, bool, std::string and
// std::vector of those. An integer is accepted where a floating-point value is
// asked for (never the reverse); a single value is accepted where a vector is
// asked for. Anything else throws te::Error naming the key, the expected and
// the found type, and where the value was written.
//
// Errors are te::Error with complete messages ("file:line:column: what", then
// the line quoted with a caret). Within one text a value may be set only once
// (a group may be reopened); a later file or set() may replace values but
// never turn a group into a value or back. The syntax is in
// docs/config-format.md; the grammar in src/config/Parser.hpp.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <thirdeye/config/Value.hpp>
#include <vector>

namespace te {

/// A tree of configuration values (see the top of this file).
class ParameterList {
public:
    ParameterList(); ///< empty
    /// Loads `file`; throws te::Error (path and OS reason, or file:line:col).
    explicit ParameterList(const std::filesystem::path& file);
    ///@{
    /// Copies or moves the tree and the source texts errors quote.
    ParameterList(const ParameterList& other);
    ParameterList& operator=(const ParameterList& other);
    ParameterList(ParameterList&&) noexcept;
    ParameterList& operator=(ParameterList&&) noexcept;
    ///@}
    ~ParameterList();

    /// Parses .plf text; `name` stands for the file in error messages.
    static ParameterList fromString(std::string_view text, std::string_view name = "<string>");

    /// Parses `file` and merges it over this list (later wins).
    void load(const std::filesystem::path& file);
    /// Same for text; `name` stands for the file in error messages.
    void loadString(std::string_view text, std::string_view name = "<string>");
    /// Merges another tree over this one (later wins).
    void merge(const ParameterList& other);

    /// Applies "path=value" (the value in .plf syntax, e.g. "a.jpg, b.png");
    /// errors name "--set <assignment>".
    void applyOverride(std::string_view assignment);

    bool has(std::string_view path) const; ///< a value or group is at `path`
    /// True when `path` names a group.
    bool isGroup(std::string_view path) const;
    /// Type of the node at path; throws when missing.
    ValueType typeOf(std::string_view path) const;
    /// Where the node at path was written (the start of its name); throws
    /// when missing.
    SourceLocation locationOf(std::string_view path) const;
    /// The source line at `where` with a caret under the column, as error
    /// messages show it; empty when the text is not known (code, --set).
    std::string excerpt(const SourceLocation& where) const;
    /// The raw value at path; throws when missing or a group.
    const Value& value(std::string_view path) const;

    /// The value at `path` as T (int, std::int64_t, float, double, bool,
    /// std::string or a std::vector of them; an int converts to a float);
    /// throws te::Error naming the path and its location when missing or of
    /// another type.
    template <class T>
    T get(std::string_view path) const;
    /// The same, or `fallback` when nothing is at `path`.
    template <class T>
    T get(std::string_view path, const T& fallback) const {
        return has(path) ? get<T>(path) : fallback;
    }

    /// Sets a value, adding missing groups; `where` records its origin.
    void set(std::string_view path, Value value, SourceLocation where = {"<code>", 0, 0});
    /// Removes a key or group; returns whether it existed.
    bool remove(std::string_view path);

    /// Every value's full dotted path, in file order.
    std::vector<std::string> keys() const;
    /// Direct children of a group ("" for the root), in file order.
    std::vector<std::string> children(std::string_view group) const;

    /// The whole tree as valid .plf text that parses back to an equal tree.
    std::string toPlf() const;
    void printAll(std::ostream& os) const; ///< writes toPlf() to `os`
    /// Writes toPlf() to `file` through a temporary file renamed into place,
    /// so a failure never leaves a half-written file.
    void save(const std::filesystem::path& file) const;

    /// Equal trees: same paths, same values, same order is not required.
    bool operator==(const ParameterList& other) const;

    struct Node; ///< defined in the implementation
private:
    Node& root();
    const Node& root() const;
    void mergeTree(const Node& tree);

    std::unique_ptr<Node> m_root; ///< null only after a move
    // Text of every loaded file by name, to quote lines in later errors.
    std::map<std::string, std::shared_ptr<const std::string>, std::less<>> m_sources;
};

///@{
/// ParameterList::get for one supported type, explicitly instantiated in the implementation.
template <>
int ParameterList::get<int>(std::string_view) const;
template <>
std::int64_t ParameterList::get<std::int64_t>(std::string_view) const;
template <>
float ParameterList::get<float>(std::string_view) const;
template <>
double ParameterList::get<double>(std::string_view) const;
template <>
bool ParameterList::get<bool>(std::string_view) const;
template <>
std::string ParameterList::get<std::string>(std::string_view) const;
template <>
std::vector<int> ParameterList::get<std::vector<int>>(std::string_view) const;
template <>
std::vector<std::int64_t> ParameterList::get<std::vector<std::int64_t>>(std::string_view) const;
template <>
std::vector<float> ParameterList::get<std::vector<float>>(std::string_view) const;
template <>
std::vector<double> ParameterList::get<std::vector<double>>(std::string_view) const;
template <>
std::vector<bool> ParameterList::get<std::vector<bool>>(std::string_view) const;
template <>
std::vector<std::string> ParameterList::get<std::vector<std::string>>(std::string_view) const;

///@}
} // namespace te
