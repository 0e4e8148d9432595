// The camera model moved to core (one reader of calibration files for the
// tracker and the input sources); this header stays for existing includes.
#pragma once

#include <thirdeye/core/CameraModel.hpp>
