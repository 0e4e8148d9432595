#include "Demos.hpp"

#include <algorithm>
#include <thirdeye/app/Parameters.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/effects/EffectsOptions.hpp>

namespace te::demos {

#define TE_DEMO(name) DemoInfo name##Demo();
#include "Demos.inc"
#undef TE_DEMO

std::vector<DemoInfo> all() {
    std::vector<DemoInfo> list;
#define TE_DEMO(name) list.push_back(name##Demo());
#include "Demos.inc"
#undef TE_DEMO
    std::sort(list.begin(), list.end(),
              [](const auto& a, const auto& b) { return a.name < b.name; });
    return list;
}

DemoInfo find(std::string_view name) {
    std::string known;
    for (auto& d : all()) {
        if (d.name == name)
            return d;
        known += (known.empty() ? "" : ", ") + d.name;
    }
    throw Error("demo: unknown demo '" + std::string(name) + "'; known demos: " + known);
}

Schema documentedSchema() {
    Schema s = frameworkSchema();
    declareEffectsParameters(s);
    return s;
}

} // namespace te::demos
