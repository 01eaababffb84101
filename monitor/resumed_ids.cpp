#include "monitor/resumed_ids.h"

#include "exec/sexpr_codec.h"

#include <vector>

namespace yalta::monitor {

namespace {

void preorder(const lang::Node &node, std::vector<const lang::Node *> &out) {
    out.push_back(&node);
    for (const lang::Node &child : node.children)
        preorder(child, out);
}

} // namespace

ResumedIds::ResumedIds(const lang::Program &program) {
    if (!program.isCheckpoint() || !program.plan)
        return;
    const lang::SExpr *ids = nullptr;
    for (const lang::SExpr &item : program.checkpoint->items)
        if (exec::isForm(item, "ids"))
            ids = &item;
    if (!ids)
        return;
    std::vector<const lang::Node *> nodes;
    preorder(program.plan->body, nodes);
    // The checker and the interpreter refused a list that does not fit the term; a
    // mismatch here leaves the ids untranslated rather than wrong.
    if (nodes.size() + 1 != ids->items.size())
        return;
    std::vector<const lang::Node *> added;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const std::string &original = ids->items[i + 1].text;
        if (original == "-") {
            added.push_back(nodes[i]);
            continue;
        }
        m_shownOf[original] = nodes[i]->id;
        m_originalOf[nodes[i]->id] = original;
    }
    // A node the residual term added wraps a running composite, (seq BODY (act ActComp c
    // final)), or a loop's iteration, (seq BODY (tq ...)): it shows the status of the node
    // it ends with, the composite or the loop.
    for (const lang::Node *node : added)
        if (!node->children.empty())
            if (auto it = m_originalOf.find(node->children.back().id); it != m_originalOf.end()) {
                m_originalOf[node->id] = it->second;
                m_wrapperOf[it->second] = node->id;
            }
}

std::vector<std::string> ResumedIds::shownAll(const std::string &original) const {
    std::vector<std::string> ids{shown(original)};
    if (auto it = m_wrapperOf.find(original); it != m_wrapperOf.end())
        ids.push_back(it->second);
    return ids;
}

std::string ResumedIds::translate(const std::unordered_map<std::string, std::string> &map,
                                  const std::string &id) {
    if (map.empty())
        return id;
    if (auto it = map.find(id); it != map.end())
        return it->second;
    const std::size_t colon = id.find(':');
    if (colon != std::string::npos)
        if (auto it = map.find(id.substr(0, colon)); it != map.end())
            return it->second + id.substr(colon);
    return id;
}

std::string ResumedIds::shown(const std::string &original) const {
    return translate(m_shownOf, original);
}

std::string ResumedIds::original(const std::string &shown) const {
    return translate(m_originalOf, shown);
}

} // namespace yalta::monitor
