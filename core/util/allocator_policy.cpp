#include "util/allocator_policy.h"

#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace yalta {

void keepFreedMemoryForReuse() {
#ifdef __GLIBC__
    mallopt(M_MMAP_THRESHOLD, 32 << 20); // glibc's largest: blocks below it come from the heap
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
#endif
}

} // namespace yalta
