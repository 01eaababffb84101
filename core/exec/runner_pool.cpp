#include "exec/runner_pool.h"

#include <array>
#include <mutex>
#include <new>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define YALTA_RUNNER_POOL 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define YALTA_RUNNER_POOL 0
#endif
#endif
#ifndef YALTA_RUNNER_POOL
#define YALTA_RUNNER_POOL 1
#endif

namespace yalta::exec::detail {

#if YALTA_RUNNER_POOL

namespace {

constexpr std::size_t kGrain = 16;
constexpr std::size_t kLargest = 1024; // larger runners come from operator new
constexpr std::size_t kChunkBytes = 64 * 1024;

struct FreeBlock {
    FreeBlock *next;
};

// Every chunk ever taken, kept for the life of the process (see the header).
std::vector<void *> &chunks() {
    static std::vector<void *> all;
    return all;
}
std::mutex &chunksMutex() {
    static std::mutex guard;
    return guard;
}

void *newChunk() {
    void *chunk = ::operator new(kChunkBytes);
    std::lock_guard lock(chunksMutex());
    chunks().push_back(chunk);
    return chunk;
}

struct ThreadPool {
    std::array<FreeBlock *, kLargest / kGrain + 1> freeLists{};
    char *bump = nullptr;
    std::size_t left = 0;

    void *take(std::size_t rounded) {
        FreeBlock *&head = freeLists[rounded / kGrain];
        if (head) {
            FreeBlock *block = head;
            head = block->next;
            return block;
        }
        if (left < rounded) {
            // The tail of the old chunk goes to waste: less than one runner.
            bump = static_cast<char *>(newChunk());
            left = kChunkBytes;
        }
        void *block = bump;
        bump += rounded;
        left -= rounded;
        return block;
    }
    void give(void *block, std::size_t rounded) {
        FreeBlock *&head = freeLists[rounded / kGrain];
        head = new (block) FreeBlock{head};
    }
};

thread_local ThreadPool t_pool;

std::size_t roundedSize(std::size_t size) {
    return (size + kGrain - 1) / kGrain * kGrain;
}

} // namespace

void *allocateRunner(std::size_t size) {
    std::size_t rounded = roundedSize(size);
    if (rounded > kLargest)
        return ::operator new(size);
    return t_pool.take(rounded);
}

void releaseRunner(void *block, std::size_t size) {
    if (!block)
        return;
    std::size_t rounded = roundedSize(size);
    if (rounded > kLargest) {
        ::operator delete(block);
        return;
    }
    t_pool.give(block, rounded);
}

#else

void *allocateRunner(std::size_t size) {
    return ::operator new(size);
}

void releaseRunner(void *block, std::size_t) {
    ::operator delete(block);
}

#endif

} // namespace yalta::exec::detail
