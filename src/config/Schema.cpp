// Schema: declarations, defaults and validation. The generated texts
// (defaultsText, markdown) are in SchemaDocs.cpp.
#include "Scalar.hpp"
#include "SchemaRules.hpp"
#include "Suggest.hpp"

#include <stdexcept>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/core/Error.hpp>

namespace te {

namespace {

bool startsWithGroup(std::string_view path, std::string_view group) {
    return path.size() > group.size() && path.substr(0, group.size()) == group &&
           path[group.size()] == '.';
}

} // namespace

ParamSpec& Schema::insert(ParamSpec spec) {
    if (!plf::isValidPath(spec.path))
        throw std::logic_error("Schema: invalid parameter path '" + spec.path + "'");
    for (const auto& p : m_params)
        if (p.path == spec.path || startsWithGroup(p.path, spec.path) ||
            startsWithGroup(spec.path, p.path))
            throw std::logic_error("Schema: parameter '" + spec.path + "' conflicts with '" +
                                   p.path + "' (declared twice, or both a value and a group)");
    m_params.push_back(std::move(spec));
    return m_params.back();
}

ParamSpec& Schema::add(std::string path, Value defaultValue, std::string doc) {
    ParamSpec spec;
    spec.path = std::move(path);
    spec.type = defaultValue.type();
    spec.elementType = spec.type;
    if (defaultValue.isList()) {
        if (defaultValue.asList().empty())
            throw std::logic_error(
                "Schema::add('" + spec.path +
                "'): an empty list default needs addList() for its element type");
        spec.elementType = defaultValue.asList().front().type();
        if (spec.elementType == ValueType::List)
            throw std::logic_error("Schema::add('" + spec.path +
                                   "'): list elements must be scalars");
    }
    spec.defaultValue = std::move(defaultValue);
    spec.doc = std::move(doc);
    return insert(std::move(spec));
}

ParamSpec& Schema::addList(std::string path, ValueType elementType, Value::List defaultValue,
                           std::string doc) {
    if (elementType == ValueType::List || elementType == ValueType::Group)
        throw std::logic_error("Schema::addList('" + path + "'): elements must be scalars");
    ParamSpec spec;
    spec.path = std::move(path);
    spec.type = ValueType::List;
    spec.elementType = elementType;
    spec.defaultValue = Value(std::move(defaultValue));
    spec.doc = std::move(doc);
    return insert(std::move(spec));
}

void Schema::group(std::string path, std::string doc) {
    if (!plf::isValidPath(path))
        throw std::logic_error("Schema::group: invalid path '" + path + "'");
    for (auto& g : m_groups)
        if (g.first == path) {
            g.second = std::move(doc);
            return;
        }
    m_groups.emplace_back(std::move(path), std::move(doc));
}

void Schema::allowAnyUnder(std::string path) {
    if (!plf::isValidPath(path))
        throw std::logic_error("Schema::allowAnyUnder: invalid path '" + path + "'");
    m_open.push_back(std::move(path));
}

const ParamSpec* Schema::find(std::string_view path) const {
    for (const auto& p : m_params)
        if (p.path == path)
            return &p;
    return nullptr;
}

void Schema::merge(const Schema& other) {
    for (const auto& p : other.m_params)
        insert(p);
    for (const auto& g : other.m_groups)
        group(g.first, g.second);
    for (const auto& o : other.m_open)
        allowAnyUnder(o);
}

void Schema::applyDefaults(ParameterList& pl) const {
    schema::checkDefaults(*this);
    for (const auto& p : m_params)
        if (!pl.has(p.path))
            pl.set(p.path, p.defaultValue, {"<default>", 0, 0});
}

namespace {

std::string at(const ParameterList& pl, const SourceLocation& where, const std::string& message) {
    const std::string quoted = pl.excerpt(where);
    return where.str() + ": " + message + (quoted.empty() ? "" : "\n" + quoted);
}

class Validator {
public:
    Validator(const Schema& s, const ParameterList& pl) : m_schema(s), m_pl(pl) {
        for (const auto& p : s.params())
            m_paths.push_back(p.path);
    }

    void group(const std::string& path) {
        for (const auto& name : m_pl.children(path)) {
            const std::string child = path.empty() ? name : path + "." + name;
            if (isOpen(child))
                continue;
            const ParamSpec* spec = m_schema.find(child);
            if (m_pl.isGroup(child)) {
                if (spec)
                    fail(child, "wrong type for '" + child + "': expected " +
                                    schema::typeName(*spec) + ", found a group");
                if (m_pl.children(child).empty() && !isKnownGroup(child))
                    unknown(child);
                group(child);
                continue;
            }
            if (!spec) {
                if (isKnownGroup(child))
                    fail(child, "'" + child + "' is a group of parameters (such as '" +
                                    firstUnder(child) + "'), found " +
                                    toString(m_pl.value(child).type()) + " " +
                                    m_pl.value(child).toPlf());
                unknown(child);
            }
            const auto problem = schema::checkValue(*spec, m_pl.value(child));
            if (problem)
                fail(child, *problem);
        }
    }

private:
    [[noreturn]] void fail(const std::string& path, const std::string& message) const {
        throw Error(at(m_pl, m_pl.locationOf(path), message));
    }

    [[noreturn]] void unknown(const std::string& path) const {
        std::string hint = plf::didYouMean(path, m_paths);
        if (hint.empty())
            hint = " (`thirdeye config --defaults` lists every parameter)";
        fail(path, "unknown parameter '" + path + "'" + hint);
    }

    bool isOpen(const std::string& path) const {
        for (const auto& o : m_schema.openGroups())
            if (path == o || startsWithGroup(path, o))
                return true;
        return false;
    }

    bool isKnownGroup(const std::string& path) const { return !firstUnder(path).empty(); }

    std::string firstUnder(const std::string& path) const {
        for (const auto& p : m_paths)
            if (startsWithGroup(p, path))
                return p;
        for (const auto& g : m_schema.groups())
            if (g.first == path || startsWithGroup(g.first, path))
                return g.first + ".*";
        return {};
    }

    const Schema& m_schema;
    const ParameterList& m_pl;
    std::vector<std::string> m_paths;
};

} // namespace

void Schema::validate(const ParameterList& pl) const {
    Validator(*this, pl).group("");
}

ParameterList loadConfiguration(const Schema& schema,
                                const std::vector<std::filesystem::path>& files,
                                const std::vector<std::string>& overrides) {
    ParameterList pl;
    for (const auto& f : files)
        pl.load(f);
    for (const auto& o : overrides)
        pl.applyOverride(o);
    schema.validate(pl);
    schema.applyDefaults(pl);
    return pl;
}

} // namespace te
