// The configuration schema of the whole framework: every component's
// parameters in one Schema. Applications start from it (adding their own),
// `thirdeye config --defaults` prints it and docs/configuration.md is
// generated from it.
#pragma once

#include <thirdeye/config/Schema.hpp>

namespace te {

/// Every framework component's parameters.
Schema frameworkSchema();

} // namespace te
