#pragma once

#include <array>
#include <cstddef>
#include <memory_resource>
#include <vector>

namespace yalta::exec::detail {

// Fixed-size blocks by size class (16-byte steps up to 1 KiB), carved from 64 KiB chunks;
// a block given back serves the next request of its class, in O(1). What a run frees
// and makes again by the thousand (runners, the nodes of its agenda and registries)
// costs no call to malloc once the run is in steady state. Larger requests go to
// operator new. The chunks go back, when the pool goes, to a cache of the process that
// the next pools take theirs from (a bounded one, guarded by a mutex: a chunk is taken
// or given once per 64 KiB). Under AddressSanitizer every block
// comes from operator new, so that a block used after it was given back is still caught.
class BlockPool {
public:
    BlockPool() = default;
    ~BlockPool();
    BlockPool(const BlockPool &) = delete;
    BlockPool &operator=(const BlockPool &) = delete;

    void *take(std::size_t size);
    void give(void *block, std::size_t size);
    // Frees the chunks the cache holds (for a measure of what one run holds, or a process
    // done with running plans).
    static void emptyCache();

private:
    static constexpr std::size_t kGrain = 16;
    static constexpr std::size_t kLargest = 1024;
    static constexpr std::size_t kChunkBytes = 64 * 1024;

    struct FreeBlock {
        FreeBlock *next;
    };

    std::array<FreeBlock *, kLargest / kGrain + 1> m_free{};
    std::vector<void *> m_chunks;
    char *m_bump = nullptr;
    std::size_t m_left = 0;
};

// A BlockPool as a memory resource, for the std::pmr containers of one run (alignment up
// to 16 bytes, which is what their nodes need).
class BlockPoolResource : public std::pmr::memory_resource {
public:
    BlockPool &blocks() { return m_pool; }

private:
    void *do_allocate(std::size_t bytes, std::size_t alignment) override;
    void do_deallocate(void *block, std::size_t bytes, std::size_t alignment) override;
    bool do_is_equal(const std::pmr::memory_resource &other) const noexcept override {
        return this == &other;
    }

    BlockPool m_pool;
};

} // namespace yalta::exec::detail
