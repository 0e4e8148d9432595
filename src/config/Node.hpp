// ParameterList::Node: one group or value of the configuration tree, with
// where it was written. Children keep insertion (file) order and an index by
// name.
#pragma once

#include <map>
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
    std::vector<std::unique_ptr<Node>>
        children; // file order; change only through the members below

    Node* child(std::string_view n) const {
        const auto it = m_byName.find(n);
        return it == m_byName.end() ? nullptr : it->second;
    }
    Node& addChild(std::string n, bool isGroup, SourceLocation at) {
        auto node = std::make_unique<Node>();
        node->name = std::move(n);
        node->group = isGroup;
        node->where = std::move(at);
        return adopt(std::move(node));
    }
    Node& adopt(std::unique_ptr<Node> node) {
        Node& ref = *node;
        m_byName.emplace(ref.name, &ref);
        children.push_back(std::move(node));
        return ref;
    }
    bool removeChild(std::string_view n) {
        const auto it = m_byName.find(n);
        if (it == m_byName.end())
            return false;
        const Node* target = it->second;
        m_byName.erase(it);
        for (auto c = children.begin(); c != children.end(); ++c)
            if (c->get() == target) {
                children.erase(c);
                break;
            }
        return true;
    }
    std::unique_ptr<Node> clone() const {
        auto copy = std::make_unique<Node>();
        copy->name = name;
        copy->group = group;
        copy->value = value;
        copy->where = where;
        copy->children.reserve(children.size());
        for (const auto& c : children)
            copy->adopt(c->clone());
        return copy;
    }

private:
    // Name → child, so that large groups stay O(log n) per lookup.
    std::map<std::string, Node*, std::less<>> m_byName;
};

} // namespace te
