#pragma once

// A counting global allocator for the benchmarks that report allocations and heap: link
// counting_allocator.cpp into the benchmark program and every operator new and delete of
// the process goes through it (glibc's malloc underneath).

#include <cstddef>

namespace yalta::bench {

struct HeapCounts {
    long long allocations = 0; // calls of operator new since the start
    long long liveBytes = 0;   // bytes held now (malloc's usable sizes)
};

HeapCounts heapCounts();

} // namespace yalta::bench
