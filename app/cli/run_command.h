#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace yalta::cli {

// `yalta run FILE [options]` (cli.md §1): args are those after "run".
int runCommand(const std::vector<std::string> &args, std::ostream &out, std::ostream &err);

} // namespace yalta::cli
