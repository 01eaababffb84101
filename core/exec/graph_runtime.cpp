#include "exec/graph_runtime.h"

namespace yalta::exec {

GraphRuntime::GraphRuntime(lang::SyncGraph graph)
    : m_graph(std::move(graph))
    , m_inGraph(m_graph.size(), 1)
    , m_successors(m_graph.size())
    , m_predecessors(m_graph.size())
    , m_blocking(m_graph.size(), 0)
    , m_members(m_graph.size())
    , m_inGraphCount(m_graph.size(), 0) {
    for (auto [a, b] : m_graph.edges()) {
        m_successors[static_cast<std::size_t>(a)].push_back(b);
        m_predecessors[static_cast<std::size_t>(b)].push_back(a);
        if (m_graph.group(a) != m_graph.group(b))
            ++m_blocking[static_cast<std::size_t>(m_graph.group(b))];
    }
    for (std::size_t v = 0; v < m_graph.size(); ++v) {
        std::size_t g = static_cast<std::size_t>(m_graph.group(static_cast<int>(v)));
        m_members[g].push_back(static_cast<int>(v));
        ++m_inGraphCount[g];
    }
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
    for (int w : m_successors[static_cast<std::size_t>(v)])
        if (inGraph(w) && m_graph.group(w) != group)
            --m_blocking[static_cast<std::size_t>(m_graph.group(w))];
    // A member that left no longer counts (semantics.md §4): nor do edges into it.
    for (int u : m_predecessors[static_cast<std::size_t>(v)])
        if (inGraph(u) && m_graph.group(u) != group)
            --m_blocking[static_cast<std::size_t>(group)];
    return true;
}

std::vector<int> GraphRuntime::groupMembers(int v) const {
    std::vector<int> members;
    for (int m : m_members[static_cast<std::size_t>(m_graph.group(v))])
        if (inGraph(m))
            members.push_back(m);
    return members;
}

} // namespace yalta::exec
