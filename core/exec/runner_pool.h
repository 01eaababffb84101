#pragma once

#include <cstddef>

namespace yalta::exec::detail {

// Runners come and go by the thousand in a long plan (a sequence frees each instruction's
// runner once it reduces, a loop makes its body again each iteration): their memory is
// carved from pooled blocks by size class, and a freed runner's block serves the next
// runner of its class, so a run in steady state allocates no runner. The free lists are
// per thread; the blocks are never given back, so a runner made in one thread may be
// freed in another. The pool holds at most what the most runners alive at once needed.
// Under AddressSanitizer every runner comes from operator new, so that a runner used
// after it was freed is still caught.
void *allocateRunner(std::size_t size);
void releaseRunner(void *block, std::size_t size);

} // namespace yalta::exec::detail
