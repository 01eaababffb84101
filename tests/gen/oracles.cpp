// The oracles of the generated-plan tests (issue 13): none needs a second implementation
// of the language; each compares the project with itself or with its own contract.

#include "oracles.h"

#include "case_runner.h"
#include "control/embedded_run.h"
#include "control/trace_replay.h"
#include "gen_random.h"
#include "lang/analysis.h"
#include "lang/printer.h"
#include "sim/simulator.h"
#include "trace_oracles.h"

#include <algorithm>
#include <map>
#include <sstream>

namespace yalta::gen {

namespace {

std::string withoutLastLine(const std::string &trace) {
    std::size_t end = trace.rfind('\n', trace.size() >= 2 ? trace.size() - 2 : 0);
    return end == std::string::npos ? "" : trace.substr(0, end + 1);
}

// "line N: expected ... got ..." for the first line where two texts differ.
std::string firstDifference(const std::string &expected, const std::string &got) {
    std::istringstream a(expected), b(got);
    std::string la, lb;
    for (int n = 1;; ++n) {
        bool ha = static_cast<bool>(std::getline(a, la));
        bool hb = static_cast<bool>(std::getline(b, lb));
        if (!ha && !hb)
            return "no difference";
        if (!ha || !hb || la != lb)
            return "line " + std::to_string(n) + ":\n  expected: " + (ha ? la : "(nothing)")
                   + "\n  got:      " + (hb ? lb : "(nothing)");
    }
}

std::string firstError(const lang::Diagnostics &diagnostics) {
    for (const lang::Diagnostic &d : diagnostics)
        if (d.severity == lang::Severity::Error)
            return std::to_string(d.pos.line) + ":" + std::to_string(d.pos.column) + ": "
                   + d.message;
    return "";
}

// The residual plan and its interpreter's context without the run's counters (step,
// time) and the script's progress: what a reaction changes in the plan itself.
std::string planState(const std::string &checkpoint) {
    std::istringstream in(checkpoint);
    std::string line, out;
    while (std::getline(in, line)) {
        std::size_t at = line.find_first_not_of(' ');
        std::string body = at == std::string::npos ? "" : line.substr(at);
        if (body.rfind("(step ", 0) == 0 || body.rfind("(time ", 0) == 0)
            continue;
        out += line + "\n";
    }
    std::size_t script = out.find("(script");
    if (script == std::string::npos)
        return out;
    std::size_t end = script;
    for (int depth = 0; end < out.size(); ++end) {
        depth += out[end] == '(' ? 1 : out[end] == ')' ? -1 : 0;
        if (depth == 0)
            break;
    }
    out.erase(script, end + 1 - script);
    return out;
}

class CaseChecker {
public:
    CaseChecker(const GeneratedCase &c, const CaseOptions &options)
        : m_case(c)
        , m_options(options) {
        m_report.generated = c;
    }

    CaseReport run() {
        if (!checkAccepts())
            return m_report;
        checkFormat();
        checkMutations();
        CaseRun full = runCase(requestFor(m_case));
        if (!full.error.empty()) {
            fault("run", full.error);
            return m_report;
        }
        m_report.steps = full.result.step;
        m_report.outcome = control::outcomeName(full.result.outcome);
        CaseRun again = runCase(requestFor(m_case));
        if (again.trace != full.trace)
            fault("determinism", firstDifference(full.trace, again.trace));
        if (auto bad = checkTraceShape(m_case, full.trace))
            fault("trace", *bad);
        for (const auto &[oracle, what] : checkProtocol(m_case, full.trace))
            fault(oracle, what);
        checkReplay(full);
        checkResume(full);
        checkSilentInputs(full);
        checkRecovery(full);
        if (m_case.kind == CaseKind::Symbolic)
            checkSimulation(full);
        return m_report;
    }

private:
    void fault(const std::string &oracle, const std::string &detail) {
        m_report.faults.push_back({oracle, detail});
    }

    bool checkAccepts() {
        lang::Analysis a = lang::analyze(m_case.plan);
        if (lang::hasErrors(a.diagnostics)) {
            fault("check", "the generated plan does not check: " + firstError(a.diagnostics));
            return false;
        }
        return true;
    }

    // fmt is idempotent, and parse(fmt(x)) == parse(x), ids included (Node's equality
    // compares ids, not places).
    void checkFormat() {
        lang::Analysis a = lang::analyze(m_case.plan);
        std::string once = lang::print(a.program);
        lang::Analysis b = lang::analyze(once);
        std::string twice = lang::print(b.program);
        if (once != twice)
            fault("fmt", "fmt is not idempotent: " + firstDifference(once, twice));
        else if (!(a.program == b.program))
            fault("fmt", "parse(fmt(x)) != parse(x)");
        else if (lang::hasErrors(b.diagnostics))
            fault("fmt", "fmt(x) does not check: " + firstError(b.diagnostics));
    }

    // `check` on cut, damaged and shuffled texts: never a crash (the sanitizers watch),
    // and the first error has its place; after a syntax error, only syntax errors.
    void checkMutations() {
        Random rng(m_case.seed ^ 0x5eed);
        const std::string &plan = m_case.plan;
        for (int i = 0; i < m_options.mutations; ++i) {
            std::string text = plan;
            std::size_t at =
                static_cast<std::size_t>(rng.range(0, static_cast<int>(plan.size()) - 1));
            static const std::vector<std::string> bits = {
                "(",    ")",        "\"", "*", ";", " x ", "1e", "\xff", std::string(1, '\0'),
                "(seq", "(par none"};
            switch (rng.range(0, 3)) {
            case 0:
                text = plan.substr(0, at);
                break;
            case 1:
                text.erase(at, static_cast<std::size_t>(rng.range(1, 12)));
                break;
            case 2:
                text.insert(at, rng.pick(bits));
                break;
            default: {
                std::size_t from =
                    static_cast<std::size_t>(rng.range(0, static_cast<int>(plan.size()) - 1));
                text.insert(at, plan.substr(from, static_cast<std::size_t>(rng.range(1, 40))));
                break;
            }
            }
            lang::Analysis a = lang::analyze(text);
            if (!lang::hasErrors(a.diagnostics))
                continue;
            const lang::Diagnostic *first = nullptr;
            for (const lang::Diagnostic &d : a.diagnostics)
                if (d.severity == lang::Severity::Error && !first)
                    first = &d;
            if (!first->pos.known()) {
                fault("check-mutation", "the first error has no place: " + first->message
                                            + "\n--- mutated text\n" + text);
                return;
            }
            if (!a.syntaxOk)
                for (const lang::Diagnostic &d : a.diagnostics)
                    if (d.message.rfind("unused", 0) == 0 || d.message.rfind("no plan", 0) == 0) {
                        fault("check-mutation",
                              "after a syntax error (language.md §5): " + std::to_string(d.pos.line)
                                  + ":" + std::to_string(d.pos.column) + ": " + d.message
                                  + "\n--- mutated text\n" + text);
                        return;
                    }
        }
    }

    // The studio's replay (gui.md §3) re-runs the trace's inputs through a fresh
    // interpreter: it must accept the trace the run wrote, and end the same way.
    void checkReplay(const CaseRun &full) {
        lang::Analysis a = lang::analyze(m_case.plan);
        Result<control::TraceReplay> replay =
            control::TraceReplay::load(std::make_shared<lang::Program>(a.program), full.trace);
        if (!replay)
            fault("replay", "the replay refuses the run's trace: " + replay.error());
        else if (replay.value().outcome() != control::outcomeName(full.result.outcome))
            fault("replay", "the replay ends '" + replay.value().outcome() + "', the run '"
                                + control::outcomeName(full.result.outcome) + "'");
    }

    // Stopped after step k and resumed from its checkpoint with the same script (and the
    // world file beside it), the run's two halves are the uninterrupted trace.
    void checkResume(const CaseRun &full) {
        std::vector<long long> stops;
        long long steps = full.result.step;
        // Every step; on a very long run (a loop the script keeps going) every n-th, so
        // that one seed stays within a few hundred resumes.
        long long stride = std::max(1LL, steps / 300);
        if (m_options.resumeEveryStep)
            for (long long k = 0; k <= steps; k += stride)
                stops.push_back(k);
        else
            stops = {0, steps / 2, steps};
        std::map<long long, CaseRun> heads;
        for (long long k : stops) {
            RunRequest first = requestFor(m_case);
            first.stopAtStep = k;
            first.wantCheckpoint = true;
            CaseRun head = runCase(first);
            if (head.checkpoint.empty()) {
                fault("resume", "no checkpoint after step " + std::to_string(k) + ": "
                                    + head.result.checkpointError + head.error);
                return;
            }
            m_checkpoints[k] = head.checkpoint;
            lang::Analysis reread = lang::analyze(head.checkpoint);
            if (lang::hasErrors(reread.diagnostics)) {
                fault("checkpoint-check", "the checkpoint after step " + std::to_string(k)
                                              + " does not check: " + firstError(reread.diagnostics)
                                              + "\n--- checkpoint\n" + head.checkpoint);
                return;
            }
            RunRequest rest = requestFor(m_case);
            rest.plan = head.checkpoint;
            rest.worldText = head.world;
            CaseRun tail = runCase(rest);
            ++m_report.resumed;
            std::string joined = withoutLastLine(head.trace) + tail.trace;
            std::string why;
            if (tail.result.outcome == control::Outcome::BadCheckpoint)
                why = "refused: " + tail.result.error;
            else if (tail.result.recovered)
                why = "resumed in recovery, not exactly";
            else if (joined != full.trace)
                why = firstDifference(full.trace, joined);
            if (!why.empty()) {
                fault("resume", "stopped after step " + std::to_string(k) + " and resumed: " + why
                                    + "\n--- checkpoint\n" + head.checkpoint);
                return;
            }
            heads[k] = head;
        }
        // A checkpoint written by the resumed run, one step on, is the one the whole run
        // writes there (and its world file too).
        for (const auto &[k, head] : heads) {
            auto next = heads.find(k + 1);
            if (next == heads.end())
                continue;
            RunRequest again = requestFor(m_case);
            again.plan = head.checkpoint;
            again.worldText = head.world;
            again.stopAtStep = k + 1;
            again.wantCheckpoint = true;
            CaseRun twice = runCase(again);
            if (twice.checkpoint != next->second.checkpoint || twice.world != next->second.world) {
                fault("resume", "resumed after step " + std::to_string(k)
                                    + " and stopped after step " + std::to_string(k + 1)
                                    + ", the checkpoint is not the whole run's: "
                                    + firstDifference(next->second.checkpoint + next->second.world,
                                                      twice.checkpoint + twice.world));
                return;
            }
        }
    }

    // Recovery (semantics.md §8): the checkpoint of the run's middle step, continued
    // without its script, recovers (every waiting node asks again) into a valid trace.
    void checkRecovery(const CaseRun &full) {
        auto middle = m_checkpoints.find(full.result.step / 2);
        if (middle == m_checkpoints.end() || m_case.kind != CaseKind::Scripted)
            return; // a world run recovers only with another world file: not generated
        GeneratedCase alone = m_case;
        alone.script = "";
        RunRequest r = requestFor(alone);
        r.plan = middle->second;
        CaseRun rest = runCase(r);
        if (rest.result.outcome == control::Outcome::BadCheckpoint || !rest.error.empty())
            fault("recovery", "the checkpoint after step " + std::to_string(middle->first)
                                  + " is refused without its script: " + rest.result.error
                                  + rest.error);
        else if (!rest.result.recovered)
            fault("recovery", "continued without its script, the checkpoint after step "
                                  + std::to_string(middle->first) + " did not recover");
        else if (auto bad = checkTraceShape(alone, rest.trace))
            fault("recovery", "the recovered run's trace: " + *bad);
    }

    // Every input either changes something or is ignored with a reason: a reaction that
    // consumed inputs and emitted nothing must have changed the plan's state.
    void checkSilentInputs(const CaseRun &full) {
        if (m_case.kind != CaseKind::Scripted)
            return;
        for (long long step : silentReactions(full.trace)) {
            auto before = m_checkpoints.find(step - 1);
            auto after = m_checkpoints.find(step);
            if (before == m_checkpoints.end() || after == m_checkpoints.end())
                continue;
            if (planState(before->second) == planState(after->second)) {
                fault("ignored-input", "step " + std::to_string(step)
                                           + " consumed its inputs, emitted nothing, ignored "
                                             "nothing and changed nothing");
                return;
            }
        }
    }

    // For a plan without durations, `simulate` and `run` against the embedded world start
    // the same atomic actions in the same order.
    void checkSimulation(const CaseRun &full) {
        lang::Analysis a = lang::analyze(m_case.plan);
        Result<script::EnvironmentScript> script = script::parseEnvironmentScript(m_case.script);
        sim::Simulator simulator(std::make_shared<lang::Program>(a.program),
                                 nlohmann::json::parse(control::defaultWorldText()),
                                 script ? std::optional(script.value()) : std::nullopt, {});
        Result<sim::Execution> e = simulator.run();
        if (!e) {
            fault("sim-vs-run", "simulate failed: " + e.error());
            return;
        }
        std::vector<std::string> simulated;
        for (const sim::ActionInterval &i : e.value().result.actions)
            if (m_case.kinds.count(i.name) && m_case.kinds.at(i.name) == 'a')
                simulated.push_back(i.name);
        std::vector<std::string> ran = atomicStarts(m_case, full.trace);
        if (simulated != ran) {
            std::string s, r;
            for (const std::string &n : simulated)
                s += " " + n;
            for (const std::string &n : ran)
                r += " " + n;
            fault("sim-vs-run", "simulate starts" + s + "\n  run starts     " + r);
        }
    }

    const GeneratedCase &m_case;
    CaseOptions m_options;
    CaseReport m_report;
    std::map<long long, std::string> m_checkpoints;
};

} // namespace

CaseReport checkCase(const GeneratedCase &c, const CaseOptions &options) {
    return CaseChecker(c, options).run();
}

std::string reproducer(const CaseReport &report) {
    const GeneratedCase &c = report.generated;
    std::string text = "seed " + std::to_string(c.seed) + " (" + caseKindName(c.kind) + ", "
                       + report.outcome + ", " + std::to_string(report.steps) + " steps)\n";
    for (const Fault &f : report.faults)
        text += "oracle " + f.oracle + ": " + f.detail + "\n";
    text += "--- plan.yalta\n" + c.plan + "--- script.env\n" + c.script;
    if (c.kind != CaseKind::Scripted)
        text += "--- run against the embedded world (yalta run plan.yalta --script script.env)\n";
    else
        text += "--- yalta run plan.yalta --no-world --script script.env\n";
    return text;
}

const std::vector<std::string> &oracleNames() {
    static const std::vector<std::string> names = {"check",
                                                   "fmt",
                                                   "check-mutation",
                                                   "run",
                                                   "determinism",
                                                   "replay",
                                                   "trace",
                                                   "protocol:start",
                                                   "protocol:gamma",
                                                   "protocol:arguments",
                                                   "protocol:fresh-read",
                                                   "protocol:params",
                                                   "protocol:late",
                                                   "protocol:already-running",
                                                   "resume",
                                                   "checkpoint-check",
                                                   "ignored-input",
                                                   "recovery",
                                                   "sim-vs-run"};
    return names;
}

} // namespace yalta::gen
