#pragma once

#include "lang/sync_graph.h"

#include <string_view>
#include <vector>

namespace yalta::exec {

// The live state of one running par's synchronisation graph (semantics.md §4): which
// vertices are still in it, and for each `with` group how many in-graph predecessors
// outside the group hold it back. ready() is O(1); a vertex leaving costs its out-degree.
class GraphRuntime {
public:
    explicit GraphRuntime(lang::SyncGraph graph);

    int vertexOf(std::string_view action) const { return m_graph.find(action); }
    bool inGraph(int v) const { return v >= 0 && m_inGraph[static_cast<std::size_t>(v)]; }
    // ready(G, a): no member of a's group has a predecessor outside the group in G.
    bool ready(int v) const;
    // supp(G, v); true if v was in the graph.
    bool remove(int v);

    // The group's members still in the graph, in term order, and how many there are.
    std::vector<int> groupMembers(int v) const;
    int membersInGraph(int v) const {
        return m_inGraphCount[static_cast<std::size_t>(m_graph.group(v))];
    }
    int group(int v) const { return m_graph.group(v); }
    const lang::SyncGraph &graph() const { return m_graph; }

private:
    // Lists by vertex (or by group) in one array each: list i is items[start[i]] up to
    // items[start[i + 1]]. A par of ten thousand actions holds three arrays, not thirty
    // thousand small vectors.
    struct Lists {
        std::vector<int> start;
        std::vector<int> items;

        // From (owner, item) pairs, in their order within each owner.
        static Lists of(std::size_t owners, const std::vector<std::pair<int, int>> &pairs);
        const int *begin(int owner) const {
            return items.data() + start[static_cast<std::size_t>(owner)];
        }
        const int *end(int owner) const {
            return items.data() + start[static_cast<std::size_t>(owner) + 1];
        }
    };

    lang::SyncGraph m_graph;
    std::vector<char> m_inGraph;
    Lists m_successors;
    Lists m_predecessors;
    // by group: edges into the group from outside, both ends still in the graph
    std::vector<int> m_blocking;
    Lists m_members;                 // by group, in term order
    std::vector<int> m_inGraphCount; // by group
};

} // namespace yalta::exec
