#include <gtest/gtest.h>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/core/Error.hpp>
