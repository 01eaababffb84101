#include "help/program_help.h"

namespace yalta::help {

namespace {

const OptionHelp kHelpOption{"-h, --help", "", "print this help and exit"};

const char *const kExitStatus = "0 success; 1 errors in a file (syntax, static checks, a file "
                                "that cannot be read, a script error); 2 a usage error; 3 a run "
                                "that did not complete (stalled, deadlock, limit), or a "
                                "simulation without a good execution. Warnings alone exit 0.";

CommandHelp checkCommand() {
    return {"check",
            {"FILE..."},
            "parse and check plans; diagnostics on stderr",
            "Parses and checks each FILE and prints every diagnostic on stderr, in file order, as "
            "FILE:LINE:COL: error: MESSAGE (or warning:). It keeps going after an error; after "
            "a syntax error it leaves out the unused-declaration warnings. Exit 1 if any file "
            "has an error.",
            {kHelpOption}};
}

CommandHelp fmtCommand() {
    return {"fmt",
            {"FILE", "--check FILE", "-i FILE"},
            "print a plan's canonical text, check it, or rewrite the file with it",
            "Prints the canonical text of FILE on stdout. A file with unknown names still "
            "formats; a file with a syntax error is reported and left untouched.",
            {{"--check", "", "print nothing; exit 1 if FILE is not in canonical form"},
             {"-i", "",
              "rewrite FILE in canonical form, atomically (a temporary file beside it, "
              "renamed over it)"},
             kHelpOption}};
}

CommandHelp graphCommand() {
    return {"graph",
            {"FILE"},
            "every par's synchronisation graph, in Graphviz DOT",
            "Writes one DOT cluster per par (the plan's and each composite class's) on stdout: "
            "sequence edges solid, before rules dashed, each with pair one undirected double "
            "line. A file with errors gives no graph. Example: yalta graph FILE | dot -Tsvg > "
            "g.svg",
            {kHelpOption}};
}

CommandHelp runCommand() {
    return {
        "run",
        {"FILE [--world W.json | --no-world] [--script S]",
         "FILE ... [--trace T.jsonl] [--max-steps N] [--max-time SECONDS]",
         "FILE ... [--checkpoint C.yalta [--stop-at-step N]]",
         "FILE ... --robot ws://HOST:9090 --bridge B.bridge.json"},
        "execute a plan; the JSONL trace on stdout",
        "Executes the plan on a simulated clock, as fast as possible, and writes its JSON Lines "
        "trace, one JSON object a line, written as the run goes (a run that stops keeps its "
        "trace). By default the plan runs through the execution controller against the "
        "embedded world (the knowledge base, inference engine and simulated robot of "
        "default.world.json, compiled in); --world gives another, --no-world none, so that only "
        "the environment script answers.\n\n"
        "A checkpoint (--checkpoint) is itself a plan file: yalta run C.yalta [--world "
        "C.world.json], with the same --script, continues the run where it stopped. Without a "
        "script, an alternative or an event that nothing answers leaves the plan stalled: exit "
        "3, and the trace's last line says what it waits for.\n\n"
        "With --robot and --bridge, the plan runs on a ROS 2 robot through rosbridge v2 on robot "
        "(wall-clock) time: the bridge file maps each primitive to an action or a service and "
        "the KB's attributes to topics (docs/bridge.md); a malformed bridge file is an error "
        "and nothing runs.",
        {{"--world", "W.json", "the initial knowledge base and world (default: the embedded one)"},
         {"--no-world", "", "no embedded environment: only the script answers (excludes --world)"},
         {"--script", "S",
          "an environment script (lines such as 'on Qact(*, pre) send Ract($1, ok)' and "
          "'at 5 send Revent(door)'); its lines take precedence over the world"},
         {"--trace", "T.jsonl", "write the trace to T.jsonl instead of stdout"},
         {"--max-steps", "N",
          "stop as limit (exit 3) after reaction N (default 1000000; a resumed run counts on "
          "from its checkpoint's step)"},
         {"--max-time", "SECONDS", "stop as limit before a reaction whose time would pass SECONDS"},
         {"--checkpoint", "C.yalta",
          "at the end of the run, write a checkpoint: the plan with its states and the "
          "environment's progress to C.yalta and, with a world, the knowledge base and world to "
          "C.world.json"},
         {"--stop-at-step", "N",
          "with --checkpoint: write it after reaction N, and end the run there as limit"},
         {"--robot", "URL",
          "run on the robot behind the rosbridge server at URL (ws://HOST:9090), with --bridge"},
         {"--bridge", "B.bridge.json",
          "the bridge file mapping the plan's primitives and KB attributes onto the robot"},
         kHelpOption}};
}

CommandHelp simulateCommand() {
    return {"simulate",
            {"FILE [--world W.json] [--script S]", "FILE ... [--durations min|mid|max]",
             "FILE ... [--explore [--budget N]]", "FILE ... [--json OUT] [--csv OUT] [--svg OUT]",
             "FILE ... [--max-steps N] [--max-time SECONDS]"},
            "temporal simulation against the symbolic world",
            "Runs the plan's interpreter against a symbolic world (facts and effects only, no "
            "geometry): each action takes its nominal duration, events and operator answers "
            "come from the script. The JSON result (every action's interval, every fact's truth "
            "intervals, every precondition failure) goes to stdout and a summary to stderr; "
            "with --json, the summary goes to stdout. Exit 3 if the execution (with --explore: "
            "every execution searched) is not good.",
            {{"--world", "W.json", "the initial knowledge base (default: the embedded world)"},
             {"--script", "S", "an environment script for events and operator answers"},
             {"--durations", "min|mid|max",
              "each action's duration: the bound of its interval or its middle (default mid)"},
             {"--json", "OUT", "write the JSON result to OUT"},
             {"--csv", "OUT", "write the intervals as CSV to OUT"},
             {"--svg", "OUT", "write a Gantt chart of actions and facts to OUT"},
             {"--explore", "",
              "search the alternatives' choices and the duration bounds for an execution in "
              "which every precondition holds and the plan completes; prints the witness "
              "choices, or why each choice fails"},
             {"--budget", "N", "with --explore: at most N executions (default 10000)"},
             {"--max-steps", "N", "stop an execution as limit after N reactions (default 100000)"},
             {"--max-time", "SECONDS",
              "stop an execution as limit before a reaction whose time would pass SECONDS"},
             kHelpOption}};
}

ProgramHelp makeYaltaHelp() {
    ProgramHelp p;
    p.name = "yalta";
    p.title = "the headless YALTA tool (plans for computer-assisted teleoperation)";
    p.description =
        "YALTA is a graphical plan language for computer-assisted teleoperation (INRIA report "
        "RR-1258, 1990). yalta checks, formats, draws, runs and simulates its plans without a "
        "display; yalta-studio is the desktop editor and monitor.";
    p.commands = {checkCommand(), fmtCommand(), graphCommand(), runCommand(), simulateCommand()};
    p.options = {
        {"-h, --help", "", "print this help and exit (yalta COMMAND --help: the command's)"},
        {"--version", "", "print the version and exit"}};
    p.exitStatus = kExitStatus;
    p.examples = {
        "yalta check plans/*.yalta",
        "yalta fmt -i plan.yalta",
        "yalta run connecteurs.yalta --trace t.jsonl",
        "yalta run plan.yalta --no-world --script plan.env",
        "yalta simulate connecteurs.yalta --explore --svg chart.svg",
    };
    return p;
}

ProgramHelp makeStudioHelp() {
    ProgramHelp p;
    p.name = "yalta-studio";
    p.title = "the YALTA plan editor and monitor";
    p.description =
        "yalta-studio opens FILE (or an empty plan) in the plan editor: a diagram drawn from the "
        "plan's text, a palette, properties, undo, and the text itself. Run mode (--run) "
        "supervises the plan's execution against the embedded simulated world; the Simulation "
        "view runs the temporal simulation; a trace written by yalta run can be replayed on the "
        "diagram.";
    p.commands = {{"",
                   {"[--run] [--world W.json] [--script S] [--screenshot OUT.png] [--replay "
                    "T.jsonl] [FILE]"},
                   "",
                   "",
                   {{"--run", "", "open FILE straight in Run mode (the monitor)"},
                    {"--world", "W.json", "initial knowledge base and world of Run mode"},
                    {"--script", "S", "environment script of Run mode, as for yalta run"},
                    {"--replay", "T.jsonl",
                     "replay a trace of FILE written by yalta run on its diagram (with "
                     "--screenshot: as it is after the last reaction)"},
                    {"--screenshot", "OUT.png",
                     "render the main window to OUT.png once laid out, and exit (with --run: once "
                     "the run has ended); works without a display (QT_QPA_PLATFORM=offscreen)"},
                    kHelpOption,
                    {"--version", "", "print the version and exit"}}}};
    p.exitStatus = "0 success; 1 a file that cannot be read or written; 2 a usage error.";
    p.examples = {"yalta-studio connecteurs.yalta --run",
                  "QT_QPA_PLATFORM=offscreen yalta-studio plan.yalta --screenshot plan.png"};
    return p;
}

} // namespace

const ProgramHelp &yaltaHelp() {
    static const ProgramHelp help = makeYaltaHelp();
    return help;
}

const ProgramHelp &studioHelpTable() {
    static const ProgramHelp help = makeStudioHelp();
    return help;
}

const CommandHelp *findCommand(const ProgramHelp &program, const std::string &name) {
    for (const CommandHelp &command : program.commands)
        if (command.name == name)
            return &command;
    return nullptr;
}

std::vector<std::string> optionNames(const OptionHelp &option) {
    std::vector<std::string> names;
    std::size_t start = 0;
    while (start < option.names.size()) {
        std::size_t comma = option.names.find(", ", start);
        if (comma == std::string::npos)
            comma = option.names.size();
        names.push_back(option.names.substr(start, comma - start));
        start = comma + 2;
    }
    return names;
}

} // namespace yalta::help
