// Binder: the non-template parts (paths, groups, declaring one parameter).
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/config/NumberText.hpp>

namespace te {

double shortestDouble(float v) {
    double d = v;
    parseDouble(shortestText(v), d); // always reads: the text is a finite number
    return d;
}

std::string Binder::path(std::string_view name) const {
    if (m_prefix.empty())
        return std::string(name);
    if (name.empty())
        return m_prefix;
    return m_prefix + "." + std::string(name);
}

Binder Binder::scope(std::string_view name) const {
    Binder b = *this;
    b.m_prefix = path(name);
    return b;
}

Binder Binder::group(std::string_view name, std::string doc) const {
    Binder b = scope(name);
    b.document(std::move(doc));
    return b;
}

void Binder::document(std::string doc) const {
    if (m_mode == Mode::Declare)
        m_schema->group(m_prefix, std::move(doc));
}

std::string Binder::where(std::string_view name) const {
    const std::string key = path(name);
    if (m_mode == Mode::Read && m_list->has(key)) {
        const SourceLocation at = m_list->locationOf(key);
        if (!at.file.empty() && at.file != "<default>")
            return at.str() + ": " + key;
    }
    return key;
}

ParamSpec& Binder::declare(const std::string& path, ValueType type, ValueType elementType,
                           Value defaultValue, std::string doc) const {
    if (type == ValueType::List)
        return m_schema->addList(path, elementType, defaultValue.asList(), std::move(doc));
    return m_schema->add(path, std::move(defaultValue), std::move(doc));
}

} // namespace te
