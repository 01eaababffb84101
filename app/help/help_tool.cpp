// yalta_help_tool: writes, at build time, the man pages and bash completions of yalta and
// yalta-studio from the tables their --help prints (program_help.cpp).
//   yalta_help_tool man|completion yalta|yalta-studio VERSION DATADIR OUT

#include "help/bash_completion.h"
#include "help/man_page.h"
#include "help/program_help.h"

#include <fstream>
#include <iostream>
#include <string>

int main(int argc, char **argv) {
    using namespace yalta::help;
    if (argc != 6) {
        std::cerr << "usage: yalta_help_tool man|completion yalta|yalta-studio VERSION DATADIR "
                     "OUT\n";
        return 2;
    }
    const std::string kind = argv[1];
    const std::string program = argv[2];
    if ((kind != "man" && kind != "completion")
        || (program != "yalta" && program != "yalta-studio")) {
        std::cerr << "yalta_help_tool: unknown kind or program\n";
        return 2;
    }
    const ProgramHelp &help = program == "yalta" ? yaltaHelp() : studioHelpTable();
    const std::string text = kind == "man" ? manPage(help, argv[3], argv[4]) : bashCompletion(help);
    std::ofstream out(argv[5], std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
        std::cerr << "yalta_help_tool: cannot write " << argv[5] << "\n";
        return 1;
    }
    return 0;
}
