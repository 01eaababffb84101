#include "lang/gathered_nodes.h"

#include <algorithm>
#include <iterator>
#include <utility>

namespace yalta::lang {

namespace {

// Small first, as most lists hold a few nodes and a list ten thousand levels deep holds
// one chunk per level.
constexpr std::size_t kFirstChunk = 4;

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
    if (m_first.capacity() != 0)
        m_chunks.giveBack(std::move(m_first));
    for (std::vector<Node> &chunk : m_more)
        m_chunks.giveBack(std::move(chunk));
}

std::vector<Node> &GatheredNodes::chunkWithRoom() {
    if (m_first.capacity() == 0)
        m_first = m_chunks.take(kFirstChunk);
    std::vector<Node> &last = m_more.empty() ? m_first : m_more.back();
    if (last.size() < last.capacity())
        return last;
    m_more.push_back(m_chunks.take(last.capacity() * 2));
    return m_more.back();
}

void GatheredNodes::push(Node node) {
    if (m_direct)
        m_into.push_back(std::move(node));
    else {
        chunkWithRoom().push_back(std::move(node));
        ++m_size;
    }
}

void GatheredNodes::expect(std::size_t more) {
    m_into.reserve(m_into.size() + m_size + more);
    settle();
    m_direct = true;
}

void GatheredNodes::settle() {
    if (m_size == 0 && m_first.capacity() == 0)
        return;
    if (!m_direct)
        m_into.reserve(m_into.size() + m_size);
    auto moveOut = [this](std::vector<Node> &chunk) {
        std::move(chunk.begin(), chunk.end(), std::back_inserter(m_into));
        m_chunks.giveBack(std::move(chunk));
    };
    moveOut(m_first);
    m_first = {};
    for (std::vector<Node> &chunk : m_more)
        moveOut(chunk);
    m_more.clear();
    m_size = 0;
}

} // namespace yalta::lang
