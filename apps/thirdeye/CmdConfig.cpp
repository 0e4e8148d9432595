// thirdeye config: the configuration from the command line.
//   thirdeye config --defaults [--demo NAME] every parameter, default and doc, as .plf
//   thirdeye config --markdown [--demo NAME] the reference (docs/configuration.md)
//   thirdeye config check a.plf b.plf --set input.mode=video
//                                            merge, validate against the schema of the
//                                            demo the files name, print the result
// Without --demo, --defaults and --markdown cover the framework and the
// effects (and --markdown every demo's own keys); with it, that demo's schema.
#include "Command.hpp"

#include <Demos.hpp>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <thirdeye/app/Parameters.hpp>
#include <thirdeye/config/Schema.hpp>
#include <vector>

namespace te::cli {

namespace {

struct ConfigArgs {
    bool defaults = false;
    bool markdown = false;
    std::string demo;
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
    cmd->add_option("--demo", args->demo,
                    "Use this demo's schema (its own keys too); `config check` otherwise reads "
                    "the files' `demo` key (`thirdeye run --list-demos`)");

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
    check->add_option("--demo", args->demo,
                      "Validate against this demo's schema instead of the one the files' "
                      "`demo` key names (as `thirdeye run --demo`)");
    cmd->require_subcommand(0, 1);

    return {cmd, [cmd, check, args]() -> int {
                if (args->defaults || args->markdown) {
                    const Schema schema = args->demo.empty() ? demos::documentedSchema()
                                                             : demos::schemaOf(args->demo);
                    if (args->defaults)
                        std::cout << schema.defaultsText();
                    else
                        std::cout << (args->demo.empty() ? demos::referenceMarkdown()
                                                         : schema.markdown());
                    return 0;
                }
                if (check->parsed()) {
                    std::vector<std::filesystem::path> files;
                    for (const auto& f : args->files) // `config check shadow`: its .plf
                        files.push_back(demos::findConfig(f));
                    // The demo decides the schema: the same one `thirdeye run`
                    // would validate these files against.
                    std::vector<std::string> overrides = args->overrides;
                    if (!args->demo.empty())
                        overrides.push_back("demo=" + args->demo);
                    const std::string demo = demos::demoNamedIn(files, overrides);
                    const Schema schema = demos::schemaOf(demo);
                    const ParameterList pl = loadConfiguration(schema, files, overrides);
                    std::cout << "# Valid for demo '" << demo << "': ";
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
