// The configuration schema of the framework: the parameters of every
// component te::App runs (screen, app, output, input, render, tracker) in
// one Schema. Applications start from it and add their own and those of the
// feature modules they use in App::declareParameters() (an effects demo calls
// te::declareEffectsParameters). `thirdeye config` documents it together with
// the effects' keys (te::demos::documentedSchema()).
#pragma once

#include <thirdeye/config/Schema.hpp>

namespace te {

/// The parameters of every component te::App runs.
Schema frameworkSchema();

} // namespace te
