#include "exec/block_pool.h"

#include <mutex>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define YALTA_POOLED 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define YALTA_POOLED 0
#endif
#endif
#ifndef YALTA_POOLED
#define YALTA_POOLED 1
#endif

namespace yalta::exec::detail {

namespace {

constexpr std::size_t kAlignment = 16;

// The chunks of the pools that went, for the next pools: a run's memory is then memory
// already touched by the run before (no page to fault in again), and a process that runs
// plan after plan holds at most what its busiest moment needed, up to a bound.
class ChunkCache {
public:
    static ChunkCache &instance() {
        static ChunkCache cache;
        return cache;
    }
    void *take(std::size_t bytes) {
        {
            std::lock_guard lock(m_mutex);
            if (!m_chunks.empty()) {
                void *chunk = m_chunks.back();
                m_chunks.pop_back();
                return chunk;
            }
        }
        return ::operator new(bytes);
    }
    void give(std::vector<void *> &chunks) {
        std::lock_guard lock(m_mutex);
        for (void *chunk : chunks) {
            if (m_chunks.size() < kKept)
                m_chunks.push_back(chunk);
            else
                ::operator delete(chunk);
        }
        chunks.clear();
    }
    void empty() {
        std::lock_guard lock(m_mutex);
        for (void *chunk : m_chunks)
            ::operator delete(chunk);
        m_chunks.clear();
    }
    ~ChunkCache() { empty(); }

private:
    static constexpr std::size_t kKept = 1024; // 64 MiB of 64 KiB chunks
    std::mutex m_mutex;
    std::vector<void *> m_chunks;
};

} // namespace

void BlockPool::emptyCache() {
    ChunkCache::instance().empty();
}

BlockPool::~BlockPool() {
    ChunkCache::instance().give(m_chunks);
}

void *BlockPool::take(std::size_t size) {
    std::size_t rounded = (size + kGrain - 1) / kGrain * kGrain;
    if (rounded == 0)
        rounded = kGrain;
    if (!YALTA_POOLED || rounded > kLargest)
        return ::operator new(size);
    FreeBlock *&head = m_free[rounded / kGrain];
    if (head) {
        FreeBlock *block = head;
        head = block->next;
        return block;
    }
    if (m_left < rounded) {
        // The old chunk's tail, smaller than this block, is left unused.
        m_chunks.push_back(ChunkCache::instance().take(kChunkBytes));
        m_bump = static_cast<char *>(m_chunks.back());
        m_left = kChunkBytes;
    }
    void *block = m_bump;
    m_bump += rounded;
    m_left -= rounded;
    return block;
}

void BlockPool::give(void *block, std::size_t size) {
    if (!block)
        return;
    std::size_t rounded = (size + kGrain - 1) / kGrain * kGrain;
    if (rounded == 0)
        rounded = kGrain;
    if (!YALTA_POOLED || rounded > kLargest) {
        ::operator delete(block);
        return;
    }
    FreeBlock *&head = m_free[rounded / kGrain];
    head = new (block) FreeBlock{head};
}

void *BlockPoolResource::do_allocate(std::size_t bytes, std::size_t alignment) {
    if (alignment > kAlignment)
        return ::operator new(bytes, std::align_val_t(alignment));
    return m_pool.take(bytes);
}

void BlockPoolResource::do_deallocate(void *block, std::size_t bytes, std::size_t alignment) {
    if (alignment > kAlignment) {
        ::operator delete(block, std::align_val_t(alignment));
        return;
    }
    m_pool.give(block, bytes);
}

} // namespace yalta::exec::detail
