#pragma once

#include "lang/program.h"

#include <optional>
#include <random>
#include <string>
#include <vector>

namespace yalta::editor::test {

using lang::Node;

inline void preorder(Node &node, std::vector<Node *> &out) {
    out.push_back(&node);
    for (Node &child : node.children)
        preorder(child, out);
}

inline std::vector<Node *> nodesOf(Node &root, bool (*keep)(const Node &)) {
    std::vector<Node *> all, kept;
    preorder(root, all);
    for (Node *node : all)
        if (keep(*node))
            kept.push_back(node);
    return kept;
}

inline int sizeOf(const Node &node) {
    int size = 1;
    for (const Node &child : node.children)
        size += sizeOf(child);
    return size;
}

// One random edit of the plan's term in the way a command makes it: inside one subtree,
// whose id it returns (DocumentChange::nodeId); empty when it found nothing to edit.
class RandomEdits {
    using Node = lang::Node;
    using NodeKind = lang::NodeKind;

public:
    explicit RandomEdits(std::uint64_t seed)
        : m_random(static_cast<std::mt19937::result_type>(seed)) {}

    // Edits the program's main plan (ids not assigned again).
    std::string next(lang::Program &program) {
        m_program = &program;
        Node &root = program.plan->body;
        switch (pick(7)) {
        case 0:
            return insertCopy(root);
        case 1:
            return deleteOne(root);
        case 2:
            return moveWithin(root);
        case 3:
            return rename(root);
        case 4:
            return replace(root);
        case 5:
            return changeGuard(root);
        default:
            return changeSyncGraph(root);
        }
    }

private:
    std::size_t pick(std::size_t n) {
        return std::uniform_int_distribution<std::size_t>(0, n - 1)(m_random);
    }
    template<class Items>
    decltype(auto) any(Items &&items) {
        return items[pick(items.size())];
    }
    static bool isSeq(const Node &n) { return n.kind == NodeKind::Seq; }
    static bool isInstruction(const Node &n) { return n.kind != NodeKind::Seq; }
    static bool isAct(const Node &n) { return n.kind == NodeKind::Act; }
    static bool hasGuard(const Node &n) { return !n.guards.empty(); }
    static bool isPar(const Node &n) { return n.kind == NodeKind::Par; }
    static bool isShortSeq(const Node &n) { return isSeq(n) && n.children.size() >= 2; }

    // A copy of a small instruction of the term.
    std::optional<Node> smallInstruction(Node &root) {
        std::vector<Node *> small;
        for (Node *node : nodesOf(root, isInstruction))
            if (sizeOf(*node) <= 30)
                small.push_back(node);
        if (small.empty())
            return std::nullopt;
        return *any(small);
    }
    std::string insertCopy(Node &root) {
        std::optional<Node> copy = smallInstruction(root);
        const std::vector<Node *> seqs = nodesOf(root, isSeq);
        if (!copy || seqs.empty())
            return {};
        Node *seq = any(seqs);
        seq->children.insert(seq->children.begin()
                                 + static_cast<std::ptrdiff_t>(pick(seq->children.size() + 1)),
                             std::move(*copy));
        return seq->id;
    }
    std::string deleteOne(Node &root) {
        const std::vector<Node *> seqs = nodesOf(root, isShortSeq);
        if (seqs.empty())
            return {};
        Node *seq = any(seqs);
        seq->children.erase(seq->children.begin()
                            + static_cast<std::ptrdiff_t>(pick(seq->children.size())));
        return seq->id;
    }
    // Out of one seq of a scope into another of it (MoveNodeCommand's edit of its scope).
    std::string moveWithin(Node &root) {
        Node *scope = any(nodesOf(root, [](const Node &) { return true; }));
        const std::vector<Node *> from = nodesOf(*scope, isShortSeq);
        if (from.empty())
            return {};
        Node *source = any(from);
        const auto at = source->children.begin()
                        + static_cast<std::ptrdiff_t>(pick(source->children.size()));
        Node moved = std::move(*at);
        source->children.erase(at);
        Node *target = any(nodesOf(*scope, isSeq));
        target->children.insert(target->children.begin() + static_cast<std::ptrdiff_t>(
                                                               pick(target->children.size() + 1)),
                                std::move(moved));
        return scope->id;
    }
    std::string rename(Node &root) {
        const std::vector<Node *> acts = nodesOf(root, isAct);
        if (acts.empty())
            return {};
        Node *act = any(acts);
        act->name.text = m_program->actions.empty() || pick(3) == 0
                             ? "an_instance_of_a_rather_long_name"
                             : any(m_program->actions).name.text;
        return act->id;
    }
    std::string replace(Node &root) {
        std::optional<Node> copy = smallInstruction(root);
        std::vector<Node *> targets = nodesOf(root, isInstruction);
        if (!copy || targets.empty())
            return {};
        Node *target = any(targets);
        const std::string id = target->id; // the copy brings the id of its original
        *target = std::move(*copy);
        return id;
    }
    std::string changeGuard(Node &root) {
        const std::vector<Node *> guarded = nodesOf(root, hasGuard);
        if (guarded.empty())
            return {};
        Node *node = any(guarded);
        any(node->guards).condition.text = pick(2) ? "a_much_longer_condition_name" : "c";
        return node->id;
    }
    std::string changeSyncGraph(Node &root) {
        const std::vector<Node *> pars = nodesOf(root, isPar);
        if (pars.empty())
            return {};
        Node *par = any(pars);
        par->name.text = m_program->syncs.empty() || pick(3) == 0 ? std::string("none")
                                                                 : any(m_program->syncs).name.text;
        return par->id;
    }

    lang::Program *m_program = nullptr;
    std::mt19937 m_random;
};

} // namespace yalta::editor::test
