#include "lang/gathered_nodes.h"

#include <algorithm>
#include <utility>

namespace yalta::lang {

namespace {

// Small first, as most lists hold a few nodes and a list ten thousand levels deep holds
// one chunk per level; bounded, so that a spare chunk is never much larger than a list
// needs.
constexpr std::size_t kFirstChunk = 4;
constexpr std::size_t kLargestChunk = 4096;

} // namespace

std::vector<Node> NodeChunks::take(std::size_t capacity) {
    std::vector<Node> chunk;
    if (!m_spare.empty()) {
        chunk = std::move(m_spare.back());
        m_spare.pop_back();
    }
    chunk.reserve(capacity);
    return chunk;
}

void NodeChunks::giveBack(std::vector<Node> chunk) {
    chunk.clear();
    m_spare.push_back(std::move(chunk));
}

GatheredNodes::~GatheredNodes() {
    for (std::vector<Node> &chunk : m_filled)
        m_chunks.giveBack(std::move(chunk));
}

void GatheredNodes::push(Node node) {
    if (m_filled.empty() || m_filled.back().size() == m_filled.back().capacity()) {
        const std::size_t capacity =
            m_filled.empty() ? kFirstChunk
                             : std::min(kLargestChunk, m_filled.back().capacity() * 2);
        m_filled.push_back(m_chunks.take(capacity));
    }
    m_filled.back().push_back(std::move(node));
    ++m_size;
}

void GatheredNodes::settleInto(std::vector<Node> &into) {
    into.reserve(into.size() + m_size);
    for (std::vector<Node> &chunk : m_filled) {
        std::move(chunk.begin(), chunk.end(), std::back_inserter(into));
        m_chunks.giveBack(std::move(chunk));
    }
    m_filled.clear();
    m_size = 0;
}

} // namespace yalta::lang
