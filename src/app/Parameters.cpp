#include <thirdeye/app/Parameters.hpp>

// One line per component: each module declares its own group.
// (Add the include and the call when a module gains parameters.)

namespace te {

Schema frameworkSchema() {
    Schema s;
    s.add("windowtitle", "ThirdEye", "Title of the window (thesis Program 3)");
    return s;
}

} // namespace te
