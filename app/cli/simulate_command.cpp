#include "cli/simulate_command.h"

#include "cli/cli_arguments.h"
#include "cli/cli_commands.h"
#include "cli/cli_inputs.h"
#include "help/help_text.h"
#include "lang/analysis.h"
#include "sim/explorer.h"
#include "sim/simulation_csv.h"
#include "sim/simulation_json.h"
#include "sim/svg_chart.h"
#include "util/files.h"

#include <optional>
#include <ostream>

namespace yalta::cli {

namespace {

struct SimulateOptions {
    std::string file;
    std::optional<std::string> world;
    std::optional<std::string> script;
    std::optional<std::string> json;
    std::optional<std::string> csv;
    std::optional<std::string> svg;
    bool explore = false;
    long long budget = 10'000;
    sim::SimOptions sim;
};

int usage(std::ostream &err, const std::string &message) {
    const help::ProgramHelp &yalta = help::yaltaHelp();
    err << "yalta: " << message << "\n"
        << help::usageText(yalta, *help::findCommand(yalta, "simulate"));
    return kExitUsage;
}

// Parses the options; a usage error is returned as its message.
std::optional<std::string> parseOptions(const std::vector<std::string> &args,
                                        SimulateOptions &options) {
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string &arg = args[i];
        std::string v;
        auto value = [&] {
            if (i + 1 >= args.size())
                return false;
            v = args[++i];
            return true;
        };
        if (arg == "--explore") {
            options.explore = true;
        } else if (arg == "--world" || arg == "--script" || arg == "--json" || arg == "--csv"
                   || arg == "--svg") {
            if (!value())
                return arg + " needs a file";
            (arg == "--world"    ? options.world
             : arg == "--script" ? options.script
             : arg == "--json"   ? options.json
             : arg == "--csv"    ? options.csv
                                 : options.svg) = v;
        } else if (arg == "--durations") {
            std::optional<sim::DurationMode> mode;
            if (value())
                mode = sim::durationModeFromName(v);
            if (!mode)
                return "--durations takes min, mid or max";
            options.sim.durations = *mode;
        } else if (arg == "--budget") {
            if (!value() || !parseNumber(v, options.budget) || options.budget < 1)
                return "--budget needs a positive whole number of executions";
        } else if (arg == "--max-steps") {
            if (!value() || !parseNumber(v, options.sim.maxSteps) || options.sim.maxSteps < 1)
                return "--max-steps needs a positive whole number";
        } else if (arg == "--max-time") {
            double seconds = 0;
            if (!value() || !parseNumber(v, seconds) || seconds < 0)
                return "--max-time needs a number of seconds, 0 or more";
            options.sim.maxTime = seconds;
        } else if (!arg.empty() && arg[0] == '-') {
            return "unknown option '" + arg + "' for simulate";
        } else if (options.file.empty()) {
            options.file = arg;
        } else {
            return "simulate takes one FILE";
        }
    }
    if (options.file.empty())
        return "simulate needs a FILE";
    return std::nullopt;
}

bool writeOutput(const std::optional<std::string> &path,
                 const std::string &text,
                 std::ostream &err) {
    if (!path)
        return true;
    Status written = writeFileAtomically(*path, text);
    if (!written)
        err << "yalta: " << written.error() << "\n";
    return written.ok();
}

// The choices of one execution; a long list (a loop's) keeps its first and last few.
std::string choicesText(const std::vector<sim::Decision> &choices) {
    constexpr std::size_t kHead = 4;
    constexpr std::size_t kTail = 8;
    if (choices.empty())
        return "(no choice)";
    std::string text;
    for (std::size_t i = 0; i < choices.size(); ++i) {
        if (choices.size() > kHead + kTail + 1 && i == kHead) {
            text += ", ... " + std::to_string(choices.size() - kHead - kTail) + " more";
            i = choices.size() - kTail;
        }
        text += (text.empty() ? "" : ", ") + sim::describe(choices[i]);
    }
    return text;
}

// What people read: the outcome, each failure, and with --explore the search's account.
void summary(std::ostream &os,
             const sim::SimulationResult &result,
             const std::optional<sim::ExploreResult> &explored) {
    if (explored) {
        os << "explored " << explored->executions << " execution"
           << (explored->executions == 1 ? "" : "s") << "\n";
        if (explored->found) {
            os << "witness: " << choicesText(explored->shown.decisions) << "\n";
        } else {
            for (const sim::ExploredFailure &f : explored->failures)
                os << "  " << choicesText(f.choices) << ": " << sim::simOutcomeName(f.outcome)
                   << ": " << f.why << "\n";
            if (explored->budgetExhausted)
                os << "no good execution within the budget (--budget)\n";
            else if (explored->limitReached)
                os << "no good execution found: an execution reached the limit, and the search "
                      "stops there (--max-steps, --max-time)\n";
            else
                os << "no good execution: every choice fails\n";
        }
    }
    os << sim::simOutcomeName(result.outcome) << " at time " << expr::numberText(result.endTime)
       << " after " << result.steps << " reactions";
    if (!result.detail.empty())
        os << ": " << result.detail;
    os << "\n";
    for (const sim::PreFailure &f : result.failures)
        os << "  failure: " << f.action << " at " << expr::numberText(f.time) << ": " << f.why
           << "\n";
}

} // namespace

int simulateCommand(const std::vector<std::string> &args, std::ostream &out, std::ostream &err) {
    SimulateOptions options;
    if (std::optional<std::string> wrong = parseOptions(args, options))
        return usage(err, *wrong);
    options.sim.chooseDurations = options.explore;

    Result<std::string> text = readFile(options.file);
    if (!text) {
        err << "yalta: " << text.error() << "\n";
        return kExitErrors;
    }
    lang::Analysis analysis = lang::analyze(text.value());
    for (const lang::Diagnostic &d : analysis.diagnostics)
        err << lang::formatDiagnostic(options.file, d) << "\n";
    if (lang::hasErrors(analysis.diagnostics))
        return kExitErrors;
    if (analysis.program.isCheckpoint())
        return usage(err, "simulate runs a plan from its start: a checkpoint is not simulated");

    std::optional<script::EnvironmentScript> script;
    if (options.script) {
        script = readScriptOption(*options.script, err);
        if (!script)
            return kExitErrors;
    }

    // Read once to refuse a bad world with its reason; each execution reads its own copy.
    std::optional<kb::WorldFile> world = readWorldOption(options.world, err);
    if (!world)
        return kExitErrors;
    nlohmann::json worldJson = kb::worldJson(world->kb, world->faults);

    auto program = std::make_shared<lang::Program>(std::move(analysis.program));
    sim::Simulator simulator(program, std::move(worldJson), std::move(script), options.sim);
    std::optional<sim::ExploreResult> explored;
    sim::SimulationResult result;
    if (options.explore) {
        Result<sim::ExploreResult> search = sim::Explorer(simulator, options.budget).explore();
        if (!search) {
            printLocated(err, options.script.value_or("script"), search.error());
            return kExitErrors;
        }
        explored = std::move(search).value();
        result = explored->shown.result;
    } else {
        Result<sim::Execution> run = simulator.run();
        if (!run) {
            printLocated(err, options.script.value_or("script"), run.error());
            return kExitErrors;
        }
        result = std::move(run).value().result;
    }

    std::string json = sim::simulationJson(result, explored ? &result.branches : nullptr);
    if (!writeOutput(options.json, json, err)
        || !writeOutput(options.csv, sim::simulationCsv(result), err)
        || !writeOutput(options.svg, sim::svgChart(*program, result), err))
        return kExitErrors;
    // The JSON goes to stdout unless it has a file; then stdout has the summary, which
    // otherwise goes to stderr beside the diagnostics.
    if (options.json) {
        summary(out, result, explored);
    } else {
        out << json;
        summary(err, result, explored);
    }
    bool good = explored ? explored->found : result.completed();
    return good ? kExitOk : kExitNotCompleted;
}

} // namespace yalta::cli
