#pragma once

#include <string>
#include <vector>

namespace yalta::help {

// One option as --help and the man page show it. names is "--world" or "-h, --help";
// value names its argument ("W.json", "N", "min|mid|max"), empty for a flag. The bash
// completion reads value too: a '|' lists the choices, an extension ("W.json") filters
// the files offered, N and SECONDS are numbers.
struct OptionHelp {
    std::string names;
    std::string value;
    std::string text;
};

// One subcommand of a program (or the whole of a program without any: name empty).
// synopses are the usage lines after "PROGRAM NAME "; description is paragraphs
// separated by blank lines.
struct CommandHelp {
    std::string name;
    std::vector<std::string> synopses;
    std::string summary;
    std::string description;
    std::vector<OptionHelp> options;
};

// What a program says about itself: the one source of its --help texts, its man page and
// its bash completion (so that they cannot drift apart). Plain data, no Qt.
struct ProgramHelp {
    std::string name;
    std::string title; // the man page's NAME line, after "name - "
    std::string description;
    std::vector<CommandHelp> commands;
    std::vector<OptionHelp> options; // the program's own: --help, --version
    std::string exitStatus;
    std::vector<std::string> examples; // "command  # what it does"
};

const ProgramHelp &yaltaHelp();
const ProgramHelp &studioHelpTable();

// The named command of program, or nullptr.
const CommandHelp *findCommand(const ProgramHelp &program, const std::string &name);

// Each name of an option: "-h, --help" gives "-h" and "--help".
std::vector<std::string> optionNames(const OptionHelp &option);

} // namespace yalta::help
