#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace yalta::cli {

// `yalta simulate FILE [options]` (cli.md §1): args are those after "simulate".
int simulateCommand(const std::vector<std::string> &args, std::ostream &out, std::ostream &err);

} // namespace yalta::cli
