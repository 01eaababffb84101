#pragma once

#include "util/result.h"

#include <string>
#include <vector>

namespace yalta::studio {

// The command line of yalta-studio (cli.md §4), parsed before any QApplication exists so
// that --help, --version and --screenshot work without a display (DESIGN.md §4). Plain
// data filled by parseStudioOptions(); main() acts on it.
struct StudioOptions {
    bool help = false;
    bool version = false;
    bool run = false;       // open straight in Run mode
    std::string file;       // the plan to open; empty: an empty plan
    std::string world;      // --world W.json, for Run mode
    std::string script;     // --script S, for Run mode
    std::string screenshot; // --screenshot OUT.png: render the window there and exit
    std::string replay;     // --replay T.jsonl: replay that trace of FILE on its diagram
};

// Parses the arguments after the program name. Accepts `--opt VALUE` and `--opt=VALUE`,
// and `--` before a file whose name starts with '-'. The failure message is meant to be
// printed before the usage line.
Result<StudioOptions> parseStudioOptions(const std::vector<std::string> &args);

// Both from the table that also makes the man page (app/help/program_help.cpp).
std::string studioUsage(); // "usage: yalta-studio ..." on one line
std::string studioHelp();  // the --help text

} // namespace yalta::studio
