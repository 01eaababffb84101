#pragma once

#include "lang/declarations.h"
#include "lang/name_table.h"
#include "lang/plan_node.h"
#include "lang/program.h"

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace yalta::lang {

// The synchronisation graph of one par (report §3.1.2, semantics.md §4): one vertex per
// action instance in the par's branches (not inside a nested par, not inside composite
// bodies); an edge (a, b) when b can run next after a in the same branch, one for each
// `before` rule, and a `with` pair for each `with` rule. Built from the plan text alone,
// so the checker's deadlock test and the interpreter's readiness use the same graph.
class SyncGraph {
public:
    struct Vertex {
        const Node *act = nullptr; // null in a graph restored from a checkpoint
        std::string_view name;     // the action's name, without a checkpoint's path prefix
        bool conditional = false;  // inside a cond or alt branch of this par: may never run
    };

    struct WithPair {
        int first;
        int second;
        const SyncRule *rule; // null in a graph restored from a checkpoint
    };

    struct Deadlock {
        // The cycle, vertex by vertex, for "deadlock: a -> b -> c -> a".
        std::string description;
    };

    // rules may be null (a par with sync `none`). Rule names that are no vertex are
    // listed by unresolvedRules() and otherwise ignored. In a checkpoint's expanded body
    // the actions are named by their path: namePrefix ("cm.") is left out of the names.
    static SyncGraph
    build(const Node &par, const SyncDecl *rules, std::string_view namePrefix = {});
    // The graph a checkpoint recorded (semantics.md §8): its vertices by name, its
    // sequence and `before` edges and its `with` pairs as vertex indices. The names must
    // outlive the graph.
    static SyncGraph fromParts(std::vector<std::string_view> names,
                               std::vector<std::pair<int, int>> edges,
                               std::vector<std::pair<int, int>> withPairs);

    std::size_t size() const { return m_vertices.size(); }
    const Vertex &vertex(int v) const { return m_vertices[static_cast<std::size_t>(v)]; }
    std::string name(int v) const { return std::string(vertex(v).name); }
    // -1 when the action is no vertex of this graph.
    int find(std::string_view action) const;

    // Sequence and `before` edges, (from, to): the sequence edges come first.
    const std::vector<std::pair<int, int>> &edges() const { return m_edges; }
    std::size_t sequenceEdgeCount() const { return m_sequenceEdges; }
    const std::vector<WithPair> &withPairs() const { return m_withPairs; }
    const std::vector<const SyncRule *> &unresolvedRules() const { return m_unresolved; }
    // The `with` group of each vertex: a group id shared by the vertices joined by rules.
    int group(int v) const { return m_group[static_cast<std::size_t>(v)]; }

    // language.md §5: merge each `with` group into one node; the plan can deadlock if a
    // sequence or `before` edge joins two members of one group or the merged graph has a
    // cycle. Linear in vertices and edges.
    std::optional<Deadlock> findDeadlock() const;

private:
    struct Flow;
    Flow flowOf(const Node &node, bool conditional, std::string_view namePrefix);
    void connect(const std::vector<int> &from, const std::vector<int> &to);
    void computeGroups();

    std::vector<Vertex> m_vertices;
    NameTable<int> m_index; // open-addressed: a par of 10,000 branches is looked up per action
    std::vector<std::pair<int, int>> m_edges;
    std::size_t m_sequenceEdges = 0;
    std::vector<WithPair> m_withPairs;
    std::vector<const SyncRule *> m_unresolved;
    std::vector<int> m_group;
};

// The rules of a par: its `sync` declared in the program (main plan) or in owner (a
// composite class body); null for `none` or a name that is not declared there.
const SyncDecl *syncRulesOf(const Program &program, const Node &par, const ClassDecl *owner);

} // namespace yalta::lang
