#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace yalta::cli {

// Exit statuses of cli.md §1.
inline constexpr int kExitOk = 0;
inline constexpr int kExitErrors = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitNotCompleted = 3;

// The `yalta` program without its process: args excludes the program name. Output goes
// to out, diagnostics and usage to err. Used by main() and by the CLI tests.
int runYalta(const std::vector<std::string> &args, std::ostream &out, std::ostream &err);

} // namespace yalta::cli
