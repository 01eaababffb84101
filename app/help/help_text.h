#pragma once

#include "help/program_help.h"

#include <string>

namespace yalta::help {

// The --help texts, laid out for an 80-column terminal from the tables of program_help.h.

// "usage: PROGRAM COMMAND SYNOPSIS", one line per synopsis (continuation lines indented).
std::string usageText(const ProgramHelp &program, const CommandHelp &command);

// `PROGRAM --help`: for a program with commands, each command's synopses and summary and
// the program's options; for one without, its command's help.
std::string programHelpText(const ProgramHelp &program);

// `PROGRAM COMMAND --help`: usage, description, options, exit status.
std::string commandHelpText(const ProgramHelp &program, const CommandHelp &command);

// text's paragraphs (separated by blank lines) wrapped to width, each line indented.
std::string wrapText(const std::string &text, std::size_t indent, std::size_t width = 80);

} // namespace yalta::help
