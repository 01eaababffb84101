#pragma once

#include "lang/declarations.h"

#include <string>
#include <unordered_map>
#include <vector>

namespace yalta::exec {

// Collects the context of a checkpoint (semantics.md §8) while the runners print their
// residual terms: what each node needs beyond its state, by original node id, and the
// graph of each running par. The machine adds its own tables and turns it into the
// items of `(checkpoint ...)`; docs/decisions.md documents the shape.
class CheckpointOut {
public:
    // Adds `attribute` to the `(node ID ...)` entry of the node.
    void attribute(const std::string &id, lang::SExpr attribute);
    void graph(lang::SExpr graph) { m_graphs.push_back(std::move(graph)); }
    // The node entries in the order their nodes were met, then the graphs.
    std::vector<lang::SExpr> items() &&;

private:
    std::vector<lang::SExpr> m_nodes;
    std::unordered_map<std::string, std::size_t> m_nodeIndex;
    std::vector<lang::SExpr> m_graphs;
};

} // namespace yalta::exec
