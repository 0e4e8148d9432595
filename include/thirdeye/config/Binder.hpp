// Binder: each parameter written once. One `describe(Binder&, XOptions&)`
// per options struct names every field with its key, doc, range and unit;
// run with a declaring Binder it adds them to a Schema (the struct's current
// value — its default — is the schema's default), with a reading Binder it
// fills the struct from a validated ParameterList, with a writing Binder it
// stores the struct back into a list. OpenCV's readWrite(DetectorParameters&,
// FileNode*, FileStorage*) is the model.
//
//   void describe(te::Binder& b, RenderOptions& o) {
//       auto r = b.group("render", "How virtual content and the camera image are drawn");
//       r.field("width", &o.width, "Render target width").range(0, 16384).unit("px");
//       r.field("fit", &o.fit, "How the image fits");   // an enum: oneOf from EnumNames
//       if (r.reading() && o.width < 0) throw te::Error(r.where("width") + "...");
//   }
//
//   te::Schema s;  te::declareOptions<RenderOptions>(s);
//   auto o = te::readOptions<RenderOptions>(pl);              // pl validated against s
//   auto p = te::optionsFrom<RenderOptions>({"render.width=640"});   // tests, benchmarks
//
// Field types: bool, int, std::int64_t, std::uint64_t (declared as int),
// double, float (declared as its shortest decimal, so 0.67f reads 0.67),
// std::string, std::filesystem::path, std::vector of int/double/float/string,
// and every enum with an EnumNames<E> table (declared as a string with the
// table's names as its allowed values). Other types: specialise
// te::BindTraits<T> (see the built-in ones below).
//
// The FieldSpec modifiers (range, atLeast, unit, oneOf, validate) only act
// when declaring. When reading, a key missing from the list leaves the field
// as it is (its default); a wrong type or an unknown enum name throws
// te::Error naming the key and where it was written.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/config/Value.hpp>
#include <thirdeye/core/EnumNames.hpp>
#include <type_traits>
#include <vector>

namespace te {

/// `v`'s shortest decimal form as a double (0.67f -> 0.67, not
/// 0.6700000166893005), as floats are declared and stored.
double shortestDouble(float v);

/// How a field type maps to a parameter. A specialisation provides:
///   static constexpr ValueType type;        // Int, Float, Bool, String or List
///   static constexpr ValueType elementType; // for lists (else anything)
///   static Value toValue(const T&);
///   static T read(const ParameterList&, std::string_view path);
/// and optionally `static std::vector<std::string> choices();` (allowed values).
template <class T, class Enable = void>
struct BindTraits;

template <class T, ValueType Type, ValueType Element = Type>
struct ScalarBindTraits {
    static constexpr ValueType type = Type;
    static constexpr ValueType elementType = Element;
    static Value toValue(const T& v) { return Value(v); }
    static T read(const ParameterList& pl, std::string_view path) { return pl.get<T>(path); }
};

template <>
struct BindTraits<bool> : ScalarBindTraits<bool, ValueType::Bool> {};
template <>
struct BindTraits<int> : ScalarBindTraits<int, ValueType::Int> {};
template <>
struct BindTraits<std::int64_t> : ScalarBindTraits<std::int64_t, ValueType::Int> {};
template <>
struct BindTraits<double> : ScalarBindTraits<double, ValueType::Float> {};
template <>
struct BindTraits<std::string> : ScalarBindTraits<std::string, ValueType::String> {};

template <>
struct BindTraits<std::uint64_t> {
    static constexpr ValueType type = ValueType::Int, elementType = ValueType::Int;
    static Value toValue(std::uint64_t v) { return Value(static_cast<std::int64_t>(v)); }
    static std::uint64_t read(const ParameterList& pl, std::string_view path) {
        return static_cast<std::uint64_t>(pl.get<std::int64_t>(path));
    }
};

template <>
struct BindTraits<float> {
    static constexpr ValueType type = ValueType::Float, elementType = ValueType::Float;
    static Value toValue(float v) { return Value(shortestDouble(v)); }
    static float read(const ParameterList& pl, std::string_view path) {
        return pl.get<float>(path);
    }
};

template <>
struct BindTraits<std::filesystem::path> {
    static constexpr ValueType type = ValueType::String, elementType = ValueType::String;
    static Value toValue(const std::filesystem::path& v) { return Value(v.string()); }
    static std::filesystem::path read(const ParameterList& pl, std::string_view path) {
        return pl.get<std::string>(path);
    }
};

template <class T>
struct BindTraits<std::vector<T>,
                  std::enable_if_t<std::is_same_v<T, int> || std::is_same_v<T, double> ||
                                   std::is_same_v<T, float> || std::is_same_v<T, std::string>>> {
    static constexpr ValueType type = ValueType::List;
    static constexpr ValueType elementType = BindTraits<T>::type;
    static Value toValue(const std::vector<T>& v) {
        Value::List list;
        list.reserve(v.size());
        for (const T& e : v) {
            // Constructed in place: moving temporary Values trips GCC 12's
            // -Wmaybe-uninitialized on std::variant.
            if constexpr (std::is_same_v<T, float>)
                list.emplace_back(shortestDouble(e));
            else
                list.emplace_back(e);
        }
        return Value(std::move(list));
    }
    static std::vector<T> read(const ParameterList& pl, std::string_view path) {
        return pl.get<std::vector<T>>(path);
    }
};

template <NamedEnum E>
struct BindTraits<E> {
    static constexpr ValueType type = ValueType::String, elementType = ValueType::String;
    static Value toValue(E v) { return Value(toString(v)); }
    static E read(const ParameterList& pl, std::string_view path) {
        const std::string name = pl.get<std::string>(path);
        try {
            return fromString<E>(name); // throws listing the valid names
        } catch (const Error& e) {
            throw Error(pl.locationOf(path).str() + ": " + std::string(path) + ": " + e.what());
        }
    }
    static std::vector<std::string> choices() { return names<E>(); }
};

/// What field() returns: the declared parameter's rules, chained. Every
/// modifier is a no-op unless the Binder is declaring. Valid until the next
/// field() of the same Schema.
class FieldSpec {
public:
    /// Rules for `spec`; null (reading, writing): every modifier does nothing.
    explicit FieldSpec(ParamSpec* spec) : m_spec(spec) {}
    /// ParamSpec::range.
    FieldSpec& range(double lo, double hi) {
        if (m_spec)
            m_spec->range(lo, hi);
        return *this;
    }
    /// ParamSpec::atLeast.
    FieldSpec& atLeast(double lo) {
        if (m_spec)
            m_spec->atLeast(lo);
        return *this;
    }
    /// ParamSpec::unit.
    FieldSpec& unit(std::string u) {
        if (m_spec)
            m_spec->unit(std::move(u));
        return *this;
    }
    /// ParamSpec::oneOf.
    FieldSpec& oneOf(std::vector<std::string> values) {
        if (m_spec)
            m_spec->oneOf(std::move(values));
        return *this;
    }
    /// ParamSpec::validate.
    FieldSpec& validate(std::function<std::optional<std::string>(const Value&)> fn,
                        std::string description) {
        if (m_spec)
            m_spec->validate(std::move(fn), std::move(description));
        return *this;
    }

private:
    ParamSpec* m_spec;
};

/// Declares, reads or writes an options struct's fields through one
/// describe() function (see the top of this file).
class Binder {
public:
    /// What field() does: add to a Schema, read from or write to a ParameterList.
    enum class Mode { Declare, Read, Write };

    /// A binder that declares every field in `schema` (its default: the field's value).
    static Binder declaring(Schema& schema) {
        return Binder(Mode::Declare, &schema, nullptr, nullptr);
    }
    /// A binder that reads every field from `pl` (validated, defaults applied).
    static Binder reading(const ParameterList& pl) {
        return Binder(Mode::Read, nullptr, &pl, nullptr);
    }
    /// A binder that writes every field into `pl`.
    static Binder writing(ParameterList& pl) { return Binder(Mode::Write, nullptr, nullptr, &pl); }

    Mode mode() const { return m_mode; }                       ///< what it does
    bool declaring() const { return m_mode == Mode::Declare; } ///< mode() is Declare
    bool reading() const { return m_mode == Mode::Read; }      ///< mode() is Read
    bool writing() const { return m_mode == Mode::Write; }     ///< mode() is Write

    /// The dotted path of the keys' parent ("" at the top level).
    const std::string& prefix() const { return m_prefix; }
    /// The full path of `name` under this binder.
    std::string path(std::string_view name) const;

    /// A binder for the keys under `name` (a dotted path relative to this one).
    Binder scope(std::string_view name) const;
    /// scope(name) with the group documented (shown as a heading in the docs).
    Binder group(std::string_view name, std::string doc) const;
    /// Documents this binder's own group (declaring only).
    void document(std::string doc) const;

    /// Binds `*value` to the key `name`; see the top of this file.
    template <class T>
    FieldSpec field(std::string_view name, T* value, std::string doc) const {
        using Traits = BindTraits<std::remove_cv_t<T>>;
        const std::string key = path(name);
        switch (m_mode) {
        case Mode::Declare: {
            ParamSpec& spec = declare(key, Traits::type, Traits::elementType,
                                      Traits::toValue(*value), std::move(doc));
            if constexpr (requires { Traits::choices(); })
                spec.oneOf(Traits::choices());
            return FieldSpec(&spec);
        }
        case Mode::Read:
            if (m_list->has(key))
                *value = Traits::read(*m_list, key);
            break;
        case Mode::Write:
            m_target->set(key, Traits::toValue(*value));
            break;
        }
        return FieldSpec(nullptr);
    }

    /// The list being read (reading only; null otherwise), for checks that
    /// involve several fields.
    const ParameterList* list() const { return m_mode == Mode::Read ? m_list : nullptr; }
    /// "file:line:column: <path>" of key `name` when reading a list that has
    /// it, else just the path: the start of an error message about it.
    std::string where(std::string_view name) const;

private:
    Binder(Mode mode, Schema* schema, const ParameterList* list, ParameterList* target)
        : m_mode(mode), m_schema(schema), m_list(list), m_target(target) {}
    ParamSpec& declare(const std::string& path, ValueType type, ValueType elementType,
                       Value defaultValue, std::string doc) const;

    Mode m_mode;
    Schema* m_schema;
    const ParameterList* m_list;
    ParameterList* m_target;
    std::string m_prefix;
};

/// Declares T's parameters (describe() on a default T).
template <class T>
void declareOptions(Schema& schema) {
    T o{};
    Binder b = Binder::declaring(schema);
    describe(b, o);
}

/// T read from `pl` (validated against a schema holding T's declarations;
/// keys missing from it keep T's defaults).
template <class T>
T readOptions(const ParameterList& pl) {
    T o{};
    Binder b = Binder::reading(pl);
    describe(b, o);
    return o;
}

/// Stores every field of `options` into `pl` under its key.
template <class T>
void storeOptions(const T& options, ParameterList& pl) {
    T o = options;
    Binder b = Binder::writing(pl);
    describe(b, o);
}

/// T from its defaults and "key=value" overrides (as --set takes them),
/// validated against T's own declarations: for tests and benchmarks.
/// Throws te::Error for an unknown key or a bad value.
template <class T>
T optionsFrom(const std::vector<std::string>& overrides = {}) {
    Schema schema;
    declareOptions<T>(schema);
    ParameterList pl;
    for (const auto& o : overrides)
        pl.applyOverride(o);
    schema.validate(pl);
    schema.applyDefaults(pl);
    return readOptions<T>(pl);
}

} // namespace te
