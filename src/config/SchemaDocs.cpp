// Schema::defaultsText and Schema::markdown: the two texts generated from the
// declarations (`thirdeye config --defaults`, docs/configuration.md).
#include "Scalar.hpp"
#include "SchemaRules.hpp"

#include <memory>
#include <thirdeye/config/Schema.hpp>

namespace te {

namespace {

std::string oneLine(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r')
            c = ' ';
    return s;
}

std::string parentOf(const std::string& path) {
    const auto dot = path.rfind('.');
    return dot == std::string::npos ? std::string() : path.substr(0, dot);
}

const std::string* groupDoc(const Schema& s, const std::string& path) {
    for (const auto& g : s.groups())
        if (g.first == path)
            return &g.second;
    return nullptr;
}

// The declarations as a tree, children in declaration order.
struct DocNode {
    std::string name, path;
    const ParamSpec* spec = nullptr;
    std::vector<std::unique_ptr<DocNode>> children;
    DocNode& child(const std::string& n) {
        for (auto& c : children)
            if (c->name == n)
                return *c;
        children.push_back(std::make_unique<DocNode>());
        children.back()->name = n;
        children.back()->path = path.empty() ? n : path + "." + n;
        return *children.back();
    }
};

// "# text" lines of at most 100 columns (longer words stay whole).
std::string commentLines(const std::string& pad, const std::string& text) {
    constexpr std::size_t kWidth = 100;
    std::string out, line = pad + "#";
    std::size_t start = 0;
    while (start < text.size()) {
        auto end = text.find(' ', start);
        if (end == std::string::npos)
            end = text.size();
        const std::string word = text.substr(start, end - start);
        start = end + 1;
        if (word.empty())
            continue;
        if (line.size() + 1 + word.size() > kWidth && line.size() > pad.size() + 1) {
            out += line + "\n";
            line = pad + "#";
        }
        line += " " + word;
    }
    return out + line + "\n";
}

void writeDefaults(const Schema& s, const DocNode& node, int indent, std::string& out) {
    const std::string pad(static_cast<std::size_t>(indent) * 4, ' ');
    bool first = true;
    for (const auto& c : node.children) {
        // A blank line between top-level entries keeps the file readable.
        if (indent == 0 && !first)
            out += "\n";
        first = false;
        if (c->spec) {
            const ParamSpec& p = *c->spec;
            std::string comment = oneLine(p.doc);
            if (!p.unitName.empty())
                comment += " [" + p.unitName + "]";
            comment += " (" + schema::typeName(p);
            const std::string allowed = schema::allowedText(p, false);
            if (!allowed.empty())
                comment += "; " + allowed;
            comment += ")";
            out += commentLines(pad, comment);
            out += pad + c->name + " = " + p.defaultValue.toPlf() + ";\n";
            continue;
        }
        if (const std::string* doc = groupDoc(s, c->path))
            out += commentLines(pad, oneLine(*doc));
        out += pad + c->name + " = {\n";
        writeDefaults(s, *c, indent + 1, out);
        out += pad + "}\n";
    }
}

std::string cell(std::string s) {
    std::string out;
    for (const char c : oneLine(std::move(s))) {
        if (c == '|')
            out += '\\';
        out += c;
    }
    return out;
}

std::string code(const std::string& s) {
    // Backticks inside need a longer fence.
    if (s.find('`') == std::string::npos)
        return "`" + s + "`";
    return "`` " + s + " ``";
}

} // namespace

std::string Schema::defaultsText() const {
    schema::checkDefaults(*this);
    DocNode root;
    for (const auto& p : m_params) {
        DocNode* n = &root;
        std::size_t start = 0;
        while (true) {
            const auto dot = p.path.find('.', start);
            n = &n->child(p.path.substr(start, dot == std::string::npos ? dot : dot - start));
            if (dot == std::string::npos)
                break;
            start = dot + 1;
        }
        n->spec = &p;
    }
    std::string out = "# ThirdEye configuration: every parameter with its default value and doc.\n"
                      "# Printed by `thirdeye config --defaults`; this is valid .plf, so copy the\n"
                      "# lines you want to change into your own file.\n\n";
    writeDefaults(*this, root, 0, out);
    for (const auto& o : m_open)
        out += "\n# Any keys are accepted under '" + o + "' (free-form settings).\n";
    return out;
}

std::string Schema::markdown() const {
    schema::checkDefaults(*this);
    // Sections: the parent group of each parameter, preceded by documented
    // ancestor groups, in declaration order.
    std::vector<std::string> sections;
    auto addSection = [&](const std::string& path) {
        for (const auto& s : sections)
            if (s == path)
                return;
        sections.push_back(path);
    };
    for (const auto& p : m_params) {
        const std::string parent = parentOf(p.path);
        std::string prefix;
        std::size_t start = 0;
        while (!parent.empty()) {
            const auto dot = parent.find('.', start);
            prefix = parent.substr(0, dot);
            if (prefix != parent && groupDoc(*this, prefix))
                addSection(prefix);
            if (dot == std::string::npos)
                break;
            start = dot + 1;
        }
        addSection(parent);
    }
    for (const auto& g : m_groups)
        addSection(g.first);
    for (const auto& o : m_open)
        addSection(o);

    std::string out =
        "# Configuration reference\n\n"
        "<!-- Generated by `thirdeye config --markdown` (run `make docs`); do not edit. -->\n\n"
        "Every parameter the ThirdEye components declare, with its type, default and\n"
        "allowed values. Set them in a `.plf` file (syntax: [config-format.md](config-format.md))\n"
        "or on the command line with `--set path=value`; `thirdeye config --defaults`\n"
        "prints them all as a `.plf` file. An unknown key, a wrong type or a value\n"
        "outside the allowed ones is an error.\n";
    for (const auto& section : sections) {
        out += "\n## " + (section.empty() ? std::string("Top level") : code(section)) + "\n\n";
        if (const std::string* doc = section.empty() ? nullptr : groupDoc(*this, section))
            out += oneLine(*doc) + "\n\n";
        for (const auto& o : m_open)
            if (o == section)
                out += "Any keys are accepted under " + code(o) + ".\n\n";
        bool header = false;
        for (const auto& p : m_params) {
            if (parentOf(p.path) != section)
                continue;
            if (!header) {
                out += "| Parameter | Type | Default | Unit | Allowed | Description |\n"
                       "|---|---|---|---|---|---|\n";
                header = true;
            }
            out += "| " + cell(code(p.path)) + " | " + schema::typeName(p) + " | " +
                   cell(code(p.defaultValue.toPlf())) + " | " + cell(p.unitName) + " | " +
                   cell(schema::allowedText(p, true)) + " | " + cell(p.doc) + " |\n";
        }
        if (!header && !section.empty()) {
            // A documented group whose parameters all sit in subgroups.
            out += "Parameters in subgroups below.\n";
        }
    }
    return out;
}

} // namespace te
