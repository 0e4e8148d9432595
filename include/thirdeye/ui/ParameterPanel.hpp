// ParameterPanel: the model behind the live tuning panel (te::TuningPanel)
// — which parameters it shows, their current values, one-value edits
// checked against the Schema's rules, and saving the shown values as a
// .plf file. No GUI and no GL here, so it is tested headless.
//
// Groups are given by path prefix ("shadow", "tracker.aruco"); `restart`
// groups are shown and saved but only take effect when the program starts
// again (the tracker, whose detector is built once).
//
//   te::ParameterPanel panel(schema, config, {"shadow", "light"}, {"tracker"});
//   if (auto problem = panel.set("shadow.mapsize", te::Value(1000)))
//       show(*problem);                 // "... must be a power of two: 512, 1024, 2048 or 4096"
//   if (panel.revision() != seen) options = te::effectsOptions(panel.values());
//   panel.save("tuned.plf");            // atomic (ParameterList::save)
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/config/Schema.hpp>
#include <vector>

namespace te {

/// One parameter the panel shows.
struct PanelEntry {
    const ParamSpec* spec = nullptr; ///< owned by the panel's schema copy
    std::string group;               ///< the shown group it belongs to
    bool restart = false;            ///< takes effect at the next start only
};

/// The tuning panel's model, GL-free: which parameters it shows, their
/// values, and checked edits (see the top of this file).
class ParameterPanel {
public:
    /// `values` must be validated against `schema` with defaults applied
    /// (what te::App::config() is).
    ParameterPanel(Schema schema, ParameterList values, std::vector<std::string> liveGroups,
                   std::vector<std::string> restartGroups = {});
    // Entries point into the panel's own schema: it stays where it was made.
    ParameterPanel(const ParameterPanel&) = delete;
    ParameterPanel& operator=(const ParameterPanel&) = delete;

    const std::vector<PanelEntry>& entries() const { return m_entries; } ///< in display order
    const std::vector<std::string>& groups() const { return m_groups; }  ///< shown groups, in order
    const ParameterList& values() const { return m_values; }             ///< every current value
    const Schema& schema() const { return m_schema; }                    ///< the panel's copy
    /// The current value at `path` (throws te::Error when there is none).
    const Value& value(std::string_view path) const { return m_values.value(path); }

    /// Sets one shown parameter; returns the Schema's complaint (naming the
    /// key and what is allowed) and keeps the old value when it is not valid.
    std::optional<std::string> set(std::string_view path, const Value& value);
    /// Counts accepted changes: compare with a remembered count to know
    /// when to re-read options.
    std::uint64_t revision() const { return m_revision; }
    /// True when a restart group changed since construction.
    bool restartPending() const { return m_restartPending; }

    /// The shown parameters (and the `demo` key, when known) as a list.
    ParameterList snapshot() const;
    /// Writes snapshot() to `file` atomically; throws te::Error naming it.
    void save(const std::filesystem::path& file) const;

private:
    Schema m_schema;
    ParameterList m_values;
    std::vector<std::string> m_groups;
    std::vector<PanelEntry> m_entries;
    std::uint64_t m_revision = 0;
    bool m_restartPending = false;
};

} // namespace te
