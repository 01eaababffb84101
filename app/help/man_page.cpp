#include "help/man_page.h"

#include <cctype>

namespace yalta::help {

namespace {

// Text as roff reads it: backslashes and minus signs escaped, and a line that would start
// with a control character ('.' or '\'') protected.
std::string roff(const std::string &text) {
    std::string out;
    for (char c : text) {
        if (c == '\\')
            out += "\\e";
        else if (c == '-')
            out += "\\-";
        else
            out += c;
    }
    return out;
}

std::string line(const std::string &text) {
    std::string escaped = roff(text);
    if (!escaped.empty() && (escaped[0] == '.' || escaped[0] == '\''))
        escaped = "\\&" + escaped;
    return escaped + "\n";
}

std::string paragraphs(const std::string &text) {
    std::string out;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find("\n\n", start);
        if (end == std::string::npos)
            end = text.size();
        out += (out.empty() ? "" : ".PP\n") + line(text.substr(start, end - start));
        start = end + 2;
    }
    return out;
}

std::string synopsis(const ProgramHelp &program, const CommandHelp &command) {
    std::string head = command.name.empty() ? program.name : program.name + " " + command.name;
    std::string out;
    for (const std::string &s : command.synopses)
        out += ".B " + roff(head) + "\n" + line(s) + ".br\n";
    return out;
}

std::string options(const std::vector<OptionHelp> &list) {
    std::string out;
    for (const OptionHelp &option : list) {
        out += ".TP\n\\fB" + roff(option.names) + "\\fR";
        if (!option.value.empty())
            out += " \\fI" + roff(option.value) + "\\fR";
        out += "\n" + line(option.text);
    }
    return out;
}

std::string upper(std::string text) {
    for (char &c : text)
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return text;
}

} // namespace

std::string
manPage(const ProgramHelp &program, const std::string &version, const std::string &dataDir) {
    const bool hasCommands = !(program.commands.size() == 1 && program.commands[0].name.empty());
    std::string page = ".\\\" Generated from app/help/program_help.cpp, as the --help text is.\n";
    page += ".TH " + upper(program.name) + " 1 \"\" \"" + roff(program.name + " " + version)
            + "\" \"User Commands\"\n";
    page += ".SH NAME\n" + roff(program.name) + " \\- " + line(program.title);
    page += ".SH SYNOPSIS\n";
    for (const CommandHelp &command : program.commands)
        page += synopsis(program, command);
    if (hasCommands)
        page += ".B " + roff(program.name) + "\n\\fICOMMAND\\fR \\-\\-help\n.br\n.B "
                + roff(program.name) + "\n\\-\\-help | \\-\\-version\n";
    page += ".SH DESCRIPTION\n" + paragraphs(program.description);
    if (hasCommands) {
        page += ".SH COMMANDS\n";
        for (const CommandHelp &command : program.commands) {
            page += ".SS \"" + roff(program.name + " " + command.name) + "\"\n";
            page += synopsis(program, command);
            page += ".PP\n" + paragraphs(command.description);
            page += options(command.options);
        }
    }
    page += ".SH OPTIONS\n";
    page += options(hasCommands ? program.options : program.commands[0].options);
    page += ".SH \"EXIT STATUS\"\n" + line(program.exitStatus);
    if (!program.examples.empty()) {
        page += ".SH EXAMPLES\n.nf\n";
        for (const std::string &example : program.examples)
            page += line(example);
        page += ".fi\n";
    }
    page += ".SH FILES\n.TP\n" + line(dataDir + "/plans/")
            + "example plans, among them connecteurs.yalta, the report's connector assembly\n"
            + ".TP\n" + line(dataDir + "/default.world.json")
            + "the world compiled into yalta and yalta\\-studio, as a file to copy and edit "
              "for \\-\\-world\n";
    page += ".SH \"SEE ALSO\"\n";
    page += program.name == "yalta" ? ".BR yalta\\-studio (1)\n" : ".BR yalta (1)\n";
    return page;
}

} // namespace yalta::help
