#include "help/help_text.h"

#include <sstream>

namespace yalta::help {

namespace {

constexpr std::size_t kTextColumn = 22; // where an option's text starts

std::string commandPrefix(const ProgramHelp &program, const CommandHelp &command) {
    return command.name.empty() ? program.name : program.name + " " + command.name;
}

// The lines of the options table: names and value, then the text at kTextColumn (on the
// next line when the names are too wide).
std::string optionsText(const std::vector<OptionHelp> &options) {
    std::string text = "options:\n";
    for (const OptionHelp &option : options) {
        std::string head = "  " + option.names + (option.value.empty() ? "" : " " + option.value);
        std::string body = wrapText(option.text, kTextColumn);
        if (head.size() + 2 <= kTextColumn)
            text += head + body.substr(head.size());
        else
            text += head + "\n" + body;
    }
    return text;
}

} // namespace

std::string wrapText(const std::string &text, std::size_t indent, std::size_t width) {
    std::string out;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find("\n\n", start);
        if (end == std::string::npos)
            end = text.size();
        if (!out.empty())
            out += "\n";
        std::istringstream words(text.substr(start, end - start));
        std::string word;
        std::string line;
        while (words >> word) {
            if (!line.empty() && indent + line.size() + 1 + word.size() > width) {
                out += std::string(indent, ' ') + line + "\n";
                line.clear();
            }
            line += (line.empty() ? "" : " ") + word;
        }
        if (!line.empty())
            out += std::string(indent, ' ') + line + "\n";
        start = end + 2;
    }
    return out;
}

std::string usageText(const ProgramHelp &program, const CommandHelp &command) {
    std::string text;
    for (const std::string &synopsis : command.synopses)
        text += (text.empty() ? "usage: " : "       ") + commandPrefix(program, command) + " "
                + synopsis + "\n";
    return text;
}

std::string programHelpText(const ProgramHelp &program) {
    if (program.commands.size() == 1 && program.commands.front().name.empty())
        return commandHelpText(program, program.commands.front());
    std::string text = program.name + " - " + program.title + "\n\nusage:\n";
    for (const CommandHelp &command : program.commands)
        for (const std::string &synopsis : command.synopses)
            text += "  " + program.name + " " + command.name + " " + synopsis + "\n";
    text += "  " + program.name + " COMMAND --help\n  " + program.name + " --help | --version\n";
    text += "\ncommands:\n";
    for (const CommandHelp &command : program.commands) {
        std::string head = "  " + command.name;
        text += head + wrapText(command.summary, 12).substr(head.size());
    }
    text += "\n" + optionsText(program.options);
    text += "\nexit status:\n" + wrapText(program.exitStatus, 2);
    text += "\n'" + program.name + " COMMAND --help' describes a command; man " + program.name
            + " describes them all.\n";
    return text;
}

std::string commandHelpText(const ProgramHelp &program, const CommandHelp &command) {
    std::string text = usageText(program, command) + "\n";
    if (command.name.empty()) {
        text += program.name + " - " + program.title + "\n\n";
        text += wrapText(program.description, 0);
    } else {
        text += wrapText(command.summary, 0) + "\n" + wrapText(command.description, 0);
    }
    text += "\n" + optionsText(command.options);
    text += "\nexit status:\n" + wrapText(program.exitStatus, 2);
    return text;
}

} // namespace yalta::help
