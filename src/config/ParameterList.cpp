#include "Diagnostic.hpp"
#include "Node.hpp"
#include "Parser.hpp"
#include "Scalar.hpp"
#include "Suggest.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ostream>
#include <system_error>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/core/AtomicFile.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/InputFile.hpp>

namespace te {

using Node = ParameterList::Node;

namespace {

const Node& emptyNode() {
    static const Node empty;
    return empty;
}

std::vector<std::string> split(std::string_view path) {
    std::vector<std::string> segs;
    std::size_t start = 0;
    while (true) {
        const auto dot = path.find('.', start);
        segs.emplace_back(path.substr(start, dot == std::string_view::npos ? dot : dot - start));
        if (dot == std::string_view::npos)
            return segs;
        start = dot + 1;
    }
}

const Node* findNode(const Node& root, std::string_view path) {
    if (path.empty())
        return &root;
    const Node* n = &root;
    std::size_t start = 0;
    while (n) {
        if (!n->group)
            return nullptr;
        const auto dot = path.find('.', start);
        n = n->child(path.substr(start, dot == std::string_view::npos ? dot : dot - start));
        if (dot == std::string_view::npos)
            return n;
        start = dot + 1;
    }
    return nullptr;
}

void collectKeys(const Node& n, const std::string& prefix, std::vector<std::string>& out) {
    for (const auto& c : n.children) {
        const std::string path = prefix.empty() ? c->name : prefix + "." + c->name;
        if (c->group)
            collectKeys(*c, path, out);
        else
            out.push_back(path);
    }
}

bool equalTrees(const Node& a, const Node& b) {
    if (a.group != b.group)
        return false;
    if (!a.group)
        return a.value == b.value;
    if (a.children.size() != b.children.size())
        return false;
    for (const auto& c : a.children) {
        const Node* other = b.child(c->name);
        if (!other || !equalTrees(*c, *other))
            return false;
    }
    return true;
}

bool allFinite(const Value& v) {
    if (v.type() == ValueType::Float)
        return std::isfinite(v.asFloat());
    if (v.isList())
        for (const auto& e : v.asList())
            if (!allFinite(e))
                return false;
    return true;
}

void writeTree(const Node& group, int indent, bool withOrigin, std::string& out) {
    const std::string pad(static_cast<std::size_t>(indent) * 4, ' ');
    for (const auto& c : group.children) {
        out += pad + c->name + " = ";
        if (c->group) {
            if (c->children.empty()) {
                out += "{}\n";
                continue;
            }
            out += "{\n";
            writeTree(*c, indent + 1, withOrigin, out);
            out += pad + "}\n";
        } else {
            out += c->value.toPlf() + ";";
            if (withOrigin && !c->where.file.empty())
                out += "  # " + c->where.str();
            out += "\n";
        }
    }
}

// Regular files only (not /dev/zero, a FIFO), at most the configuration cap;
// a UTF-8 byte order mark, which some editors write, is dropped.
std::string readFile(const std::filesystem::path& file) {
    std::string text;
    try {
        text = readInputFile(file, limits().configBytes, "THIRDEYE_MAX_CONFIG_BYTES");
    } catch (const Error& e) {
        throw Error("cannot read configuration file '" + file.string() + "': " + e.what());
    }
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0)
        text.erase(0, 3);
    return text;
}

} // namespace

ParameterList::ParameterList() : m_root(std::make_unique<Node>()) {}
ParameterList::ParameterList(const std::filesystem::path& file) : ParameterList() {
    load(file);
}
ParameterList::ParameterList(const ParameterList& other)
    : m_root(other.root().clone()), m_sources(other.m_sources) {}
ParameterList& ParameterList::operator=(const ParameterList& other) {
    if (this != &other) {
        m_root = other.root().clone();
        m_sources = other.m_sources;
    }
    return *this;
}
ParameterList::ParameterList(ParameterList&&) noexcept = default;
ParameterList& ParameterList::operator=(ParameterList&&) noexcept = default;
ParameterList::~ParameterList() = default;

Node& ParameterList::root() {
    if (!m_root)
        m_root = std::make_unique<Node>();
    return *m_root;
}
const Node& ParameterList::root() const {
    return m_root ? *m_root : emptyNode();
}

ParameterList ParameterList::fromString(std::string_view text, std::string_view name) {
    ParameterList pl;
    pl.loadString(text, name);
    return pl;
}

void ParameterList::load(const std::filesystem::path& file) {
    loadString(readFile(file), file.string());
}

void ParameterList::loadString(std::string_view text, std::string_view name) {
    auto source = std::make_shared<const std::string>(text);
    const std::string file(name);
    Node tree;
    try {
        plf::parseDocument(*source, file, tree);
    } catch (const plf::SyntaxError& e) {
        throw Error(plf::formatAt(plf::locate(*source, e.offset, file), e.message, *source));
    }
    auto previous = m_sources.find(file);
    std::shared_ptr<const std::string> kept;
    if (previous != m_sources.end())
        kept = previous->second;
    m_sources[file] = source; // so that merge errors can quote the new text
    try {
        mergeTree(tree);
    } catch (...) {
        if (kept)
            m_sources[file] = kept;
        else
            m_sources.erase(file);
        throw;
    }
}

void ParameterList::merge(const ParameterList& other) {
    for (const auto& [name, text] : other.m_sources)
        m_sources[name] = text;
    mergeTree(other.root());
}

namespace {

// "where: message" plus the quoted line when pl knows the text.
std::string messageAt(const ParameterList& pl, const SourceLocation& where,
                      const std::string& msg) {
    const std::string quoted = pl.excerpt(where);
    return where.str() + ": " + msg + (quoted.empty() ? "" : "\n" + quoted);
}

// Fails before anything changes when `src` would turn a group into a value or
// back: a later file replaces values, never the shape of the tree.
void checkMerge(const Node& dst, const Node& src, const std::string& prefix,
                const ParameterList& pl) {
    for (const auto& c : src.children) {
        const Node* d = dst.child(c->name);
        if (!d)
            continue;
        const std::string path = prefix.empty() ? c->name : prefix + "." + c->name;
        if (d->group && !c->group)
            throw Error(messageAt(pl, c->where,
                                  "'" + path + "' is a group (from " + d->where.str() +
                                      ") and cannot be given a value"));
        if (!d->group && c->group)
            throw Error(messageAt(pl, c->where,
                                  "'" + path + "' is a value (set at " + d->where.str() +
                                      ") and cannot be made a group"));
        if (d->group)
            checkMerge(*d, *c, path, pl);
    }
}

void doMerge(Node& dst, const Node& src) {
    for (const auto& c : src.children) {
        Node* d = dst.child(c->name);
        if (!d)
            dst.adopt(c->clone());
        else if (d->group)
            doMerge(*d, *c);
        else {
            d->value = c->value;
            d->where = c->where;
        }
    }
}

} // namespace

void ParameterList::mergeTree(const Node& tree) {
    checkMerge(root(), tree, "", *this);
    doMerge(root(), tree);
}

void ParameterList::applyOverride(std::string_view assignment) {
    const std::string origin = "--set " + std::string(assignment);
    const auto eq = assignment.find('=');
    if (eq == std::string_view::npos)
        throw Error(origin + ": expected 'path=value', e.g. --set input.mode=video");
    std::string_view path = assignment.substr(0, eq);
    while (!path.empty() && (path.back() == ' ' || path.back() == '\t'))
        path.remove_suffix(1);
    while (!path.empty() && (path.front() == ' ' || path.front() == '\t'))
        path.remove_prefix(1);
    if (!plf::isValidPath(path))
        throw Error(origin + ": invalid parameter path '" + std::string(path) +
                    "' (letters, digits, '_' and '-' joined by '.', e.g. input.size.width)");
    const std::string_view text = assignment.substr(eq + 1);
    Value v;
    try {
        v = plf::parseValue(text);
    } catch (const plf::SyntaxError& e) {
        throw Error(plf::formatInline(origin, e.message, assignment, eq + 1 + e.offset));
    }
    try {
        set(path, std::move(v), {origin, 0, 0});
    } catch (const Error& e) {
        throw Error(origin + ": " + e.what());
    }
}

bool ParameterList::has(std::string_view path) const {
    return !path.empty() && findNode(root(), path) != nullptr;
}

bool ParameterList::isGroup(std::string_view path) const {
    const Node* n = findNode(root(), path);
    return n && n->group;
}

namespace {

[[noreturn]] void throwMissing(const ParameterList& pl, std::string_view path) {
    auto keys = pl.keys();
    throw Error("no parameter '" + std::string(path) + "' in the configuration" +
                plf::didYouMean(path, keys));
}

} // namespace

ValueType ParameterList::typeOf(std::string_view path) const {
    const Node* n = has(path) ? findNode(root(), path) : nullptr;
    if (!n)
        throwMissing(*this, path);
    return n->group ? ValueType::Group : n->value.type();
}

SourceLocation ParameterList::locationOf(std::string_view path) const {
    const Node* n = has(path) ? findNode(root(), path) : nullptr;
    if (!n)
        throwMissing(*this, path);
    return n->where;
}

std::string ParameterList::excerpt(const SourceLocation& where) const {
    const auto it = m_sources.find(where.file);
    if (it == m_sources.end() || where.line <= 0)
        return {};
    return plf::quoteLine(*it->second, where.line, where.column);
}

const Value& ParameterList::value(std::string_view path) const {
    const Node* n = has(path) ? findNode(root(), path) : nullptr;
    if (!n)
        throwMissing(*this, path);
    if (n->group)
        throw Error(
            messageAt(*this, n->where, "'" + std::string(path) + "' is a group, not a value"));
    return n->value;
}

void ParameterList::set(std::string_view path, Value value, SourceLocation where) {
    if (!plf::isValidPath(path))
        throw Error("invalid parameter path '" + std::string(path) +
                    "' (letters, digits, '_' and '-' joined by '.', e.g. input.size.width)");
    if (!allFinite(value))
        throw Error("cannot set '" + std::string(path) +
                    "' to an infinite or NaN number (a configuration holds finite numbers only)");
    const auto segs = split(path);
    if (segs.size() > static_cast<std::size_t>(plf::kMaxDepth))
        throw Error("parameter path '" + std::string(path) + "' is nested deeper than " +
                    std::to_string(plf::kMaxDepth) + " levels");
    // Check the whole path first so a failure changes nothing.
    const Node* probe = &root();
    std::string prefix;
    for (std::size_t i = 0; i < segs.size() && probe; ++i) {
        prefix += (i ? "." : "") + segs[i];
        const Node* next = probe->child(segs[i]);
        if (next && i + 1 < segs.size() && !next->group)
            throw Error("cannot set '" + std::string(path) + "': '" + prefix +
                        "' is a value (set at " + next->where.str() + "), not a group");
        if (next && i + 1 == segs.size() && next->group)
            throw Error("cannot set '" + std::string(path) + "': it is a group (from " +
                        next->where.str() + "), not a value");
        probe = next;
    }
    Node* n = &root();
    for (std::size_t i = 0; i + 1 < segs.size(); ++i) {
        Node* next = n->child(segs[i]);
        n = next ? next : &n->addChild(segs[i], true, where);
    }
    Node* leaf = n->child(segs.back());
    if (!leaf)
        leaf = &n->addChild(segs.back(), false, where);
    leaf->value = std::move(value);
    leaf->where = std::move(where);
}

bool ParameterList::remove(std::string_view path) {
    if (!has(path))
        return false;
    const auto dot = path.rfind('.');
    Node* parent = dot == std::string_view::npos
                       ? &root()
                       : const_cast<Node*>(findNode(root(), path.substr(0, dot)));
    const std::string_view name = dot == std::string_view::npos ? path : path.substr(dot + 1);
    return parent->removeChild(name);
}

std::vector<std::string> ParameterList::keys() const {
    std::vector<std::string> out;
    collectKeys(root(), "", out);
    return out;
}

std::vector<std::string> ParameterList::children(std::string_view group) const {
    const Node* n = group.empty() ? &root() : (has(group) ? findNode(root(), group) : nullptr);
    std::vector<std::string> out;
    if (!n)
        return out;
    if (!n->group)
        throw Error("'" + std::string(group) + "' is a value (set at " + n->where.str() +
                    "), not a group");
    for (const auto& c : n->children)
        out.push_back(c->name);
    return out;
}

std::string ParameterList::toPlf() const {
    std::string out;
    writeTree(root(), 0, false, out);
    return out;
}

void ParameterList::printAll(std::ostream& os) const {
    std::string out;
    writeTree(root(), 0, true, out);
    os << out;
}

void ParameterList::save(const std::filesystem::path& file) const {
    writeFileAtomically(file, toPlf(), "configuration file");
}

bool ParameterList::operator==(const ParameterList& other) const {
    return equalTrees(root(), other.root());
}

} // namespace te
