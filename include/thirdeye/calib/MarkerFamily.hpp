// MarkerFamily moved to markers/ (one table of marker families for the
// tracker, the schema and the sheets); this header keeps old includes working.
//
//   #include <thirdeye/markers/MarkerFamily.hpp>   // include this instead
#pragma once

#include <thirdeye/markers/MarkerFamily.hpp>
