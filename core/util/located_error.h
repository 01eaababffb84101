#pragma once

#include <string>

namespace yalta {

// An error read from a file, said the way every refusal of a file is said (cli.md §1):
// "FILE:LINE:COL: error: MESSAGE" when the error begins with its place ("LINE:COL: ..."),
// else "FILE: error: MESSAGE". For the CLI and the studio alike.
std::string locatedError(const std::string &file, const std::string &error);

} // namespace yalta
