#include "counting_allocator.h"

#include <cstdlib>
#include <malloc.h>
#include <new>

namespace {

// Plain counters: the benchmarks are single-threaded.
long long g_allocations = 0;
long long g_liveBytes = 0;

void *counted(std::size_t size) {
    void *p = std::malloc(size == 0 ? 1 : size);
    if (!p)
        throw std::bad_alloc();
    ++g_allocations;
    g_liveBytes += static_cast<long long>(malloc_usable_size(p));
    return p;
}

void *countedAligned(std::size_t size, std::align_val_t align) {
    void *p = std::aligned_alloc(static_cast<std::size_t>(align),
                                 (size + static_cast<std::size_t>(align) - 1)
                                     & ~(static_cast<std::size_t>(align) - 1));
    if (!p)
        throw std::bad_alloc();
    ++g_allocations;
    g_liveBytes += static_cast<long long>(malloc_usable_size(p));
    return p;
}

void released(void *p) {
    if (!p)
        return;
    g_liveBytes -= static_cast<long long>(malloc_usable_size(p));
    std::free(p);
}

} // namespace

namespace yalta::bench {

HeapCounts heapCounts() {
    return {g_allocations, g_liveBytes};
}

} // namespace yalta::bench

void *operator new(std::size_t size) {
    return counted(size);
}
void *operator new[](std::size_t size) {
    return counted(size);
}
void *operator new(std::size_t size, const std::nothrow_t &) noexcept {
    try {
        return counted(size);
    } catch (...) {
        return nullptr;
    }
}
void *operator new[](std::size_t size, const std::nothrow_t &) noexcept {
    try {
        return counted(size);
    } catch (...) {
        return nullptr;
    }
}
void *operator new(std::size_t size, std::align_val_t align) {
    return countedAligned(size, align);
}
void *operator new[](std::size_t size, std::align_val_t align) {
    return countedAligned(size, align);
}
void operator delete(void *p) noexcept {
    released(p);
}
void operator delete[](void *p) noexcept {
    released(p);
}
void operator delete(void *p, std::size_t) noexcept {
    released(p);
}
void operator delete[](void *p, std::size_t) noexcept {
    released(p);
}
void operator delete(void *p, std::align_val_t) noexcept {
    released(p);
}
void operator delete[](void *p, std::align_val_t) noexcept {
    released(p);
}
void operator delete(void *p, std::size_t, std::align_val_t) noexcept {
    released(p);
}
void operator delete[](void *p, std::size_t, std::align_val_t) noexcept {
    released(p);
}
