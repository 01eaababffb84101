#include "editor/commands/fresh_paste.h"

#include "editor/commands/term_scope.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

namespace yalta::editor::commands {

namespace {

struct TermNames {
    std::set<std::string> instances;
    std::set<std::string> syncs;
    std::set<std::string> alternatives;
};

void collect(const lang::Node &node, TermNames &names) {
    if (node.kind == lang::NodeKind::Act)
        names.instances.insert(node.name.text);
    else if (node.kind == lang::NodeKind::Par && node.name.text != "none")
        names.syncs.insert(node.name.text);
    else if (node.kind == lang::NodeKind::Alt)
        names.alternatives.insert(node.name.text);
    for (const lang::Node &child : node.children)
        collect(child, names);
}

// `fl` and `fl_2` both stand for `fl`: their copies are numbered after it.
std::string stem(const std::string &name) {
    const std::size_t bar = name.rfind('_');
    if (bar == std::string::npos || bar + 1 == name.size() || bar == 0)
        return name;
    for (std::size_t i = bar + 1; i < name.size(); ++i)
        if (!std::isdigit(static_cast<unsigned char>(name[i])))
            return name;
    return name.substr(0, bar);
}

std::string freshName(const std::string &name, const std::set<std::string> &taken) {
    const std::string base = stem(name);
    for (int k = 2;; ++k) {
        const std::string candidate = base + "_" + std::to_string(k);
        if (!taken.count(candidate))
            return candidate;
    }
}

class Freshener {
public:
    Freshener(const lang::Program &program, const std::string &scope)
        : m_program(program)
        , m_scope(scope) {
        commands::AddressedTerm term(program, scope);
        if (term.root())
            collect(*term.root(), m_used);
        if (const auto *instances = instancesIn(program, scope))
            for (const lang::ActionDecl &a : *instances)
                m_declaredInstances.insert(a.name.text);
        if (const auto *syncs = syncsIn(program, scope))
            for (const lang::SyncDecl &s : *syncs)
                m_declaredSyncs.insert(s.name.text);
    }

    // Instances first: the sync graphs' rules follow them.
    void renameInstances(lang::Node &node) {
        if (node.kind == lang::NodeKind::Act) {
            const std::string old = node.name.text;
            auto renamed = m_instanceNames.find(old);
            if (renamed == m_instanceNames.end() && m_used.instances.count(old)) {
                if (const lang::ActionDecl *decl = findInstance(m_program, m_scope, old)) {
                    std::set<std::string> taken = m_declaredInstances;
                    taken.insert(m_used.instances.begin(), m_used.instances.end());
                    const std::string name = freshName(old, taken);
                    m_declaredInstances.insert(name);
                    lang::Program fragment;
                    fragment.actions.push_back(*decl);
                    fragment.actions.back().name.text = name;
                    fragment.actions.back().comments = {}; // the original keeps its own
                    m_result.instances.push_back(std::move(fragment));
                    renamed = m_instanceNames.emplace(old, name).first;
                }
            }
            if (renamed != m_instanceNames.end())
                node.name.text = renamed->second;
        }
        for (lang::Node &child : node.children)
            renameInstances(child);
    }

    void renameSyncsAndAlternatives(lang::Node &node) {
        if (node.kind == lang::NodeKind::Par && m_used.syncs.count(node.name.text)) {
            const std::string old = node.name.text;
            auto renamed = m_syncNames.find(old);
            if (renamed == m_syncNames.end()) {
                if (const lang::SyncDecl *decl = findSyncIn(m_program, m_scope, old)) {
                    const std::string name = freshName(old, m_declaredSyncs);
                    m_declaredSyncs.insert(name);
                    lang::Program fragment;
                    fragment.syncs.push_back(*decl);
                    lang::SyncDecl &copy = fragment.syncs.back();
                    copy.name.text = name;
                    copy.comments = {};
                    for (lang::SyncRule &rule : copy.rules)
                        for (lang::Name *end : {&rule.first, &rule.second})
                            if (auto it = m_instanceNames.find(end->text);
                                it != m_instanceNames.end())
                                end->text = it->second;
                    m_result.syncs.push_back(std::move(fragment));
                    renamed = m_syncNames.emplace(old, name).first;
                }
            }
            if (renamed != m_syncNames.end())
                node.name.text = renamed->second;
        } else if (node.kind == lang::NodeKind::Alt && m_used.alternatives.count(node.name.text)) {
            // A number takes the next number; a name its first free copy.
            const std::string &old = node.name.text;
            const bool number =
                !old.empty() && old.find_first_not_of("0123456789") == std::string::npos;
            int next = 1;
            for (const std::string &taken : m_used.alternatives)
                if (!taken.empty() && taken.size() < 9
                    && taken.find_first_not_of("0123456789") == std::string::npos)
                    next = std::max(next, std::stoi(taken) + 1);
            node.name.text = number ? std::to_string(next) : freshName(old, m_used.alternatives);
            m_used.alternatives.insert(node.name.text);
        }
        for (lang::Node &child : node.children)
            renameSyncsAndAlternatives(child);
    }

    FreshPaste take(std::vector<lang::Node> nodes) {
        for (lang::Node &node : nodes)
            renameInstances(node);
        for (lang::Node &node : nodes)
            renameSyncsAndAlternatives(node);
        m_result.nodes = std::move(nodes);
        return std::move(m_result);
    }

private:
    const lang::Program &m_program;
    const std::string &m_scope;
    TermNames m_used;
    std::set<std::string> m_declaredInstances;
    std::set<std::string> m_declaredSyncs;
    std::map<std::string, std::string> m_instanceNames;
    std::map<std::string, std::string> m_syncNames;
    FreshPaste m_result;
};

} // namespace

FreshPaste freshenPaste(const lang::Program &program,
                        const std::string &scope,
                        std::vector<lang::Node> nodes) {
    return Freshener(program, scope).take(std::move(nodes));
}

} // namespace yalta::editor::commands
