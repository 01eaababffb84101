#pragma once

#include <cstddef>

namespace yalta::exec::detail {

// Runners come and go by the thousand in a long plan (a sequence frees each instruction's
// runner once it reduces, a loop makes its body again each iteration): they come from a
// BlockPool of their thread, so a run in steady state allocates no runner. A thread's
// pool is never freed, so that a runner made in one thread may be freed in another; it
// holds at most what the most runners alive at once in that thread needed.
void *allocateRunner(std::size_t size);
void releaseRunner(void *block, std::size_t size);

} // namespace yalta::exec::detail
