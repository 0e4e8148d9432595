#include <thirdeye/app/AppOptions.hpp>
#include <thirdeye/app/Parameters.hpp>
#include <thirdeye/input/InputOptions.hpp>
#include <thirdeye/render/RenderOptions.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>

// One line per component the App itself runs: each declares its own group.
// Feature modules (effects) are not here: the demos that use them declare
// their keys (App::declareParameters), so the app layer does not depend on
// them.

namespace te {

Schema frameworkSchema() {
    Schema s;
    declareAppParameters(s);
    declareInputParameters(s);
    declareRenderParameters(s);
    declareTrackerParameters(s);
    return s;
}

} // namespace te
