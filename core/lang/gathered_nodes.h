#pragma once

#include "lang/plan_node.h"

#include <cstddef>
#include <vector>

namespace yalta::lang {

// Chunks of nodes that a parse lends to the lists it reads, and takes back when a list is
// settled: the memory one list gathered in serves the next.
class NodeChunks {
public:
    std::vector<Node> take(std::size_t capacity);
    void giveBack(std::vector<Node> chunk);

private:
    std::vector<std::vector<Node>> m_spare;
};

// The children of a list whose length is known only at its close. A short list gathers
// them in chunks that never move (each twice the last), then moves them once into a vector
// of the exact size. A list found long is counted to its end (Lexer::listsAhead): its
// vector is sized then, and the rest of its nodes go straight into it. Either way no
// vector regrows, and a long list touches no memory beside its own.
class GatheredNodes {
public:
    // Lists of more children than this are counted ahead.
    static constexpr std::size_t kLongList = 512;

    GatheredNodes(NodeChunks &chunks, std::vector<Node> &into)
        : m_chunks(chunks)
        , m_into(into) {}
    GatheredNodes(const GatheredNodes &) = delete;
    GatheredNodes &operator=(const GatheredNodes &) = delete;
    ~GatheredNodes();

    void push(Node node);
    // Whether the list just turned long: the caller counts what is left and calls expect().
    bool wantsCount() const { return !m_direct && m_size == kLongList; }
    // Sizes the vector for the nodes gathered and `more` to come, and moves the gathered
    // ones into it.
    void expect(std::size_t more);
    // Moves every node gathered, in order, to the end of the vector, and gives the chunks
    // back.
    void settle();

private:
    std::vector<Node> &chunkWithRoom();

    NodeChunks &m_chunks;
    std::vector<Node> &m_into;
    // Most lists fill one chunk: it is kept apart, so that they allocate nothing here.
    std::vector<Node> m_first;
    std::vector<std::vector<Node>> m_more;
    std::size_t m_size = 0;
    bool m_direct = false;
};

} // namespace yalta::lang
