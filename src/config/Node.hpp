// ParameterList::Node: one group or value of the configuration tree, with
// where it was written. Children keep insertion (file) order; lookups are
// linear because configuration groups are small.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <thirdeye/config/ParameterList.hpp>
#include <vector>

namespace te {

struct ParameterList::Node {
    std::string name; // one path segment ("" for the root)
    bool group = true;
    Value value;          // when !group
    SourceLocation where; // where the value was set / the group first opened
    std::vector<std::unique_ptr<Node>> children;

    Node* child(std::string_view n) const {
        for (const auto& c : children)
            if (c->name == n)
                return c.get();
        return nullptr;
    }
    Node& addChild(std::string n, bool isGroup, SourceLocation at) {
        auto node = std::make_unique<Node>();
        node->name = std::move(n);
        node->group = isGroup;
        node->where = std::move(at);
        children.push_back(std::move(node));
        return *children.back();
    }
    std::unique_ptr<Node> clone() const {
        auto copy = std::make_unique<Node>();
        copy->name = name;
        copy->group = group;
        copy->value = value;
        copy->where = where;
        copy->children.reserve(children.size());
        for (const auto& c : children)
            copy->children.push_back(c->clone());
        return copy;
    }
};

} // namespace te
