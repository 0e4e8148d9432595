#include <thirdeye/core/Error.hpp>
#include <thirdeye/ui/ParameterPanel.hpp>

namespace te {

namespace {

bool under(const std::string& path, const std::string& group) {
    return path == group ||
           (path.size() > group.size() && path.compare(0, group.size(), group) == 0 &&
            path[group.size()] == '.');
}

} // namespace

ParameterPanel::ParameterPanel(Schema schema, ParameterList values,
                               std::vector<std::string> liveGroups,
                               std::vector<std::string> restartGroups)
    : m_schema(std::move(schema)), m_values(std::move(values)) {
    auto addGroups = [&](const std::vector<std::string>& groups, bool restart) {
        for (const auto& g : groups) {
            m_groups.push_back(g);
            for (const ParamSpec& p : m_schema.params())
                if (under(p.path, g) && m_values.has(p.path))
                    m_entries.push_back({&p, g, restart});
        }
    };
    addGroups(liveGroups, false);
    addGroups(restartGroups, true);
}

std::optional<std::string> ParameterPanel::set(std::string_view path, const Value& value) {
    const PanelEntry* entry = nullptr;
    for (const auto& e : m_entries)
        if (e.spec->path == path)
            entry = &e;
    if (!entry)
        return "'" + std::string(path) + "' is not a parameter of this panel";
    // The Schema's own rules, through a one-key list: the same messages as
    // a .plf file would get.
    ParameterList one;
    one.set(path, value, {"panel", 0, 0});
    try {
        m_schema.validate(one);
    } catch (const Error& e) {
        return std::string(e.what());
    }
    if (m_values.value(path) == value)
        return std::nullopt;
    m_values.set(path, value, {"panel", 0, 0});
    ++m_revision;
    if (entry->restart)
        m_restartPending = true;
    return std::nullopt;
}

ParameterList ParameterPanel::snapshot() const {
    ParameterList out;
    if (m_values.has("demo") && !m_values.isGroup("demo"))
        out.set("demo", m_values.value("demo"));
    for (const auto& e : m_entries)
        out.set(e.spec->path, m_values.value(e.spec->path));
    return out;
}

void ParameterPanel::save(const std::filesystem::path& file) const {
    snapshot().save(file);
}

} // namespace te
