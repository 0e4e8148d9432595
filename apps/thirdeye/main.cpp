// thirdeye: the command-line front of the framework. Subcommands live in
// Cmd<Name>.cpp files (see Command.hpp); this file only dispatches.
#include "Command.hpp"

#include <iostream>
#include <thirdeye/core/Error.hpp>
#include <vector>

namespace te::cli {
#define TE_COMMAND(name) Command add##name##Command(CLI::App& app);
#include "Commands.inc"
#undef TE_COMMAND
} // namespace te::cli

int main(int argc, char** argv) {
    CLI::App app{"ThirdEye: augmented-reality research framework"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "thirdeye 0.1.0");

    std::vector<te::cli::Command> commands;
#define TE_COMMAND(name) commands.push_back(te::cli::add##name##Command(app));
#include "Commands.inc"
#undef TE_COMMAND

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }

    for (const auto& cmd : commands) {
        if (!cmd.app || !cmd.app->parsed())
            continue;
        try {
            return cmd.run();
        } catch (const te::Error& e) {
            std::cerr << "thirdeye " << cmd.app->get_name() << ": error: " << e.what() << '\n';
            return 1;
        } catch (const std::exception& e) {
            std::cerr << "thirdeye " << cmd.app->get_name() << ": internal error: " << e.what()
                      << '\n';
            return 2;
        }
    }
    return 0;
}
