// thirdeye config: the configuration from the command line.
//   thirdeye config --defaults               every parameter, default and doc, as .plf
//   thirdeye config --markdown               the reference (docs/configuration.md)
//   thirdeye config check a.plf b.plf --set input.mode=video
//                                            merge, validate, print the result
#include "Command.hpp"

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <Demos.hpp>
#include <thirdeye/app/Parameters.hpp>
#include <thirdeye/config/Schema.hpp>
#include <vector>

namespace te::cli {

namespace {

struct ConfigArgs {
    bool defaults = false;
    bool markdown = false;
    std::vector<std::string> files;
    std::vector<std::string> overrides;
};

} // namespace

Command addConfigCommand(CLI::App& app) {
    auto args = std::make_shared<ConfigArgs>();
    CLI::App* cmd = app.add_subcommand(
        "config", "Print the configuration defaults or reference, or check .plf files");
    auto* defaults =
        cmd->add_flag("--defaults", args->defaults,
                      "Print every parameter with its default and doc (valid .plf, ready to copy)");
    auto* markdown = cmd->add_flag(
        "--markdown", args->markdown,
        "Print the Markdown parameter reference (make docs writes it to docs/configuration.md)");
    defaults->excludes(markdown);

    CLI::App* check = cmd->add_subcommand(
        "check", "Validate .plf files against the schema (merged in order, later wins, then "
                 "--set) and print the merged configuration with defaults filled in");
    check->add_option("files", args->files, "Configuration files (.plf)");
    check
        ->add_option("--set", args->overrides,
                     "Override a parameter after the files: path=value, e.g. --set "
                     "input.mode=video (repeatable)")
        ->type_name("PATH=VALUE")
        ->allow_extra_args(false);
    cmd->require_subcommand(0, 1);

    return {cmd, [cmd, check, args]() -> int {
                const Schema schema = demos::documentedSchema();
                if (args->defaults) {
                    std::cout << schema.defaultsText();
                    return 0;
                }
                if (args->markdown) {
                    std::cout << schema.markdown();
                    return 0;
                }
                if (check->parsed()) {
                    const std::vector<std::filesystem::path> files(args->files.begin(),
                                                                   args->files.end());
                    const ParameterList pl = loadConfiguration(schema, files, args->overrides);
                    std::cout << "# Valid: ";
                    if (files.empty())
                        std::cout << "(no files)";
                    for (std::size_t i = 0; i < files.size(); ++i)
                        std::cout << (i ? ", " : "") << files[i].string();
                    if (!args->overrides.empty())
                        std::cout << " + " << args->overrides.size() << " --set";
                    std::cout << ". Merged configuration, each value with its origin:\n";
                    pl.printAll(std::cout);
                    return 0;
                }
                std::cerr << cmd->help();
                return 1;
            }};
}

} // namespace te::cli
