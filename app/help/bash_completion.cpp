#include "help/bash_completion.h"

namespace yalta::help {

namespace {

std::string functionName(const std::string &program) {
    std::string name = "_" + program;
    for (char &c : name)
        if (c == '-')
            c = '_';
    return name;
}

// What to offer after the option: its choices, nothing for a number, else files (of the
// value's extension when it has one).
std::string valueCompletion(const OptionHelp &option) {
    const std::string &value = option.value;
    if (value.find('|') != std::string::npos) {
        std::string words = value;
        for (char &c : words)
            if (c == '|')
                c = ' ';
        return "COMPREPLY=($(compgen -W \"" + words + "\" -- \"$cur\"))";
    }
    if (value == "N" || value == "SECONDS")
        return ":";
    const std::size_t dot = value.rfind('.');
    return dot == std::string::npos ? "_filedir" : "_filedir " + value.substr(dot + 1);
}

// The body of one command's completion: a case on the previous word for values, then
// the options or plan files.
std::string commandCompletion(const CommandHelp &command, const std::string &indent) {
    std::string out = indent + "case \"$prev\" in\n";
    std::string words;
    for (const OptionHelp &option : command.options) {
        std::string names;
        for (const std::string &name : optionNames(option)) {
            names += (names.empty() ? "" : "|") + name;
            words += (words.empty() ? "" : " ") + name;
        }
        if (!option.value.empty())
            out += indent + "" + names + ") " + valueCompletion(option) + "; return ;;\n";
    }
    out += indent + "esac\n";
    out += indent + "if [[ $cur == -* ]]; then\n";
    out += indent + "    COMPREPLY=($(compgen -W \"" + words + "\" -- \"$cur\"))\n";
    out += indent + "else\n" + indent + "    _filedir yalta\n" + indent + "fi\n";
    return out;
}

} // namespace

std::string bashCompletion(const ProgramHelp &program) {
    const std::string function = functionName(program.name);
    std::string out = "# bash completion for " + program.name
                      + ", generated from the table of its --help (app/help/program_help.cpp)\n";
    out += function + "() {\n    local cur prev words cword\n    _init_completion || return\n";
    if (program.commands.size() == 1 && program.commands.front().name.empty()) {
        out += commandCompletion(program.commands.front(), "    ");
    } else {
        std::string commands;
        for (const CommandHelp &command : program.commands)
            commands += command.name + " ";
        for (const OptionHelp &option : program.options)
            for (const std::string &name : optionNames(option))
                commands += name + " ";
        commands.pop_back();
        out += "    if ((cword == 1)); then\n";
        out += "        COMPREPLY=($(compgen -W \"" + commands + "\" -- \"$cur\"))\n";
        out += "        return\n    fi\n    case \"${words[1]}\" in\n";
        for (const CommandHelp &command : program.commands)
            out += "    " + command.name + ")\n" + commandCompletion(command, "        ")
                   + "        ;;\n";
        out += "    esac\n";
    }
    out += "} &&\n    complete -F " + function + " " + program.name + "\n";
    return out;
}

} // namespace yalta::help
