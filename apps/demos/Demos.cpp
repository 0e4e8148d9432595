#include "Demos.hpp"

#include <algorithm>
#include <cstdlib>
#include <thirdeye/app/Parameters.hpp>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/effects/EffectsOptions.hpp>

namespace te::demos {

#define TE_DEMO(name) DemoInfo name##Demo();
#include "Demos.inc"
#undef TE_DEMO

std::vector<DemoInfo> all() {
    std::vector<DemoInfo> list;
#define TE_DEMO(name) list.push_back(name##Demo());
#include "Demos.inc"
#undef TE_DEMO
    std::sort(list.begin(), list.end(),
              [](const auto& a, const auto& b) { return a.name < b.name; });
    return list;
}

DemoInfo find(std::string_view name) {
    std::string known;
    for (auto& d : all()) {
        if (d.name == name)
            return d;
        known += (known.empty() ? "" : ", ") + d.name;
    }
    throw Error("demo: unknown demo '" + std::string(name) + "'; known demos: " + known);
}

Schema documentedSchema() {
    Schema s = frameworkSchema();
    declareEffectsParameters(s);
    return s;
}

Schema schemaOf(std::string_view name) {
    return find(name).create()->declaredSchema();
}

std::string demoNamedIn(const std::vector<std::filesystem::path>& files,
                        const std::vector<std::string>& overrides) {
    ParameterList raw;
    for (const auto& f : files)
        raw.load(f);
    for (const auto& o : overrides)
        raw.applyOverride(o);
    const Schema framework = frameworkSchema();
    const std::string fallback = framework.find("demo")->defaultValue.asString();
    return raw.has("demo") && !raw.isGroup("demo") ? raw.get<std::string>("demo", fallback)
                                                   : fallback;
}

std::filesystem::path findConfig(const std::string& arg) {
    namespace fs = std::filesystem;
    const fs::path given(arg);
    std::error_code ec;
    if (fs::is_regular_file(given, ec) || given.has_parent_path() ||
        (given.has_extension() && given.extension() != ".plf"))
        return given;
    const fs::path file = given.stem().string() + ".plf";
    std::vector<fs::path> dirs;
    if (const char* env = std::getenv("THIRDEYE_CONFIGS"))
        dirs.emplace_back(env);
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec)
        dirs.push_back(exe.parent_path().parent_path() / "share" / "thirdeye" / "configs");
    dirs.emplace_back(fs::path(THIRDEYE_SOURCE_CONFIGS));
    for (const auto& dir : dirs)
        if (fs::is_regular_file(dir / file, ec))
            return dir / file;
    return given;
}

namespace {

// The parameters, groups and open groups of `full` that `base` lacks.
Schema without(const Schema& full, const Schema& base) {
    Schema out;
    for (const ParamSpec& p : full.params()) {
        if (base.find(p.path))
            continue;
        ParamSpec& copy = p.type == ValueType::List
                              ? out.addList(p.path, p.elementType, p.defaultValue.asList(), p.doc)
                              : out.add(p.path, p.defaultValue, p.doc);
        copy = p;
    }
    auto inBase = [&](const std::string& path) {
        for (const auto& g : base.groups())
            if (g.first == path)
                return true;
        return false;
    };
    for (const auto& [path, doc] : full.groups())
        if (!inBase(path))
            out.group(path, doc);
    for (const auto& o : full.openGroups())
        if (std::find(base.openGroups().begin(), base.openGroups().end(), o) ==
            base.openGroups().end())
            out.allowAnyUnder(o);
    return out;
}

// The top-level names of `s`'s parameters, in declaration order.
std::vector<std::string> topLevelGroups(const Schema& s) {
    std::vector<std::string> out;
    for (const ParamSpec& p : s.params()) {
        const auto dot = p.path.find('.');
        if (dot == std::string::npos)
            continue;
        const std::string top = p.path.substr(0, dot);
        if (std::find(out.begin(), out.end(), top) == out.end())
            out.push_back(top);
    }
    return out;
}

} // namespace

std::string referenceMarkdown() {
    const Schema documented = documentedSchema();
    const std::vector<std::string> effectsGroups =
        topLevelGroups(without(documented, frameworkSchema()));
    std::string out = documented.markdown();
    out += "\n## Demo keys\n\n"
           "`thirdeye run` and `thirdeye config check` validate a file against the schema of\n"
           "the demo it names (`demo = shadow;`, or `--demo shadow`): the framework's keys\n"
           "above, the effects' groups the demo uses, and the demo's own keys below (each\n"
           "with that demo's defaults). `thirdeye config --defaults --demo NAME` prints them\n"
           "all.\n";
    for (const DemoInfo& info : all()) {
        const Schema full = info.create()->declaredSchema();
        out += "\n## Demo `" + info.name + "`\n\n" + info.description + ".\n";
        std::string uses;
        for (const auto& top : effectsGroups) {
            bool used = false;
            for (const ParamSpec& p : full.params())
                used = used || p.path.rfind(top + ".", 0) == 0;
            if (used)
                uses += (uses.empty() ? "" : ", ") + std::string("`") + top + "`";
        }
        if (!uses.empty())
            out += "\nAccepts the effects' groups " + uses + " (above).\n";
        const Schema own = without(full, documented);
        if (own.params().empty()) {
            out += "\nNo keys of its own.\n";
            continue;
        }
        // The demo's own reference without its title, sections one level down.
        std::string text = own.markdown();
        text = text.substr(text.find("\n## "));
        for (std::size_t at = 0; (at = text.find("\n## ", at)) != std::string::npos; at += 5)
            text.replace(at, 4, "\n### ");
        out += text;
    }
    return out;
}

} // namespace te::demos
