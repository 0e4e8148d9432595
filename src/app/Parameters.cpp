#include <thirdeye/app/AppOptions.hpp>
#include <thirdeye/app/Parameters.hpp>
#include <thirdeye/effects/EffectsOptions.hpp>
#include <thirdeye/input/InputOptions.hpp>
#include <thirdeye/render/RenderOptions.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>

// One line per component: each module declares its own group.
// (Add the include and the call when a module gains parameters.)

namespace te {

Schema frameworkSchema() {
    Schema s;
    declareAppParameters(s);
    declareInputParameters(s);
    declareRenderParameters(s);
    declareTrackerParameters(s);
    declareEffectsParameters(s);
    return s;
}

} // namespace te
