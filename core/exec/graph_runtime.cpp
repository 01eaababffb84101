#include "exec/graph_runtime.h"

namespace yalta::exec {

GraphRuntime::Lists GraphRuntime::Lists::of(std::size_t owners,
                                            const std::vector<std::pair<int, int>> &pairs) {
    Lists lists;
    lists.start.assign(owners + 1, 0);
    for (auto [owner, item] : pairs)
        ++lists.start[static_cast<std::size_t>(owner) + 1];
    for (std::size_t i = 1; i <= owners; ++i)
        lists.start[i] += lists.start[i - 1];
    lists.items.resize(pairs.size());
    std::vector<int> next(lists.start.begin(), lists.start.end() - 1);
    for (auto [owner, item] : pairs)
        lists.items[static_cast<std::size_t>(next[static_cast<std::size_t>(owner)]++)] = item;
    return lists;
}

GraphRuntime::GraphRuntime(lang::SyncGraph graph)
    : m_graph(std::move(graph))
    , m_inGraph(m_graph.size(), 1)
    , m_blocking(m_graph.size(), 0)
    , m_inGraphCount(m_graph.size(), 0) {
    std::vector<std::pair<int, int>> reversed;
    reversed.reserve(m_graph.edges().size());
    for (auto [a, b] : m_graph.edges()) {
        reversed.emplace_back(b, a);
        if (m_graph.group(a) != m_graph.group(b))
            ++m_blocking[static_cast<std::size_t>(m_graph.group(b))];
    }
    m_successors = Lists::of(m_graph.size(), m_graph.edges());
    m_predecessors = Lists::of(m_graph.size(), reversed);
    std::vector<std::pair<int, int>> byGroup;
    byGroup.reserve(m_graph.size());
    for (std::size_t v = 0; v < m_graph.size(); ++v) {
        int g = m_graph.group(static_cast<int>(v));
        byGroup.emplace_back(g, static_cast<int>(v));
        ++m_inGraphCount[static_cast<std::size_t>(g)];
    }
    m_members = Lists::of(m_graph.size(), byGroup);
}

bool GraphRuntime::ready(int v) const {
    if (!inGraph(v))
        return true;
    return m_blocking[static_cast<std::size_t>(m_graph.group(v))] == 0;
}

bool GraphRuntime::remove(int v) {
    if (!inGraph(v))
        return false;
    m_inGraph[static_cast<std::size_t>(v)] = 0;
    int group = m_graph.group(v);
    --m_inGraphCount[static_cast<std::size_t>(group)];
    for (const int *w = m_successors.begin(v); w != m_successors.end(v); ++w)
        if (inGraph(*w) && m_graph.group(*w) != group)
            --m_blocking[static_cast<std::size_t>(m_graph.group(*w))];
    // A member that left no longer counts (semantics.md §4): nor do edges into it.
    for (const int *u = m_predecessors.begin(v); u != m_predecessors.end(v); ++u)
        if (inGraph(*u) && m_graph.group(*u) != group)
            --m_blocking[static_cast<std::size_t>(group)];
    return true;
}

std::vector<int> GraphRuntime::groupMembers(int v) const {
    std::vector<int> members;
    int group = m_graph.group(v);
    for (const int *m = m_members.begin(group); m != m_members.end(group); ++m)
        if (inGraph(*m))
            members.push_back(*m);
    return members;
}

} // namespace yalta::exec
