#include "cli/cli_commands.h"
#include "util/large_stack.h"

#include <iostream>
#include <string>
#include <vector>

#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace {

// A command reads a whole plan, then checks, prints or runs it: what the reading frees
// (the parser's buffers) is best kept for what comes next rather than handed back to the
// kernel and faulted in again. Every fresh page costs a fault, microseconds each on a
// virtual machine: keeping them saves an eighth of the faults of a 100,000-action run.
void keepFreedMemoryForReuse() {
#ifdef __GLIBC__
    mallopt(M_MMAP_THRESHOLD, 32 << 20); // glibc's largest: blocks below it come from the heap
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
#endif
}

} // namespace

int main(int argc, char **argv) {
    keepFreedMemoryForReuse();
    std::vector<std::string> args(argv + 1, argv + argc);
    // Deeply nested files need a deep stack (util/large_stack.h).
    int status =
        yalta::runWithLargeStack([&] { return yalta::cli::runYalta(args, std::cout, std::cerr); });
    std::cout.flush();
    return status;
}
