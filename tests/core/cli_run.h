#pragma once

// The yalta program run in-process, as the CLI tests drive it: its exit status and what
// it wrote on stdout and stderr.

#include "cli/cli_commands.h"

#include <sstream>
#include <string>
#include <vector>

namespace yalta::test {

struct CliRun {
    int status;
    std::string out;
    std::string err;
};

inline CliRun yaltaCli(const std::vector<std::string> &args) {
    std::ostringstream out, err;
    int status = cli::runYalta(args, out, err);
    return {status, out.str(), err.str()};
}

} // namespace yalta::test
