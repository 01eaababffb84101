#include "exec/runner_pool.h"

#include "exec/block_pool.h"

namespace yalta::exec::detail {

namespace {

BlockPool &threadPool() {
    // Never deleted, on purpose (see the header): a runner may outlive its thread.
    thread_local BlockPool *pool = new BlockPool;
    return *pool;
}

} // namespace

void *allocateRunner(std::size_t size) {
    return threadPool().take(size);
}

void releaseRunner(void *block, std::size_t size) {
    threadPool().give(block, size);
}

} // namespace yalta::exec::detail
