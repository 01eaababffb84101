#include "control/scripted_run.h"
#include "interpreter_support.h"
#include "lang/parser.h"

#include <sstream>

using namespace yalta;
using namespace yalta::test;

namespace {

struct Outcome {
    control::RunResult result;
    std::string trace;
};

Outcome
runText(const lang::Program &program, const std::string &script, control::RunLimits limits = {}) {
    Result<script::EnvironmentScript> parsed = script::parseEnvironmentScript(script);
    EXPECT_TRUE(parsed) << (parsed ? "" : parsed.error());
    script::ScriptedEnvironment environment(parsed ? parsed.value() : script::EnvironmentScript{});
    std::ostringstream out;
    control::TraceWriter trace(out);
    control::RunResult result =
        control::runScripted(std::make_shared<lang::Program>(program), environment, limits, trace);
    return {result, out.str()};
}

std::string lastLine(const std::string &text) {
    std::size_t end = text.find_last_not_of('\n');
    std::size_t start = text.rfind('\n', end);
    return text.substr(start == std::string::npos ? 0 : start + 1, end - start);
}

const char *const kTwoSteps = "(class step (kind atomic)) (action a step) (action b step)\n"
                              "(plan p (params) (seq (act ActAtom a) (act ActAtom b)))";

} // namespace

TEST(ScriptedRun, aPlanTheCheckerRefusesForItsCycleDeadlocksAtRunTime) {
    // The interpreter trusts the checker; fed the cycle anyway, the run says deadlock.
    lang::ParseResult parsed = lang::parse(
        "(class step (kind atomic)) (action a step) (action b step) (sync G (before b a))\n"
        "(plan p (params) (seq (par G (seq (act ActAtom a) (act ActAtom b)))))");
    Outcome run = runText(parsed.program, "");
    EXPECT_EQ(run.result.outcome, control::Outcome::Deadlock);
    EXPECT_EQ(lastLine(run.trace), R"({"kind":"end","outcome":"deadlock","step":1,"time":0,)"
                                   R"("waiting":[{"node":"0.0.0.0","what":"action","name":"a",)"
                                   R"("state":"delay"}],"undelivered":0})");
}

TEST(ScriptedRun, withNothingToAnswerThePlanStallsAndSaysWhatItWaitsFor) {
    lang::ParseResult parsed = lang::parse(kTwoSteps);
    Outcome run = runText(parsed.program, "");
    EXPECT_EQ(run.result.outcome, control::Outcome::Stalled);
    EXPECT_NE(lastLine(run.trace).find(
                  R"("waiting":[{"node":"0.0","what":"action","name":"a","state":"await"}])"),
              std::string::npos);
}

TEST(ScriptedRun, theClockJumpsToTheNextScheduledInput) {
    lang::ParseResult parsed = lang::parse(kTwoSteps);
    Outcome run = runText(parsed.program, "on Qact(*, pre) after 0.5 send Ract($1, ok)\n"
                                          "on Qact(*, start) after 2 send Ract($1, end)\n");
    EXPECT_EQ(run.result.outcome, control::Outcome::Completed);
    EXPECT_DOUBLE_EQ(run.result.time, 5.0);
    EXPECT_EQ(run.result.step, 5);
}

TEST(ScriptedRun, maxStepsAndMaxTimeEndTheRunAsLimit) {
    lang::ParseResult parsed = lang::parse(kTwoSteps);
    std::string script =
        "on Qact(*, pre) send Ract($1, ok)\non Qact(*, start) after 2 send Ract($1, end)\n";
    control::RunLimits steps;
    steps.maxSteps = 2;
    Outcome bySteps = runText(parsed.program, script, steps);
    EXPECT_EQ(bySteps.result.outcome, control::Outcome::Limit);
    EXPECT_EQ(bySteps.result.step, 2);
    control::RunLimits time;
    time.maxTime = 1.0;
    Outcome byTime = runText(parsed.program, script, time);
    EXPECT_EQ(byTime.result.outcome, control::Outcome::Limit);
    EXPECT_NE(lastLine(byTime.trace).find(R"("outcome":"limit","step":2,"time":0)"),
              std::string::npos);
    EXPECT_NE(lastLine(byTime.trace).find(R"("undelivered":1)"), std::string::npos);
}

// cli.md §3: after --max-steps N the end line gives step N's time, and the input due
// later is counted as undelivered, not taken by a reaction that never ran.
TEST(ScriptedRun, maxStepsEndsAtTheLastReactionsTimeWithTheNextInputUndelivered) {
    lang::ParseResult parsed = lang::parse(kTwoSteps);
    std::string script =
        "on Qact(*, pre) send Ract($1, ok)\non Qact(*, start) after 2 send Ract($1, end)\n";
    control::RunLimits steps;
    steps.maxSteps = 2; // step 1 asks a's preconditions, step 2 starts a (at time 0)
    Outcome run = runText(parsed.program, script, steps);
    EXPECT_EQ(run.result.outcome, control::Outcome::Limit);
    EXPECT_NE(lastLine(run.trace).find(R"("outcome":"limit","step":2,"time":0,)"),
              std::string::npos)
        << lastLine(run.trace);
    EXPECT_NE(lastLine(run.trace).find(R"("undelivered":1})"), std::string::npos)
        << lastLine(run.trace);
}

TEST(ScriptedRun, aLoopOnTMovesWithoutInputAtTheSameTimeUntilTheLimit) {
    lang::ParseResult parsed =
        lang::parse("(plan p (params) (seq (tq (condition T) (seq nothing))))");
    control::RunLimits limits;
    limits.maxSteps = 50;
    Outcome run = runText(parsed.program, "", limits);
    EXPECT_EQ(run.result.outcome, control::Outcome::Limit);
    EXPECT_EQ(run.result.step, 50);
    EXPECT_DOUBLE_EQ(run.result.time, 0.0);
}

TEST(ScriptedRun, aDollarPastTheLastArgumentIsAPositionedErrorAndTheTraceIsKept) {
    lang::ParseResult parsed = lang::parse(kTwoSteps);
    Outcome run = runText(parsed.program, "on Qact(*, pre) send Ract($1, ok)\n"
                                          "on Qact(*, start) send Ract($1, end, $5)\n");
    EXPECT_EQ(run.result.outcome, control::Outcome::ScriptError);
    EXPECT_EQ(run.result.error.rfind("2:38: $5 is past the last argument", 0), 0u)
        << run.result.error;
    EXPECT_NE(run.trace.find(R"("step":2)"), std::string::npos);
}

TEST(EnvironmentScript, malformedLinesArePositionedErrors) {
    struct Case {
        const char *text;
        const char *error;
    };
    for (const Case &c : {
             Case{"on Qact(*, pre) send Ract($1, ok)\nwhen Qact send x",
                  "2:1: expected 'on' or 'at'"},
             Case{"on Qact(*, pre) send Ract($1, maybe)", "1:22: Ract's answer is ok, nok"},
             Case{"on Ract(a, ok) send Ract(a, ok)", "1:4: 'Ract' is an input"},
             Case{"on Qact(a, pre) send Qact(a, ok)", "1:22: 'Qact' is an output"},
             Case{"at -1 send Revent(door)", "1:4: a time in seconds cannot be negative"},
             Case{"on Qact(a, pre) after x send Ract(a, ok)", "1:23: expected a delay in seconds"},
             Case{"on Qalt(1) send Ralt(1, two)", "1:17: Ralt's branch is an integer"},
             Case{"on Qact(a, pre) send Ract(a, ok) times 0", "1:40: times needs a count"},
             Case{"on Qact(a, pre send Ract(a, ok)", "1:16: expected ',' or ')'"},
             Case{"on Qact(a, pre) send Ract(a, \"ok)", "1:30: unterminated string"},
             Case{"on Qbogus(a) send Ract(a, ok)", "1:4: unknown signal 'Qbogus'"},
             Case{"at 3 send Ract($1, ok)", "1:16: $1 in an 'at' rule"},
             // found by the script fuzzer: a count past int was undefined behaviour
             Case{"on Qact(a, pre) send Ract(a, ok) times 1e60", "1:40: times is at most"},
             Case{"on Qalt(1) send Ralt(1, 1e300)", "1:17: Ralt's branch is an integer"},
         }) {
        Result<script::EnvironmentScript> script = script::parseEnvironmentScript(c.text);
        ASSERT_FALSE(script) << c.text;
        EXPECT_EQ(script.error().rfind(c.error, 0), 0u) << c.text << "\n -> " << script.error();
    }
}

TEST(EnvironmentScript, commentsBlankLinesAndPatterns) {
    Result<script::EnvironmentScript> script = script::parseEnvironmentScript(
        "# a comment\n\non Qact(act3, start) after 2 send Ract(act3, end) # trailing\n"
        "on Qcond(c1) send Rcond(c1, ok) times 3\nat 5 send Revent(door_open), Revent(bell)\n");
    ASSERT_TRUE(script) << script.error();
    ASSERT_EQ(script.value().rules.size(), 3u);
    EXPECT_DOUBLE_EQ(script.value().rules[0].delay, 2.0);
    EXPECT_EQ(script.value().rules[1].times, 3);
    EXPECT_TRUE(script.value().rules[2].isAt);
    EXPECT_EQ(script.value().rules[2].send.size(), 2u);
    exec::Signal start = exec::Signal::qact("act3", "start", expr::Params{});
    EXPECT_TRUE(script::matches(script.value().rules[0].pattern, start));
    EXPECT_FALSE(
        script::matches(script.value().rules[0].pattern, exec::Signal::qact("act4", "start")));
    // A literal matches an argument with the same text: 7 matches 7 and "7".
    Result<script::EnvironmentScript> numbers = script::parseEnvironmentScript(
        "on Qalt(7) send Ralt(7, 1)\non Qalt(\"8\") send Ralt(8, 1)");
    exec::Signal alt7;
    alt7.kind = exec::SignalKind::Qalt;
    alt7.subject = "7";
    exec::Signal alt8 = alt7;
    alt8.subject = "8";
    EXPECT_TRUE(script::matches(numbers.value().rules[0].pattern, alt7));
    EXPECT_TRUE(script::matches(numbers.value().rules[1].pattern, alt8));
}

TEST(ScriptedRun, anActionWithoutADeclarationTrapsInsteadOfCrashing) {
    // The checker refuses this plan; fed to the interpreter anyway, it must not crash.
    lang::ParseResult parsed = lang::parse("(plan p (params) (seq (act ActAtom ghost)))");
    Outcome run = runText(parsed.program, "");
    EXPECT_EQ(run.result.outcome, control::Outcome::Stalled);
    EXPECT_NE(
        run.trace.find(
            R"x(["Qalarm","ghost","pre","'ghost' has no declaration with a known class (or no body)"])x"),
        std::string::npos)
        << run.trace;
}

// The environment keeps one output's argument texts for the next: an output with fewer
// arguments must not match a pattern through the texts the one before left behind.
TEST(ScriptedRun, anOutputsArgumentsAreItsOwnNotThoseOfTheOutputBefore) {
    Result<script::EnvironmentScript> parsed =
        script::parseEnvironmentScript("on Qact(*, pre, *) send Ract($1, nok, $3)\n"
                                       "on Qact(*, pre) send Ract($1, ok)\n");
    ASSERT_TRUE(parsed) << parsed.error();
    script::ScriptedEnvironment environment(parsed.value());
    ASSERT_TRUE(environment.respondTo(
        exec::Signal::qact("a", "pre", expr::Params{{"who", std::string("left")}}), 0.0));
    ASSERT_TRUE(environment.respondTo(exec::Signal::qact("b", "pre"), 0.0));
    std::vector<exec::Signal> due = environment.takeDue(0.0);
    ASSERT_EQ(due.size(), 2u);
    EXPECT_EQ(exec::toText(due[0]), "Ract(a, nok, {who: left})");
    EXPECT_EQ(exec::toText(due[1]), "Ract(b, ok)");
}
