// An outside project using the installed ThirdEye package.
#include <cstring>
#include <iostream>
#include <thirdeye/app/Parameters.hpp>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/core/Stats.hpp>
#include <thirdeye/core/Version.hpp>
#include <thirdeye/render/Mesh.hpp> // std::span: needs the package's C++20

static_assert(THIRDEYE_VERSION_AT_LEAST(0, 1, 0), "THIRDEYE_VERSION_* from project(VERSION)");

int main() {
    te::ParameterList pl = te::ParameterList::fromString("screen = { width = 1280; }", "consumer");
    te::Stats stats;
    stats.add("parse", 1.0);
    const bool ok = pl.get<int>("screen.width") == 1280 && stats.summary().size() == 1 &&
                    !te::frameworkSchema().params().empty() &&
                    std::strcmp(te::versionString, EXPECTED_VERSION) == 0;
    std::cout << (ok ? "consumer: ThirdEye " : "consumer: unexpected values, ThirdEye ")
              << te::versionString << '\n';
    return ok ? 0 : 1;
}
