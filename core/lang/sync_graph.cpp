#include "lang/sync_graph.h"

#include <algorithm>
#include <numeric>

namespace yalta::lang {

// What a sub-term contributes to the sequence edges: the vertices that can run first in
// it, those that can run last, and whether it can finish without running any vertex.
struct SyncGraph::Flow {
    std::vector<int> first;
    std::vector<int> last;
    bool nullable = true;
};

namespace {

void appendAll(std::vector<int> &to, const std::vector<int> &from) {
    to.insert(to.end(), from.begin(), from.end());
}

// The act nodes below a par: its graph's vertices, counted first so that their lists are
// sized once (a par of 10,000 branches would otherwise hold a third more than it needs).
std::size_t actsBelow(const Node &par) {
    std::size_t acts = 0;
    std::vector<const Node *> todo{&par};
    while (!todo.empty()) {
        const Node *node = todo.back();
        todo.pop_back();
        acts += node->kind == NodeKind::Act ? 1 : 0;
        for (const Node &child : node->children)
            todo.push_back(&child);
    }
    return acts;
}

} // namespace

void SyncGraph::connect(const std::vector<int> &from, const std::vector<int> &to) {
    for (int a : from)
        for (int b : to)
            m_edges.emplace_back(a, b);
}

SyncGraph::Flow SyncGraph::flowOf(const Node &node, bool conditional, std::string_view namePrefix) {
    Flow flow;
    switch (node.kind) {
    case NodeKind::Act: {
        int v = static_cast<int>(m_vertices.size());
        std::string_view name = node.name.text;
        if (name.substr(0, namePrefix.size()) == namePrefix)
            name.remove_prefix(namePrefix.size());
        m_vertices.push_back({&node, name, conditional});
        // An instance occurs once (checked); if not, the first occurrence names it.
        m_index.try_emplace(name, v);
        flow.first = {v};
        flow.last = {v};
        flow.nullable = false;
        return flow;
    }
    case NodeKind::Seq:
        for (const Node &child : node.children) {
            Flow next = flowOf(child, conditional, namePrefix);
            connect(flow.last, next.first);
            if (flow.nullable)
                appendAll(flow.first, next.first);
            if (next.nullable) {
                appendAll(flow.last, next.last);
            } else {
                flow.last = std::move(next.last);
            }
            flow.nullable = flow.nullable && next.nullable;
        }
        return flow;
    case NodeKind::Cond:
    case NodeKind::Alt: {
        bool otherwise = false;
        bool anyNullable = false;
        for (const Node &branch : node.children) {
            Flow inner = flowOf(branch, true, namePrefix);
            appendAll(flow.first, inner.first);
            appendAll(flow.last, inner.last);
            anyNullable = anyNullable || inner.nullable;
        }
        for (const Guard &guard : node.guards)
            otherwise = otherwise || guard.isOtherwise();
        // A cond without `T` may take no branch at all (Cond: the empty otherwise).
        flow.nullable = anyNullable || (node.kind == NodeKind::Cond && !otherwise);
        return flow;
    }
    case NodeKind::Tq: {
        // The body may run zero times; it gives no edge back to its start.
        Flow body = flowOf(node.children.front(), conditional, namePrefix);
        flow.first = std::move(body.first);
        flow.last = std::move(body.last);
        flow.nullable = true;
        return flow;
    }
    case NodeKind::Par: // a nested par has its own graph: transparent here
    case NodeKind::React:
    case NodeKind::Nothing:
        return flow;
    }
    return flow;
}

SyncGraph SyncGraph::build(const Node &par, const SyncDecl *rules, std::string_view namePrefix) {
    SyncGraph graph;
    const std::size_t acts = actsBelow(par);
    graph.m_vertices.reserve(acts);
    graph.m_index.reserve(acts);
    for (const Node &branch : par.children)
        graph.flowOf(branch, false, namePrefix);
    graph.m_sequenceEdges = graph.m_edges.size();
    if (rules) {
        for (const SyncRule &rule : rules->rules) {
            int a = graph.find(rule.first.text);
            int b = graph.find(rule.second.text);
            if (a < 0 || b < 0) {
                graph.m_unresolved.push_back(&rule);
                continue;
            }
            if (rule.kind == SyncKind::Before)
                graph.m_edges.emplace_back(a, b);
            else
                graph.m_withPairs.push_back({a, b, &rule});
        }
    }
    graph.computeGroups();
    return graph;
}

SyncGraph SyncGraph::fromParts(std::vector<std::string_view> names,
                               std::vector<std::pair<int, int>> edges,
                               std::vector<std::pair<int, int>> withPairs) {
    SyncGraph graph;
    for (std::string_view name : names) {
        graph.m_index.try_emplace(name, static_cast<int>(graph.m_vertices.size()));
        graph.m_vertices.push_back({nullptr, name, false});
    }
    graph.m_edges = std::move(edges);
    graph.m_sequenceEdges = graph.m_edges.size();
    for (auto [a, b] : withPairs)
        graph.m_withPairs.push_back({a, b, nullptr});
    graph.computeGroups();
    return graph;
}

int SyncGraph::find(std::string_view action) const {
    auto it = m_index.find(action);
    return it == m_index.end() ? -1 : it->second;
}

void SyncGraph::computeGroups() {
    std::vector<int> parent(m_vertices.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto root = [&](int v) {
        while (parent[static_cast<std::size_t>(v)] != v) {
            int &p = parent[static_cast<std::size_t>(v)];
            p = parent[static_cast<std::size_t>(p)];
            v = p;
        }
        return v;
    };
    for (const WithPair &pair : m_withPairs)
        parent[static_cast<std::size_t>(root(pair.first))] = root(pair.second);
    m_group.resize(m_vertices.size());
    for (std::size_t v = 0; v < m_vertices.size(); ++v)
        m_group[v] = root(static_cast<int>(v));
}

std::optional<SyncGraph::Deadlock> SyncGraph::findDeadlock() const {
    for (auto [a, b] : m_edges) {
        if (group(a) == group(b))
            return Deadlock{"deadlock: '" + name(a) + "' and '" + name(b)
                            + "' must start together (with) but '" + name(a)
                            + "' must come before '" + name(b) + "'"};
    }
    // Depth-first search over the merged graph, iterative so that a long chain of
    // actions cannot exhaust the stack.
    std::size_t n = m_vertices.size();
    std::vector<std::vector<int>> outgoing(n); // edge indices, by source group
    for (std::size_t e = 0; e < m_edges.size(); ++e)
        outgoing[static_cast<std::size_t>(group(m_edges[e].first))].push_back(static_cast<int>(e));
    enum class Mark { White, Grey, Black };
    std::vector<Mark> mark(n, Mark::White);
    std::vector<int> enteredBy(n, -1); // the edge that led the search into a group
    struct Step {
        int group;
        std::size_t next;
    };
    std::vector<Step> stack;
    for (std::size_t start = 0; start < n; ++start) {
        if (group(static_cast<int>(start)) != static_cast<int>(start) || mark[start] != Mark::White)
            continue;
        stack.push_back({static_cast<int>(start), 0});
        mark[start] = Mark::Grey;
        while (!stack.empty()) {
            Step &top = stack.back();
            const std::vector<int> &out = outgoing[static_cast<std::size_t>(top.group)];
            if (top.next == out.size()) {
                mark[static_cast<std::size_t>(top.group)] = Mark::Black;
                stack.pop_back();
                continue;
            }
            int e = out[top.next++];
            int target = group(m_edges[static_cast<std::size_t>(e)].second);
            Mark &targetMark = mark[static_cast<std::size_t>(target)];
            if (targetMark == Mark::White) {
                targetMark = Mark::Grey;
                enteredBy[static_cast<std::size_t>(target)] = e;
                stack.push_back({target, 0});
                continue;
            }
            if (targetMark != Mark::Grey)
                continue;
            // A cycle: walk back along the edges that entered each group of the stack.
            std::vector<int> cycle{e};
            for (int g = top.group; g != target;) {
                int entering = enteredBy[static_cast<std::size_t>(g)];
                cycle.push_back(entering);
                g = group(m_edges[static_cast<std::size_t>(entering)].first);
            }
            std::reverse(cycle.begin(), cycle.end());
            std::string text =
                "deadlock: " + name(m_edges[static_cast<std::size_t>(cycle[0])].first);
            for (std::size_t i = 0; i < cycle.size(); ++i) {
                int to = m_edges[static_cast<std::size_t>(cycle[i])].second;
                int leaving =
                    m_edges[static_cast<std::size_t>(cycle[(i + 1) % cycle.size()])].first;
                text += " -> " + name(to);
                if (leaving != to)
                    text += " (with " + name(leaving) + ")";
            }
            return Deadlock{text};
        }
    }
    return std::nullopt;
}

const SyncDecl *syncRulesOf(const Program &program, const Node &par, const ClassDecl *owner) {
    if (par.name.text == "none")
        return nullptr;
    if (!owner)
        return program.findSync(par.name.text);
    for (const SyncDecl &s : owner->syncs)
        if (s.name.text == par.name.text)
            return &s;
    return nullptr;
}

} // namespace yalta::lang
