#pragma once

#include "help/program_help.h"

#include <string>

namespace yalta::help {

// A bash-completion script for the program, from the table of its --help: its commands,
// each command's options, and the values an option takes (program_help.h's OptionHelp).
// Uses bash-completion's _init_completion and _filedir.
std::string bashCompletion(const ProgramHelp &program);

} // namespace yalta::help
