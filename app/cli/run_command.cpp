#include "cli/run_command.h"

#include "cli/cli_arguments.h"
#include "cli/cli_commands.h"
#include "cli/cli_inputs.h"
#include "control/embedded_run.h"
#include "control/scripted_run.h"
#include "control/world_checkpoint.h"
#include "help/help_text.h"
#include "lang/analysis.h"
#include "lang/printer.h"
#include "script/environment_script.h"
#include "util/files.h"

#ifdef YALTA_WITH_ROBOT
#include "robot/robot_run.h"
#endif

#include <fstream>
#include <optional>
#include <ostream>

namespace yalta::cli {

namespace {

struct RunOptions {
    std::string file;
    std::optional<std::string> script;
    std::optional<std::string> trace;
    std::optional<std::string> checkpoint;
    std::optional<std::string> world;
    std::optional<std::string> robot;  // ws://HOST:9090
    std::optional<std::string> bridge; // B.bridge.json
    bool noWorld = false;
    control::RunLimits limits;
};

int usage(std::ostream &err, const std::string &message) {
    const help::ProgramHelp &yalta = help::yaltaHelp();
    err << "yalta: " << message << "\n" << help::usageText(yalta, *help::findCommand(yalta, "run"));
    return kExitUsage;
}

} // namespace

int runCommand(const std::vector<std::string> &args, std::ostream &out, std::ostream &err) {
    RunOptions options;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string &arg = args[i];
        auto value = [&](std::string &into) {
            if (i + 1 >= args.size())
                return false;
            into = args[++i];
            return true;
        };
        std::string v;
        if (arg == "--no-world") {
            options.noWorld = true;
        } else if (arg == "--script" || arg == "--trace" || arg == "--checkpoint"
                   || arg == "--world") {
            if (!value(v))
                return usage(err, arg + " needs a file");
            (arg == "--script"       ? options.script
             : arg == "--trace"      ? options.trace
             : arg == "--checkpoint" ? options.checkpoint
                                     : options.world) = v;
        } else if (arg == "--robot" || arg == "--bridge") {
            if (!value(v))
                return usage(
                    err,
                    arg + (arg == "--robot" ? " needs a URL (ws://HOST:9090)" : " needs a file"));
            (arg == "--robot" ? options.robot : options.bridge) = v;
        } else if (arg == "--stop-at-step") {
            long long step = 0;
            if (!value(v) || !parseNumber(v, step) || step < 0)
                return usage(err, "--stop-at-step needs a whole number, 0 or more");
            options.limits.stopAtStep = step;
        } else if (arg == "--max-steps") {
            if (!value(v) || !parseNumber(v, options.limits.maxSteps)
                || options.limits.maxSteps < 1)
                return usage(err, "--max-steps needs a positive whole number");
        } else if (arg == "--max-time") {
            double seconds = 0;
            if (!value(v) || !parseNumber(v, seconds) || seconds < 0)
                return usage(err, "--max-time needs a number of seconds, 0 or more");
            options.limits.maxTime = seconds;
        } else if (!arg.empty() && arg[0] == '-') {
            return usage(err, "unknown option '" + arg + "' for run");
        } else if (options.file.empty()) {
            options.file = arg;
        } else {
            return usage(err, "run takes one FILE");
        }
    }
    if (options.file.empty())
        return usage(err, "run needs a FILE");
    if (options.limits.stopAtStep && !options.checkpoint)
        return usage(err, "--stop-at-step needs --checkpoint C.yalta (where to write the run)");
    if (options.noWorld && options.world)
        return usage(err, "--world and --no-world exclude each other");
    if (options.robot.has_value() != options.bridge.has_value())
        return usage(err, "--robot and --bridge go together");
    if (options.robot && (options.noWorld || options.checkpoint))
        return usage(err, std::string(options.noWorld ? "--no-world" : "--checkpoint")
                              + " cannot go with --robot");
#ifdef YALTA_WITH_ROBOT
    std::optional<robot::BridgeFile> bridge;
    if (options.bridge) {
        // Checked whole before anything runs (docs/bridge.md).
        Result<robot::BridgeFile> read = robot::readBridgeFile(*options.bridge);
        if (!read) {
            err << read.error() << "\n";
            return kExitErrors;
        }
        bridge = std::move(read).value();
    }
#else
    if (options.robot)
        return usage(err, "--robot needs Qt WebSockets: this yalta was built with "
                          "-DYALTA_CORE_ONLY=ON (docs/decisions.md)");
#endif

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

    script::EnvironmentScript script;
    if (options.script) {
        std::optional<script::EnvironmentScript> read = readScriptOption(*options.script, err);
        if (!read)
            return kExitErrors;
        script = std::move(*read);
    }

    std::optional<kb::WorldFile> world;
    if (!options.noWorld) {
        world = readWorldOption(options.world, err);
        if (!world)
            return kExitErrors;
    }

    std::ofstream traceFile;
    if (options.trace) {
        traceFile.open(*options.trace, std::ios::binary | std::ios::trunc);
        if (!traceFile) {
            err << "yalta: cannot write the trace to '" << *options.trace << "'\n";
            return kExitErrors;
        }
    }
    control::TraceWriter trace(options.trace ? static_cast<std::ostream &>(traceFile) : out);
    script::ScriptedEnvironment environment(std::move(script));
    auto program = std::make_shared<lang::Program>(std::move(analysis.program));
#ifdef YALTA_WITH_ROBOT
    if (bridge) {
        if (program->isCheckpoint())
            return usage(err, "a checkpoint cannot run with --robot");
        robot::RobotRunResult onRobot =
            robot::runOnRobot(program, std::move(*world), *bridge, *options.robot,
                              options.script ? &environment : nullptr, options.limits, trace);
        if (!onRobot.linkError.empty()) {
            err << "yalta: " << onRobot.linkError << "\n";
            return kExitErrors;
        }
        if (onRobot.run.outcome == control::Outcome::ScriptError) {
            printLocated(err, options.script.value_or("script"), onRobot.run.error);
            return kExitErrors;
        }
        return onRobot.run.outcome == control::Outcome::Completed ? kExitOk : kExitNotCompleted;
    }
#endif
    control::RunResult result =
        world ? control::runEmbedded(program, std::move(*world),
                                     options.script ? &environment : nullptr, options.limits, trace,
                                     options.checkpoint.has_value())
              : control::runScripted(program, environment, options.limits, trace,
                                     options.checkpoint.has_value());
    auto located = [&](const std::string &file, const std::string &error) {
        printLocated(err, file, error);
        return kExitErrors;
    };
    if (result.outcome == control::Outcome::ScriptError)
        return located(options.script.value_or("script"), result.error);
    if (result.outcome == control::Outcome::BadCheckpoint)
        return located(options.file, result.error);
    if (result.recovered && (result.step > 0 || world))
        err << "yalta: " << options.file
            << (world ? ": the world file is not the one saved with this checkpoint, or the "
                        "script is another: recovery, the waiting nodes ask again "
                        "(semantics.md §8)\n"
                      : ": the checkpoint holds no progress of this script: recovery, the "
                        "waiting nodes ask again (semantics.md §8)\n");
    if (!result.checkpointError.empty()) {
        err << "yalta: no checkpoint written: " << result.checkpointError << "\n";
        return kExitErrors;
    }
    if (result.worldCheckpoint) {
        const std::string worldFile = control::checkpointWorldFile(*options.checkpoint);
        Status written = writeFileAtomically(worldFile, *result.worldCheckpoint);
        if (!written) {
            err << "yalta: " << written.error() << "\n";
            return kExitErrors;
        }
    }
    if (result.checkpoint) {
        Status written = writeFileAtomically(*options.checkpoint, lang::print(*result.checkpoint));
        if (!written) {
            err << "yalta: " << written.error() << "\n";
            return kExitErrors;
        }
    }
    return result.outcome == control::Outcome::Completed ? kExitOk : kExitNotCompleted;
}

} // namespace yalta::cli
