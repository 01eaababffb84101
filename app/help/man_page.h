#pragma once

#include "help/program_help.h"

#include <string>

namespace yalta::help {

// The program's man page, section 1, in roff (man macros), from the same table as its
// --help. dataDir is where the package installs the examples ("/usr/share/yalta").
std::string
manPage(const ProgramHelp &program, const std::string &version, const std::string &dataDir);

} // namespace yalta::help
