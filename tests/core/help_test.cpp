// The help table of app/help is the one source of --help, the man pages and the bash
// completions: these tests hold it to the argument parsers and to what it generates.

#include "cli_run.h"
#include "help/bash_completion.h"
#include "help/help_text.h"
#include "help/man_page.h"
#include "help/program_help.h"

#include <fstream>
#include <gtest/gtest.h>
#include <regex>
#include <set>
#include <sstream>

using namespace yalta;
using namespace yalta::help;
using namespace yalta::test;

namespace {

// Every option name a table lists, for one command or for the program.
std::set<std::string> namesOf(const std::vector<OptionHelp> &options) {
    std::set<std::string> names;
    for (const OptionHelp &option : options)
        for (const std::string &name : optionNames(option))
            names.insert(name);
    return names;
}

// The option names a parser's source compares arguments with: its "--name" and "-x"
// string literals.
std::set<std::string> optionLiterals(const std::string &file) {
    std::ifstream in(std::string(YALTA_SOURCE_DIR) + "/" + file);
    EXPECT_TRUE(in) << file;
    std::stringstream text;
    text << in.rdbuf();
    const std::string source = text.str();
    std::set<std::string> names;
    const std::regex literal("\"(--?[a-z][a-z-]*)\"");
    for (auto it = std::sregex_iterator(source.begin(), source.end(), literal);
         it != std::sregex_iterator(); ++it)
        names.insert((*it)[1]);
    return names;
}

// A value the option's parser takes (a missing file is fine: it is refused later).
std::string sampleValue(const OptionHelp &option) {
    if (option.value == "N" || option.value == "SECONDS")
        return "1";
    if (option.value.find('|') != std::string::npos)
        return option.value.substr(0, option.value.find('|'));
    return "/nonexistent/yalta-help-test." + option.value;
}

} // namespace

TEST(HelpTest, everyCommandPrintsItsHelp) {
    for (const CommandHelp &command : yaltaHelp().commands) {
        for (const char *flag : {"--help", "-h"}) {
            CliRun run = yaltaCli({command.name, flag});
            EXPECT_EQ(run.status, 0) << command.name;
            EXPECT_EQ(run.out, commandHelpText(yaltaHelp(), command));
            for (const std::string &name : namesOf(command.options))
                EXPECT_NE(run.out.find(name), std::string::npos) << command.name << " " << name;
        }
        CliRun topic = yaltaCli({"help", command.name});
        EXPECT_EQ(topic.out, commandHelpText(yaltaHelp(), command));
    }
    CliRun top = yaltaCli({"--help"});
    EXPECT_EQ(top.status, 0);
    EXPECT_EQ(top.out, programHelpText(yaltaHelp()));
    EXPECT_EQ(top.out.find("arrive with their issues"), std::string::npos);
}

TEST(HelpTest, theParserAcceptsEveryOptionTheHelpLists) {
    for (const CommandHelp &command : yaltaHelp().commands) {
        for (const OptionHelp &option : command.options) {
            if (option.names == "-h, --help")
                continue;
            std::vector<std::string> args{command.name, optionNames(option).back()};
            if (!option.value.empty())
                args.push_back(sampleValue(option));
            args.push_back("/nonexistent/yalta-help-test.yalta");
            CliRun run = yaltaCli(args);
            EXPECT_EQ(run.err.find("unknown option"), std::string::npos)
                << command.name << " " << option.names << ": " << run.err;
        }
    }
    EXPECT_NE(yaltaCli({"run", "--no-such-option", "x.yalta"}).err.find("unknown option"),
              std::string::npos);
}

TEST(HelpTest, theHelpListsEveryOptionTheParserCompares) {
    const ProgramHelp &yalta = yaltaHelp();
    auto listed = [&](std::initializer_list<const char *> commands, bool program) {
        std::set<std::string> names = program ? namesOf(yalta.options) : std::set<std::string>{};
        for (const char *name : commands) {
            std::set<std::string> more = namesOf(findCommand(yalta, name)->options);
            names.insert(more.begin(), more.end());
        }
        return names;
    };
    auto expectListed = [](const std::string &file, const std::set<std::string> &names) {
        for (const std::string &literal : optionLiterals(file))
            EXPECT_TRUE(names.count(literal))
                << file << " compares '" << literal << "', which its --help does not list";
    };
    expectListed("app/cli/run_command.cpp", listed({"run"}, false));
    expectListed("app/cli/simulate_command.cpp", listed({"simulate"}, false));
    expectListed("app/cli/cli_commands.cpp", listed({"check", "fmt", "graph"}, true));
    const std::set<std::string> studio = namesOf(studioHelpTable().commands.front().options);
    expectListed("app/studio/studio_options.cpp", studio);
    EXPECT_FALSE(optionLiterals("app/studio/studio_options.cpp").empty());
}

TEST(HelpTest, theManPagesAndCompletionsNameEveryOption) {
    for (const ProgramHelp *program : {&yaltaHelp(), &studioHelpTable()}) {
        const std::string page = manPage(*program, YALTA_VERSION, "/usr/share/yalta");
        const std::string completion = bashCompletion(*program);
        EXPECT_EQ(page.find(".TH "), page.find('\n') + 1) << program->name;
        EXPECT_NE(completion.find("complete -F"), std::string::npos);
        std::set<std::string> names = namesOf(program->options);
        for (const CommandHelp &command : program->commands) {
            std::set<std::string> more = namesOf(command.options);
            names.insert(more.begin(), more.end());
            if (!command.name.empty()) {
                EXPECT_NE(page.find(".SS \"" + program->name + " " + command.name + "\""),
                          std::string::npos);
                EXPECT_NE(completion.find("    " + command.name + ")\n"), std::string::npos);
            }
        }
        for (const std::string &name : names) {
            std::string escaped;
            for (char c : name)
                escaped += c == '-' ? std::string("\\-") : std::string(1, c);
            EXPECT_NE(page.find(escaped), std::string::npos)
                << program->name << "(1) lacks " << name;
            EXPECT_NE(completion.find(name), std::string::npos) << name;
        }
    }
}

TEST(HelpTest, helpLinesFitAnEightyColumnTerminal) {
    std::vector<std::string> texts{programHelpText(yaltaHelp())};
    for (const CommandHelp &command : yaltaHelp().commands)
        texts.push_back(commandHelpText(yaltaHelp(), command));
    for (const std::string &text : texts) {
        std::istringstream lines(text);
        for (std::string line; std::getline(lines, line);)
            EXPECT_LE(line.size(), 80u) << line;
    }
}
