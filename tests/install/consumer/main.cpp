// An outside project using the installed ThirdEye package.
#include <iostream>
#include <thirdeye/app/Parameters.hpp>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/core/Stats.hpp>

int main() {
    te::ParameterList pl = te::ParameterList::fromString("screen = { width = 1280; }", "consumer");
    te::Stats stats;
    stats.add("parse", 1.0);
    const bool ok = pl.get<int>("screen.width") == 1280 && stats.summary().size() == 1 &&
                    !te::frameworkSchema().params().empty();
    std::cout << (ok ? "consumer: ThirdEye package works\n" : "consumer: unexpected values\n");
    return ok ? 0 : 1;
}
