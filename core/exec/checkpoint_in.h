#pragma once

#include "exec/node_status.h"
#include "lang/declarations.h"
#include "util/result.h"

#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

namespace yalta::exec {

// The context of a checkpoint (semantics.md §8), read from `(checkpoint ...)` and checked
// for shape; the runners then take from it what their residual term does not say. The
// items it reads are documented in docs/decisions.md; `time` and `script` belong to the
// run around the interpreter and are left to it.
class CheckpointIn {
public:
    struct Graph {
        std::vector<std::string_view> vertices; // views into the program's checkpoint
        std::vector<std::pair<int, int>> edges;
        std::vector<std::pair<int, int>> withPairs;
        std::vector<std::string> delayed; // in the order they were delayed
        std::vector<std::string> gamma;   // continuous actions launched in the par
    };

    static Result<CheckpointIn> read(const lang::Checkpoint &checkpoint);

    long long step() const { return m_step; }
    long long askOrder() const { return m_askOrder; }
    bool completed() const { return m_completed; }
    const std::vector<std::string> &ids() const { return m_ids; }
    const std::vector<std::pair<std::string, NodeStatus>> &statuses() const { return m_statuses; }
    const std::vector<std::pair<std::string, int>> &loops() const { return m_loops; }
    const std::vector<std::string> &planGamma() const { return m_planGamma; }
    // The `(HEAD ...)` attribute of `(node ID ...)`, or null.
    const lang::SExpr *attribute(const std::string &id, std::string_view head) const;
    // The N of `(HEAD N)` in `(node ID ...)`; a malformed one fails.
    std::optional<long long> integerAttribute(const std::string &id, std::string_view head);
    const Graph *graph(const std::string &id) const;

    // Recovery (semantics.md §8): the waiting nodes ask their questions again.
    bool recovery = false;
    // The first inconsistency a runner finds while restoring ("LINE:COL: ...").
    void fail(std::string message) {
        if (!m_error)
            m_error = std::move(message);
    }
    const std::optional<std::string> &error() const { return m_error; }

private:
    Status readItem(const lang::SExpr &item);
    Status readGraph(const lang::SExpr &item);

    long long m_step = 0;
    long long m_askOrder = 0;
    bool m_completed = false;
    std::vector<std::string> m_ids;
    std::vector<std::pair<std::string, NodeStatus>> m_statuses;
    std::vector<std::pair<std::string, int>> m_loops;
    std::vector<std::string> m_planGamma;
    std::unordered_map<std::string, const lang::SExpr *> m_nodes;
    std::unordered_map<std::string, Graph> m_graphs;
    std::optional<std::string> m_error;
};

} // namespace yalta::exec
