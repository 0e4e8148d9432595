// How a `thirdeye` subcommand plugs into the CLI: a file Cmd<Name>.cpp defines
// add<Name>Command(), which adds its CLI11 subcommand and returns what to run
// when it was chosen. `run` returns the exit code; a te::Error it throws is
// printed as "thirdeye <name>: error: <message>" with exit code 1.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace te::cli {

struct Command {
    CLI::App* app = nullptr;
    std::function<int()> run;
};

} // namespace te::cli
