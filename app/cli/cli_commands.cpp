#include "cli/cli_commands.h"

#include "cli/dot_writer.h"
#include "cli/run_command.h"
#include "cli/simulate_command.h"
#include "help/help_text.h"
#include "lang/analysis.h"
#include "lang/parser.h"
#include "lang/printer.h"
#include "util/files.h"

#include <ostream>

namespace yalta::cli {

namespace {

// The one-line reminder after a usage error; `yalta --help` has the rest.
const char *const kUsage = "usage: yalta check|fmt|graph|run|simulate ... (yalta --help, yalta "
                           "COMMAND --help)";

bool asksForHelp(const std::vector<std::string> &args) {
    for (const std::string &arg : args)
        if (arg == "--help" || arg == "-h")
            return true;
    return false;
}

int usageError(std::ostream &err, const std::string &message) {
    err << "yalta: " << message << "\n" << kUsage << "\n";
    return kExitUsage;
}

// Reads a plan file; a read failure is reported as a diagnostic of that file.
bool load(const std::string &path, std::string &text, std::ostream &err) {
    Result<std::string> read = readFile(path);
    if (!read) {
        if (read.error().rfind("file larger", 0) == 0)
            err << path << ":1:1: error: " << read.error() << ": the file is refused\n";
        else
            err << "yalta: " << read.error() << "\n";
        return false;
    }
    text = std::move(read).value();
    return true;
}

void report(const std::string &path, const lang::Diagnostics &diagnostics, std::ostream &err) {
    for (const lang::Diagnostic &d : diagnostics)
        err << lang::formatDiagnostic(path, d) << "\n";
}

int check(const std::vector<std::string> &files, std::ostream &err) {
    if (files.empty())
        return usageError(err, "check needs at least one FILE");
    bool anyErrors = false;
    for (const std::string &path : files) {
        std::string text;
        if (!load(path, text, err)) {
            anyErrors = true;
            continue;
        }
        lang::Analysis analysis = lang::analyze(text);
        report(path, analysis.diagnostics, err);
        anyErrors = anyErrors || lang::hasErrors(analysis.diagnostics);
    }
    return anyErrors ? kExitErrors : kExitOk;
}

int fmt(const std::vector<std::string> &args, std::ostream &out, std::ostream &err) {
    bool checkOnly = false;
    bool inPlace = false;
    std::vector<std::string> files;
    for (const std::string &arg : args) {
        if (arg == "--check")
            checkOnly = true;
        else if (arg == "-i")
            inPlace = true;
        else if (!arg.empty() && arg[0] == '-' && arg != "-")
            return usageError(err, "unknown option '" + arg + "' for fmt");
        else
            files.push_back(arg);
    }
    if (files.size() != 1)
        return usageError(err, "fmt takes one FILE");
    if (checkOnly && inPlace)
        return usageError(err, "fmt takes --check or -i, not both");
    const std::string &path = files.front();
    std::string text;
    if (!load(path, text, err))
        return kExitErrors;
    // Formatting needs a complete syntax tree; the static checks do not matter to it.
    lang::ParseResult parsed = lang::parse(text);
    if (lang::hasErrors(parsed.diagnostics)) {
        report(path, parsed.diagnostics, err);
        return kExitErrors;
    }
    std::string canonical = lang::print(parsed.program);
    if (checkOnly) {
        if (canonical == text)
            return kExitOk;
        err << path << ": not in canonical form (yalta fmt -i " << path << " rewrites it)\n";
        return kExitErrors;
    }
    if (inPlace) {
        if (canonical == text)
            return kExitOk;
        Status written = writeFileAtomically(path, canonical);
        if (!written) {
            err << "yalta: " << written.error() << "\n";
            return kExitErrors;
        }
        return kExitOk;
    }
    out << canonical;
    return kExitOk;
}

int graph(const std::vector<std::string> &args, std::ostream &out, std::ostream &err) {
    if (args.size() != 1)
        return usageError(err, "graph takes one FILE");
    std::string text;
    if (!load(args.front(), text, err))
        return kExitErrors;
    lang::Analysis analysis = lang::analyze(text);
    report(args.front(), analysis.diagnostics, err);
    if (lang::hasErrors(analysis.diagnostics))
        return kExitErrors;
    out << writeSyncGraphsDot(analysis.program);
    return kExitOk;
}

} // namespace

int runYalta(const std::vector<std::string> &args, std::ostream &out, std::ostream &err) {
    if (args.empty())
        return usageError(err, "no command given");
    const std::string &command = args.front();
    std::vector<std::string> rest(args.begin() + 1, args.end());
    const help::ProgramHelp &yalta = help::yaltaHelp();
    if (command == "--help" || command == "-h" || command == "help") {
        const help::CommandHelp *topic = rest.empty() ? nullptr : help::findCommand(yalta, rest[0]);
        if (!rest.empty() && !topic)
            return usageError(err, "no help on '" + rest[0] + "': not a command");
        out << (topic ? help::commandHelpText(yalta, *topic) : help::programHelpText(yalta));
        return kExitOk;
    }
    if (const help::CommandHelp *known = help::findCommand(yalta, command);
        known && asksForHelp(rest)) {
        out << help::commandHelpText(yalta, *known);
        return kExitOk;
    }
    if (command == "--version") {
        out << "yalta " << YALTA_VERSION << "\n";
        return kExitOk;
    }
    if (command == "check")
        return check(rest, err);
    if (command == "fmt")
        return fmt(rest, out, err);
    if (command == "graph")
        return graph(rest, out, err);
    if (command == "run")
        return runCommand(rest, out, err);
    if (command == "simulate")
        return simulateCommand(rest, out, err);
    return usageError(err, "unknown command '" + command + "'");
}

} // namespace yalta::cli
