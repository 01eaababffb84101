// Checkpoints (semantics.md §8): for every golden trace and every step k, the run stopped
// at k, written as a checkpoint and resumed with the same script, gives exactly the
// uninterrupted trace; a checkpoint is a plan file that checks; recovery asks again.

#include "control/scripted_run.h"
#include "exec/interpreter.h"
#include "lang/analysis.h"
#include "lang/printer.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <sstream>

using namespace yalta;
using namespace yalta::test;

namespace {

struct RunOutput {
    std::string trace;
    std::string checkpoint; // printed; empty when none was asked for
    control::RunResult result;
};

script::EnvironmentScript scriptOf(const std::string &text) {
    Result<script::EnvironmentScript> script = script::parseEnvironmentScript(text);
    EXPECT_TRUE(script) << (script ? "" : script.error());
    return script ? script.value() : script::EnvironmentScript{};
}

RunOutput run(const std::string &planText,
              const std::string &scriptText,
              control::RunLimits limits,
              bool wantCheckpoint) {
    lang::Analysis analysis = lang::analyze(planText);
    EXPECT_FALSE(lang::hasErrors(analysis.diagnostics)) << describe(analysis.diagnostics) << "\n"
                                                        << planText;
    script::ScriptedEnvironment environment(scriptOf(scriptText));
    std::ostringstream out;
    control::TraceWriter trace(out);
    RunOutput r;
    r.result = control::runScripted(std::make_shared<lang::Program>(analysis.program), environment,
                                    limits, trace, wantCheckpoint);
    r.trace = out.str();
    if (r.result.checkpoint)
        r.checkpoint = lang::print(*r.result.checkpoint);
    return r;
}

std::string withoutLastLine(const std::string &trace) {
    std::size_t end = trace.rfind('\n', trace.size() >= 2 ? trace.size() - 2 : 0);
    return end == std::string::npos ? "" : trace.substr(0, end + 1);
}

// Stops the run after each step k, resumes it from its checkpoint, and compares.
void resumesExactlyAtEveryStep(const std::string &plan,
                               const std::string &script,
                               control::RunLimits limits = {}) {
    RunOutput full = run(plan, script, limits, false);
    long long steps = full.result.step;
    ASSERT_GT(steps, 0);
    for (long long k = 0; k <= steps; ++k) {
        SCOPED_TRACE("stopped at step " + std::to_string(k));
        control::RunLimits stop = limits;
        stop.stopAtStep = k;
        RunOutput first = run(plan, script, stop, true);
        ASSERT_FALSE(first.checkpoint.empty());
        // The checkpoint is a plan file in canonical form.
        lang::Analysis reread = lang::analyze(first.checkpoint);
        ASSERT_FALSE(lang::hasErrors(reread.diagnostics)) << describe(reread.diagnostics) << "\n"
                                                          << first.checkpoint;
        EXPECT_EQ(lang::print(reread.program), first.checkpoint);
        RunOutput rest = run(first.checkpoint, script, limits, false);
        EXPECT_FALSE(rest.result.recovered);
        EXPECT_EQ(rest.result.outcome, full.result.outcome);
        EXPECT_EQ(withoutLastLine(first.trace) + rest.trace, full.trace) << first.checkpoint;
        // A checkpoint written by the resumed run is the one the whole run writes.
        if (k < steps) {
            control::RunLimits next = limits;
            next.stopAtStep = k + 1;
            EXPECT_EQ(run(first.checkpoint, script, next, true).checkpoint,
                      run(plan, script, next, true).checkpoint);
        }
    }
}

class CheckpointOfGolden : public testing::TestWithParam<std::filesystem::path> {};

std::string caseName(const testing::TestParamInfo<std::filesystem::path> &info) {
    return testNameOf(info.param);
}

} // namespace

TEST_P(CheckpointOfGolden, resumingAtEveryStepGivesTheUninterruptedTrace) {
    resumesExactlyAtEveryStep(readText(GetParam() / "plan.yalta"),
                              readText(GetParam() / "script.env"));
}

INSTANTIATE_TEST_SUITE_P(Traces,
                         CheckpointOfGolden,
                         testing::ValuesIn(goldenTraceFolders()),
                         caseName);

// A loop on T starts one iteration per reaction: the checkpoint keeps it deferred.
TEST(Checkpoint, deferredLoopOnTResumesItsNextIteration) {
    const char *plan = R"((class tick (kind atomic))
(class watch (kind continuous))
(action t tick)
(action w watch)
(plan forever (params) (par none (seq (act ActCont w)) (seq (tq (condition T) (seq (act ActAtom t))))))
)";
    const char *script = "on Qact(*, pre) send Ract($1, ok)\non Qact(t, start) after 1 send "
                         "Ract(t, end)\n";
    control::RunLimits limits;
    limits.maxSteps = 14;
    resumesExactlyAtEveryStep(plan, script, limits);
}

// Loops and conds inside a par with its graph: iterations as (seq S (tq c S)), chosen
// branches in place of their cond, delayed and armed actions with their graph.
TEST(Checkpoint, loopsAndChoicesInsideASynchronisedPar) {
    const char *plan = R"((condition again (< *round 3))
(condition left (= *side "left"))
(class step (kind atomic) (params n))
(action a step (n 1))
(action b step (n 2))
(action c step (n 3))
(action d step (n 4))
(action e step (n 5))
(sync rules (before a c) (with c d) (before b e))
(plan mix
  (params)
  (par rules
    (seq (tq (condition again) (seq (act ActAtom a) (act ActAtom b))) (act ActAtom c))
    (seq (cond (condition left) (seq (act ActAtom d)) (condition T) (seq (act ActAtom e))))))
)";
    const char *script = R"(on Qval(round) send Rval(round, 0)
on Qcond(again) send Rcond(again, ok) times 2
on Qcond(again) send Rcond(again, nok)
on Qval(side) send Rval(side, "left")
on Qcond(left) after 0.5 send Rcond(left, ok)
on Qact(*, pre) send Ract($1, ok)
on Qact(*, start) after 1 send Ract($1, end)
)";
    resumesExactlyAtEveryStep(plan, script);
}

// semantics.md §10 "Checkpoints of class bodies": an inlined body keeps its class's
// scope. Its par names the class's own sync graph and its cond a class parameter.
TEST(Checkpoint, aCompositeBodysLocalSyncGraphAndParametersResumeAtEveryStep) {
    const char *plan = R"((class step (kind atomic) (params who))
(condition ready (> n 0))
(class double (kind composite) (params n)
  (action s1 step (who "l"))
  (action s2 step (who "r"))
  (sync g (before s1 s2))
  (body (seq (cond (condition ready) (seq (par g (seq (act ActAtom s1)) (seq (act ActAtom s2))))))))
(action d double (n 2))
(plan p (params) (seq (act ActComp d)))
)";
    const char *script = R"(on Qact(*, pre) send Ract($1, ok)
on Qact(*, start) after 1 send Ract($1, end)
on Qcond(ready) send Rcond(ready, ok)
)";
    resumesExactlyAtEveryStep(plan, script);
}

// The iteration a tq runs stands beside the loop, (seq ITERATION (tq c BODY)): an
// alternative of the body appears twice without being a duplicate.
TEST(Checkpoint, aLoopIterationHoldingAnAlternativeResumesAtEveryStep) {
    const char *plan = R"((class step (kind atomic))
(condition more (> 1 0))
(action a step)
(action b step)
(plan p (params) (seq (tq (condition more) (seq (alt begin 1 (seq (act ActAtom a)) (seq (act ActAtom b)))))))
)";
    const char *script = R"(on Qcond(more) send Rcond(more, ok) times 2
on Qcond(more) send Rcond(more, nok)
on Qalt(1) after 1 send Ralt(1, 1) times 1
on Qalt(1) after 1 send Ralt(1, 2)
on Qact(*, pre) send Ract($1, ok)
on Qact(*, start) after 1 send Ract($1, end)
)";
    resumesExactlyAtEveryStep(plan, script);
}

// Data read afresh before every signal (semantics.md §10): a checkpoint can stand while an
// action reads its data for start, effet, back or a terminated launch.
TEST(Checkpoint, anActionReadingItsDataForAnySignalResumesAtEveryStep) {
    const char *plan = R"((class step (kind atomic) (params who))
(class follow (kind continuous) (params who))
(class both (kind composite) (params who) (action s step (who who)) (body (seq (act ActAtom s))))
(action a step (who *x.side))
(action t follow (who *x.side))
(action c both (who *x.side))
(action b step (who "b"))
(plan p (params) (seq (act ActAtom a) (act ActCont t) (act ActComp c) (act ActAtom b)))
)";
    const char *script = R"(on Qval(*) after 0.5 send Rval($1, left)
on Qact(t, pre) send Ract(t, nok) times 1
on Qalarm(t, pre) send Ract(t, terminate)
on Qact(*, pre) send Ract($1, ok)
on Qact(a, start) send Ract(a, stop) times 1
on Qalarm(a, interrupt) send Ract(a, back)
on Qact(*, start) after 1 send Ract($1, end)
on Qact(*, back) after 1 send Ract($1, end)
)";
    resumesExactlyAtEveryStep(plan, script);
}

// Recovery (semantics.md §8): with another script, every waiting node asks again.
TEST(Checkpoint, recoveryAsksEveryWaitingNodeAgain) {
    const char *plan = R"((event go)
(class step (kind atomic))
(action a step)
(action b step)
(plan two (params) (par none (seq (act ActAtom a)) (seq (act ActAtom b)) (seq (react go))))
)";
    control::RunLimits stop;
    stop.stopAtStep = 2;
    RunOutput first = run(plan, "on Qact(a, pre) send Ract(a, ok)\n", stop, true);
    ASSERT_FALSE(first.checkpoint.empty());
    EXPECT_NE(first.checkpoint.find("(act ActAtom a exec)"), std::string::npos) << first.checkpoint;
    EXPECT_NE(first.checkpoint.find("(act ActAtom b await)"), std::string::npos);
    EXPECT_NE(first.checkpoint.find("(react go await)"), std::string::npos);
    RunOutput again = run(first.checkpoint, "", {}, false);
    EXPECT_TRUE(again.result.recovered);
    EXPECT_EQ(again.result.outcome, control::Outcome::Stalled);
    std::string firstLine = again.trace.substr(0, again.trace.find('\n'));
    EXPECT_EQ(firstLine, R"({"kind":"reaction","step":3,"time":0,"in":[],"out":[)"
                         R"(["Qact","a","start",{}],["Qact","b","pre",{}],["Qevent","go",{}]],)"
                         R"("internal":[],"ignored":[]})");
}

// A hand-edited checkpoint whose context does not fit its term is a positioned error.
TEST(Checkpoint, aContextThatDoesNotFitItsTermIsAPositionedError) {
    const char *plan = R"((class step (kind atomic))
(action a step)
(action b step)
(plan two (params) (par none (seq (act ActAtom a)) (seq (act ActAtom b))))
)";
    control::RunLimits stop;
    stop.stopAtStep = 1;
    RunOutput first = run(plan, "", stop, true);
    auto resumeError = [](std::string text) {
        lang::Analysis a = lang::analyze(text);
        if (lang::hasErrors(a.diagnostics))
            return "check: " + describe(a.diagnostics);
        Result<std::unique_ptr<exec::Interpreter>> r = exec::Interpreter::resume(
            std::make_shared<lang::Program>(a.program), exec::ResumeMode::Exact);
        return r ? std::string("resumed") : r.error();
    };
    EXPECT_EQ(resumeError(first.checkpoint), "resumed");
    std::string noGraph = first.checkpoint;
    noGraph.replace(noGraph.find("(graph"), 6, "(graphx");
    EXPECT_NE(resumeError(noGraph).find("unknown checkpoint item 'graphx'"), std::string::npos)
        << resumeError(noGraph);
    std::string fewerIds = first.checkpoint;
    fewerIds.replace(fewerIds.find("(ids \"0\""), 8, "(ids");
    EXPECT_NE(resumeError(fewerIds).find("node ids for the"), std::string::npos)
        << resumeError(fewerIds);
    std::string armed = first.checkpoint;
    armed.replace(armed.find("(act ActAtom a await)"), 21, "(act ActAtom a armed)");
    armed.replace(armed.find("(vertices a b)"), 14, "(vertices b)");
    EXPECT_NE(resumeError(armed).find("is armed but no vertex"), std::string::npos)
        << resumeError(armed);
    EXPECT_EQ(resumeError(armed).substr(0, 2), "7:") << resumeError(armed);
}

// Online edits (semantics.md §9) need the original term: a resumed run refuses them.
TEST(Checkpoint, aResumedRunRefusesOnlineEdits) {
    const char *plan = R"((class step (kind atomic))
(action a step)
(action b step)
(plan two (params) (seq (act ActAtom a) (act ActAtom b)))
)";
    control::RunLimits stop;
    stop.stopAtStep = 1;
    RunOutput first = run(plan, "", stop, true);
    lang::Analysis a = lang::analyze(first.checkpoint);
    ASSERT_FALSE(lang::hasErrors(a.diagnostics)) << describe(a.diagnostics);
    Result<std::unique_ptr<exec::Interpreter>> resumed = exec::Interpreter::resume(
        std::make_shared<lang::Program>(a.program), exec::ResumeMode::Exact);
    ASSERT_TRUE(resumed) << resumed.error();
    exec::PlanEdit edit{"0.1", lang::analyze(plan).program.plan->body.children[0]};
    exec::EditVerdict verdict = resumed.value()->verify(edit);
    EXPECT_FALSE(verdict.accepted);
    EXPECT_NE(verdict.reason.find("resumed from a checkpoint"), std::string::npos)
        << verdict.reason;
}
