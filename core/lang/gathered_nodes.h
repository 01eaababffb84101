#pragma once

#include "lang/plan_node.h"

#include <cstddef>
#include <vector>

namespace yalta::lang {

// Chunks of nodes that a parse lends to the lists it reads, and takes back when a list is
// settled: the memory of one long list serves the next.
class NodeChunks {
public:
    std::vector<Node> take(std::size_t capacity);
    void giveBack(std::vector<Node> chunk);

private:
    std::vector<std::vector<Node>> m_spare;
};

// The children of a list whose length is known only at its close, gathered into chunks
// that never move (a chunk is full before the next is taken, each twice the last up to a
// bound), then moved once into a vector of the exact size. A list of 100,000 nodes thus
// costs one move per node and no regrowth: no copy of what was gathered, no page touched
// twice.
class GatheredNodes {
public:
    explicit GatheredNodes(NodeChunks &chunks)
        : m_chunks(chunks) {}
    GatheredNodes(const GatheredNodes &) = delete;
    GatheredNodes &operator=(const GatheredNodes &) = delete;
    ~GatheredNodes();

    void push(Node node);
    std::size_t size() const { return m_size; }
    // Moves every node gathered, in order, to the end of `into`, and gives the chunks back.
    void settleInto(std::vector<Node> &into);

private:
    NodeChunks &m_chunks;
    std::vector<std::vector<Node>> m_filled;
    std::size_t m_size = 0;
};

} // namespace yalta::lang
