#include "cli/cli_commands.h"
#include "util/allocator_policy.h"
#include "util/large_stack.h"

#include <iostream>
#include <string>
#include <vector>

int main(int argc, char **argv) {
    yalta::keepFreedMemoryForReuse();
    std::vector<std::string> args(argv + 1, argv + argc);
    // Deeply nested files need a deep stack (util/large_stack.h).
    int status =
        yalta::runWithLargeStack([&] { return yalta::cli::runYalta(args, std::cout, std::cerr); });
    std::cout.flush();
    return status;
}
