// One test per transition rule of the report's §3 (semantics.md §5), named after it:
// each drives the interpreter with explicit inputs and checks the exact outputs.

#include "interpreter_support.h"

using namespace yalta;
using namespace yalta::test;
using exec::NodeStatus;

namespace {

const char *const kSteps = "(class step (kind atomic) (params who) (mode auto))\n";

std::string planOf(const std::string &declarations, const std::string &term) {
    return std::string(kSteps) + declarations + "\n(plan p (params) " + term + ")";
}

const char *const kTwoInSequence =
    "(action a step (who \"bras1\")) (action b step (who \"bras2\"))";

} // namespace

TEST(Rules, Nothing_reducesAtOnce) {
    PlanRun run("(plan p (params) (seq nothing))");
    EXPECT_EQ(run.react(), Texts{});
    EXPECT_TRUE(run.interpreter().completed());
}

TEST(Rules, Seq1_theHeadRunsFirst_Seq2_theRestFollowsWhenItReduces) {
    PlanRun run(planOf(kTwoInSequence, "(seq (act ActAtom a) (act ActAtom b))"));
    EXPECT_EQ(run.react(), Texts{"Qact(a, pre, {who: bras1})"});
    EXPECT_EQ(run.react("Ract(a, ok)"), Texts{"Qact(a, start, {who: bras1})"});
    EXPECT_EQ(run.react("Ract(a, end)"),
              (Texts{"Qact(a, effet, {who: bras1})", "Qact(b, pre, {who: bras2})"}));
    EXPECT_EQ(run.interpreter().status("0.0"), NodeStatus::Done);
    EXPECT_EQ(run.interpreter().status("0.1"), NodeStatus::Checking);
    EXPECT_FALSE(run.interpreter().completed());
}

TEST(Rules, ActAtom1_readyAsksItsPreconditionsWithItsParameters) {
    PlanRun run(planOf(kTwoInSequence, "(seq (act ActAtom a))"));
    EXPECT_EQ(run.react(), Texts{"Qact(a, pre, {who: bras1})"});
    EXPECT_EQ(run.interpreter().status("0.0"), NodeStatus::Checking);
}

TEST(Rules, ActAtom2_notReadyWaitsDelayed_ActAtom7_finalAppliesEffectsLeavesGraphWakesDelayed) {
    PlanRun run(planOf(std::string(kTwoInSequence) + " (sync G (before a b))",
                       "(seq (par G (seq (act ActAtom a)) (seq (act ActAtom b))))"));
    EXPECT_EQ(run.react(), Texts{"Qact(a, pre, {who: bras1})"});
    EXPECT_EQ(run.interpreter().status("0.0.1.0"), NodeStatus::Delayed);
    EXPECT_EQ(run.react("Ract(a, ok)"), Texts{"Qact(a, start, {who: bras1})"});
    EXPECT_EQ(run.react("Ract(a, end)"),
              (Texts{"Qact(a, effet, {who: bras1})", "Qact(b, pre, {who: bras2})"}));
    EXPECT_EQ(run.internal(), Texts{"Ract(b, again)"}); // ActAtom 11
}

TEST(Rules, ActAtom3_okStartsTheAction) {
    PlanRun run(planOf(kTwoInSequence, "(seq (act ActAtom a))"));
    run.react();
    EXPECT_EQ(run.react("Ract(a, ok)"), Texts{"Qact(a, start, {who: bras1})"});
    EXPECT_EQ(run.interpreter().status("0.0"), NodeStatus::Running);
}

TEST(Rules, ActAtom4_nokTrapsWithAPreconditionAlarm) {
    PlanRun run(planOf(kTwoInSequence, "(seq (act ActAtom a))"));
    run.react();
    EXPECT_EQ(run.react("Ract(a, nok, \"gripper closed\")"),
              Texts{"Qalarm(a, pre, gripper closed)"});
    EXPECT_EQ(run.interpreter().status("0.0"), NodeStatus::Trapped);
    ASSERT_EQ(run.interpreter().waiting().size(), 1u);
    EXPECT_EQ(run.interpreter().waiting()[0].state, "trap");
}

TEST(Rules, ActAtom5_endMakesItFinal) {
    PlanRun run(planOf(kTwoInSequence, "(seq (act ActAtom a))"));
    run.react();
    run.react("Ract(a, ok)");
    EXPECT_EQ(run.react("Ract(a, end)"), Texts{"Qact(a, effet, {who: bras1})"});
    EXPECT_TRUE(run.interpreter().completed());
}

TEST(Rules, ActAtom6_stopTrapsWithAnInterruptAlarm) {
    PlanRun run(planOf(kTwoInSequence, "(seq (act ActAtom a))"));
    run.react();
    run.react("Ract(a, ok)");
    EXPECT_EQ(run.react("Ract(a, stop)"), Texts{"Qalarm(a, interrupt)"});
    EXPECT_EQ(run.interpreter().status("0.0"), NodeStatus::Trapped);
}

TEST(Rules, ActAtom8_redoStartsAgainFromNil) {
    PlanRun run(planOf(kTwoInSequence, "(seq (act ActAtom a))"));
    run.react();
    run.react("Ract(a, nok)");
    EXPECT_EQ(run.react("Ract(a, redo)"), Texts{"Qact(a, pre, {who: bras1})"});
}

TEST(Rules, ActAtom9_backResumesAnInterruptedAction) {
    PlanRun run(planOf(kTwoInSequence, "(seq (act ActAtom a))"));
    run.react();
    run.react("Ract(a, ok)");
    run.react("Ract(a, stop)");
    EXPECT_EQ(run.react("Ract(a, back)"), Texts{"Qact(a, back, {who: bras1})"});
    EXPECT_EQ(run.react("Ract(a, end)"), Texts{"Qact(a, effet, {who: bras1})"});
}

TEST(Rules, ActAtom9_backIsRefusedAfterAPreconditionFailure) {
    PlanRun run(planOf(kTwoInSequence, "(seq (act ActAtom a))"));
    run.react();
    run.react("Ract(a, nok)");
    EXPECT_EQ(run.react("Ract(a, back)"), Texts{});
    ASSERT_EQ(run.ignoredReasons().size(), 1u);
    EXPECT_NE(run.ignoredReasons()[0].find("back is refused after a precondition failure"),
              std::string::npos);
    EXPECT_EQ(run.interpreter().status("0.0"), NodeStatus::Trapped);
}

TEST(Rules, ActAtom10_terminateCountsTheActionAsDone) {
    PlanRun run(planOf(kTwoInSequence, "(seq (act ActAtom a) (act ActAtom b))"));
    run.react();
    run.react("Ract(a, nok)");
    EXPECT_EQ(run.react("Ract(a, terminate)"),
              (Texts{"Qact(a, effet, {who: bras1})", "Qact(b, pre, {who: bras2})"}));
}

namespace {

const char *const kContinuous = "(class track (kind continuous) (params who))\n"
                                "(action t track (who \"bras1\")) (action a step (who \"bras2\"))";

} // namespace

TEST(Rules, ActCont1_asksPreconditions_ActCont3_okLaunchesAndGoesOn_Par6_endStopsIt) {
    PlanRun run(planOf(kContinuous, "(seq (par none (seq (act ActCont t) (act ActAtom a))))"));
    EXPECT_EQ(run.react(), Texts{"Qact(t, pre, {who: bras1})"});
    EXPECT_EQ(run.react("Ract(t, ok)"),
              (Texts{"Qact(t, start, {who: bras1})", "Qact(t, effet, {who: bras1})",
                     "Qact(a, pre, {who: bras2})"}));
    EXPECT_EQ(run.interpreter().status("0.0.0.0"), NodeStatus::Running);
    run.react("Ract(a, ok)");
    EXPECT_EQ(run.react("Ract(a, end)"), (Texts{"Qact(a, effet, {who: bras2})", "Qact(t, end)"}));
    EXPECT_TRUE(run.interpreter().completed());
}

TEST(Rules, ActCont_outsideAnyParStopsWhenThePlanEnds) {
    PlanRun run(planOf(kContinuous, "(seq (act ActCont t) (act ActAtom a))"));
    run.react();
    run.react("Ract(t, ok)");
    run.react("Ract(a, ok)");
    EXPECT_EQ(run.react("Ract(a, end)"), (Texts{"Qact(a, effet, {who: bras2})", "Qact(t, end)"}));
}

TEST(Rules, ActCont_anEndForALaunchedContinuousActionIsIgnored) {
    PlanRun run(planOf(kContinuous, "(seq (act ActCont t) (act ActAtom a))"));
    run.react();
    run.react("Ract(t, ok)");
    EXPECT_EQ(run.react("Ract(t, end)"), Texts{});
    ASSERT_EQ(run.ignoredReasons().size(), 1u);
}

TEST(Rules, ActCont4_nokTraps_ActCont5_redo_ActCont6_terminateReducesAsIfLaunched) {
    PlanRun run(planOf(kContinuous, "(seq (act ActCont t) (act ActAtom a))"));
    run.react();
    EXPECT_EQ(run.react("Ract(t, nok)"), Texts{"Qalarm(t, pre)"});
    EXPECT_EQ(run.react("Ract(t, redo)"), Texts{"Qact(t, pre, {who: bras1})"});
    run.react("Ract(t, nok)");
    EXPECT_EQ(run.react("Ract(t, terminate)"),
              (Texts{"Qact(t, effet, {who: bras1})", "Qact(a, pre, {who: bras2})"}));
}

TEST(Rules, ActCont2_notReadyWaitsDelayed_ActCont7_againWakesIt) {
    PlanRun run(planOf(std::string(kContinuous) + " (sync G (before a t))",
                       "(seq (par G (seq (act ActAtom a)) (seq (act ActCont t))))"));
    EXPECT_EQ(run.react(), Texts{"Qact(a, pre, {who: bras2})"});
    EXPECT_EQ(run.interpreter().status("0.0.1.0"), NodeStatus::Delayed);
    run.react("Ract(a, ok)");
    EXPECT_EQ(run.react("Ract(a, end)"),
              (Texts{"Qact(a, effet, {who: bras2})", "Qact(t, pre, {who: bras1})"}));
    EXPECT_EQ(run.internal(), Texts{"Ract(t, again)"});
}

namespace {

const char *const kComposite = "(class fetch (kind composite) (params obj)\n"
                               "  (action g step (who obj)) (action h step (who \"bras2\"))\n"
                               "  (body (seq (act ActAtom g) (act ActAtom h))))\n"
                               "(action f fetch (obj \"male\"))";

} // namespace

TEST(Rules, ActComp1_asks_ActComp3_okExpandsTheBody_ActComp5_finalAppliesItsEffects) {
    PlanRun run(planOf(kComposite, "(seq (act ActComp f))"));
    EXPECT_EQ(run.react(), Texts{"Qact(f, pre, {obj: male})"});
    // No start signal: the body runs, its actions named by their instance path.
    EXPECT_EQ(run.react("Ract(f, ok)"), Texts{"Qact(f.g, pre, {who: male})"});
    EXPECT_EQ(run.interpreter().status("0.0"), NodeStatus::Running);
    run.react("Ract(f.g, ok)");
    EXPECT_EQ(run.react("Ract(f.g, end)"),
              (Texts{"Qact(f.g, effet, {who: male})", "Qact(f.h, pre, {who: bras2})"}));
    EXPECT_EQ(run.interpreter().status("0.0:0.0"), NodeStatus::Done);
    run.react("Ract(f.h, ok)");
    EXPECT_EQ(run.react("Ract(f.h, end)"),
              (Texts{"Qact(f.h, effet, {who: bras2})", "Qact(f, effet, {obj: male})"}));
    EXPECT_EQ(run.interpreter().status("0.0"), NodeStatus::Done);
    EXPECT_TRUE(run.interpreter().completed());
}

TEST(Rules, ActComp4_nokTraps_ActComp6_redo_ActComp7_terminate) {
    PlanRun run(planOf(std::string(kComposite) + " (action a step (who \"x\"))",
                       "(seq (act ActComp f) (act ActAtom a))"));
    run.react();
    EXPECT_EQ(run.react("Ract(f, nok)"), Texts{"Qalarm(f, pre)"});
    EXPECT_EQ(run.react("Ract(f, redo)"), Texts{"Qact(f, pre, {obj: male})"});
    run.react("Ract(f, nok)");
    EXPECT_EQ(run.react("Ract(f, terminate)"),
              (Texts{"Qact(f, effet, {obj: male})", "Qact(a, pre, {who: x})"}));
}

TEST(Rules, ActComp2_notReadyWaitsDelayed_ActComp8_againWakesIt) {
    PlanRun run(
        planOf(std::string(kComposite) + " (action a step (who \"x\")) (sync G (before a f))",
               "(seq (par G (seq (act ActAtom a)) (seq (act ActComp f))))"));
    EXPECT_EQ(run.react(), Texts{"Qact(a, pre, {who: x})"});
    EXPECT_EQ(run.interpreter().status("0.0.1.0"), NodeStatus::Delayed);
    run.react("Ract(a, ok)");
    EXPECT_EQ(run.react("Ract(a, end)"),
              (Texts{"Qact(a, effet, {who: x})", "Qact(f, pre, {obj: male})"}));
    EXPECT_EQ(run.internal(), Texts{"Ract(f, again)"});
}

TEST(Rules, ActComp_nestedTwoDeepReadsDataReferencesAfreshAtEachLevel) {
    PlanRun run(std::string(kSteps)
                + "(class inner (kind composite) (params target) (action g step (who target))\n"
                  "  (body (seq (act ActAtom g))))\n"
                  "(class outer (kind composite) (params where) (action i inner (target where))\n"
                  "  (body (seq (act ActComp i))))\n"
                  "(action o outer (where *male.side))\n"
                  "(plan p (params) (seq (act ActComp o)))");
    EXPECT_EQ(run.react(), Texts{"Qval(male.side)"});
    EXPECT_EQ(run.react("Rval(male.side, left)"), Texts{"Qact(o, pre, {where: left})"});
    EXPECT_EQ(run.react("Ract(o, ok)"), Texts{"Qval(male.side)"});
    EXPECT_EQ(run.react("Rval(male.side, right)"), Texts{"Qact(o.i, pre, {target: right})"});
    EXPECT_EQ(run.react("Ract(o.i, ok)"), Texts{"Qval(male.side)"});
    EXPECT_EQ(run.react("Rval(male.side, up)"), Texts{"Qact(o.i.g, pre, {who: up})"});
    EXPECT_EQ(run.interpreter().status("0.0:0.0:0.0"), NodeStatus::Checking);
}

namespace {

const char *const kConditions = "(condition c1 (> *x 1)) (condition c2 (> *x 2))\n"
                                "(action a step (who \"1\")) (action b step (who \"2\")) "
                                "(action c step (who \"3\"))";

std::string condPlan(bool otherwise) {
    return std::string(kSteps) + kConditions
           + "\n(plan p (params (speed 0.5)) (seq (cond (condition c1) (seq (act ActAtom a)) "
             "(condition c2) (seq (act ActAtom b))"
           + (otherwise ? " (condition T) (seq (act ActAtom c))" : "") + ")))";
}

} // namespace

TEST(Rules, Cond1_theFirstConditionIsAskedWithTheScopesParameters) {
    PlanRun run(condPlan(true));
    EXPECT_EQ(run.react(), Texts{"Qcond(c1, {speed: 0.5})"});
    EXPECT_EQ(run.interpreter().waiting()[0].what, "condition");
}

TEST(Rules, Cond2_okRunsItsBranchAndSkipsTheOthers) {
    PlanRun run(condPlan(true));
    run.react();
    EXPECT_EQ(run.react("Rcond(c1, ok)"), Texts{"Qact(a, pre, {who: 1})"});
    EXPECT_EQ(run.interpreter().status("0.0.1"), NodeStatus::Skipped);
    EXPECT_EQ(run.interpreter().status("0.0.2.0"), NodeStatus::Skipped);
}

TEST(Rules, Cond3_nokAsksTheNextCondition_Cond4_otherwiseRunsAtOnce) {
    PlanRun run(condPlan(true));
    run.react();
    EXPECT_EQ(run.react("Rcond(c1, nok)"), Texts{"Qcond(c2, {speed: 0.5})"});
    EXPECT_EQ(run.interpreter().status("0.0.0"), NodeStatus::Skipped);
    EXPECT_EQ(run.react("Rcond(c2, nok)"), Texts{"Qact(c, pre, {who: 3})"});
}

TEST(Rules, Cond_withNoConditionHoldingAndNoOtherwiseReducesToNothing) {
    PlanRun run(condPlan(false));
    run.react();
    run.react("Rcond(c1, nok)");
    EXPECT_EQ(run.react("Rcond(c2, nok)"), Texts{});
    EXPECT_TRUE(run.interpreter().completed());
}

TEST(Rules, Tq1_asksBeforeEachIteration_Tq2_okRunsTheBody_Tq3_nokEndsTheLoop) {
    PlanRun run(planOf("(condition more (< *n 3)) (action a step (who \"w\"))",
                       "(seq (tq (condition more) (seq (act ActAtom a))))"));
    EXPECT_EQ(run.react(), Texts{"Qcond(more, {})"});
    EXPECT_EQ(run.react("Rcond(more, ok)"), Texts{"Qact(a, pre, {who: w})"});
    EXPECT_EQ(run.interpreter().iterations("0.0"), 1);
    run.react("Ract(a, ok)");
    EXPECT_EQ(run.react("Ract(a, end)"), (Texts{"Qact(a, effet, {who: w})", "Qcond(more, {})"}));
    EXPECT_EQ(run.react("Rcond(more, ok)"), Texts{"Qact(a, pre, {who: w})"});
    EXPECT_EQ(run.interpreter().iterations("0.0"), 2);
    run.react("Ract(a, ok)");
    run.react("Ract(a, end)");
    EXPECT_EQ(run.react("Rcond(more, nok)"), Texts{});
    EXPECT_TRUE(run.interpreter().completed());
}

TEST(Rules, Tq_onTStartsAtMostOneIterationPerReaction) {
    PlanRun run("(plan p (params) (seq (tq (condition T) (seq nothing))))");
    run.react();
    EXPECT_EQ(run.interpreter().iterations("0.0"), 1);
    EXPECT_TRUE(run.interpreter().canMoveWithoutInput());
    run.react();
    EXPECT_EQ(run.interpreter().iterations("0.0"), 2);
}

TEST(Rules, Par1_theBranchesStartTogether_Par4_Par5_finishedBranchesLeave) {
    PlanRun run(
        planOf(kTwoInSequence, "(seq (par none (seq (act ActAtom a)) (seq (act ActAtom b))))"));
    EXPECT_EQ(run.react(), (Texts{"Qact(a, pre, {who: bras1})", "Qact(b, pre, {who: bras2})"}));
    run.react("Ract(a, ok), Ract(b, ok)");
    EXPECT_EQ(run.react("Ract(a, end)"), Texts{"Qact(a, effet, {who: bras1})"});
    EXPECT_EQ(run.interpreter().status("0.0.0"), NodeStatus::Done);
    EXPECT_EQ(run.interpreter().status("0.0"), NodeStatus::Running);
    EXPECT_EQ(run.react("Ract(b, end)"), Texts{"Qact(b, effet, {who: bras2})"});
    EXPECT_EQ(run.interpreter().status("0.0"), NodeStatus::Done);
}

TEST(Rules, Par2_Par3_inputsAreDeliveredInTermOrderNotInputOrder) {
    PlanRun run(
        planOf(kTwoInSequence, "(seq (par none (seq (act ActAtom a)) (seq (act ActAtom b))))"));
    run.react();
    EXPECT_EQ(run.react("Ract(b, ok), Ract(a, ok)"),
              (Texts{"Qact(a, start, {who: bras1})", "Qact(b, start, {who: bras2})"}));
}

TEST(Rules, React1_asksForTheEvent_React2_itsFirstOccurrenceReducesIt) {
    PlanRun run(planOf("(event door \"the door opens\") (event bell \"\")",
                       "(seq (par none (seq (react door)) (seq (react bell))))"));
    EXPECT_EQ(run.react(), (Texts{"Qevent(door, {})", "Qevent(bell, {})"}));
    EXPECT_EQ(run.react("Revent(door), Revent(nobody)"), Texts{});
    EXPECT_EQ(run.ignoredReasons(), Texts{"no branch awaits event 'nobody'"});
    EXPECT_EQ(run.interpreter().waiting().size(), 1u);
    run.react("Revent(bell)");
    EXPECT_TRUE(run.interpreter().completed());
}

TEST(Rules, Alt1_asksTheOperator_Alt2_theChosenBranchRuns) {
    PlanRun run(
        planOf(kTwoInSequence, "(seq (alt 7 (seq (act ActAtom a)) (seq (act ActAtom b))))"));
    EXPECT_EQ(run.react(), Texts{"Qalt(7)"});
    EXPECT_EQ(run.react("Ralt(7, 3)"), Texts{});
    EXPECT_EQ(run.ignoredReasons(), Texts{"alternative 7 has branches 1 to 2, not 3"});
    EXPECT_EQ(run.react("Ralt(7, 2)"), Texts{"Qact(b, pre, {who: bras2})"});
    EXPECT_EQ(run.interpreter().status("0.0.0"), NodeStatus::Skipped);
}

TEST(Rules, With_membersArmedStartTogetherWhenTheLastPasses) {
    PlanRun run(planOf(std::string(kTwoInSequence) + " (sync G (with a b))",
                       "(seq (par G (seq (act ActAtom a)) (seq (act ActAtom b))))"));
    run.react();
    EXPECT_EQ(run.react("Ract(a, ok)"), Texts{});
    EXPECT_EQ(run.interpreter().status("0.0.0.0"), NodeStatus::Armed);
    EXPECT_EQ(run.react("Ract(b, ok)"),
              (Texts{"Qact(a, start, {who: bras1})", "Qact(b, start, {who: bras2})"}));
}

TEST(Rules, With_aPartnerThatTrapsKeepsTheOthersArmedUntilRedone) {
    PlanRun run(planOf(std::string(kTwoInSequence) + " (sync G (with a b))",
                       "(seq (par G (seq (act ActAtom a)) (seq (act ActAtom b))))"));
    run.react();
    EXPECT_EQ(run.react("Ract(a, ok), Ract(b, nok)"), Texts{"Qalarm(b, pre)"});
    EXPECT_EQ(run.interpreter().status("0.0.0.0"), NodeStatus::Armed);
    EXPECT_EQ(run.react("Ract(b, redo)"), Texts{"Qact(b, pre, {who: bras2})"});
    EXPECT_EQ(run.react("Ract(b, ok)"),
              (Texts{"Qact(a, start, {who: bras1})", "Qact(b, start, {who: bras2})"}));
}

TEST(Rules, Expressions_dataReferencesAreReadBeforeTheQuery) {
    PlanRun run(planOf("(action a step (who (+ *battery 1)))", "(seq (act ActAtom a))"));
    EXPECT_EQ(run.react(), Texts{"Qval(battery)"});
    EXPECT_EQ(run.react("Rval(battery, 41)"), Texts{"Qact(a, pre, {who: 42})"});
}

TEST(Rules, Expressions_anEvaluationErrorTrapsWithAnAlarmNotACrash) {
    PlanRun run(planOf("(action a step (who (/ 1 0)))", "(seq (act ActAtom a))"));
    EXPECT_EQ(run.react(), Texts{"Qalarm(a, pre, who: division by zero)"});
    EXPECT_EQ(run.interpreter().status("0.0"), NodeStatus::Trapped);
}

TEST(Rules, IgnoredInputs_eachWithItsReason) {
    PlanRun run(planOf(kTwoInSequence, "(seq (act ActAtom a))"));
    run.react();
    EXPECT_EQ(run.react("Ract(ghost, ok), Rcond(c, ok), Ract(a, redo), Ralt(1, 1), Rval(x, 1)"),
              Texts{});
    EXPECT_EQ(
        run.ignoredReasons(),
        (Texts{"action 'ghost' waits for no answer", "no node waits for condition 'c'",
               "'a' is not trapped", "alternative '1' was not asked", "nobody asked for *x"}));
}

TEST(Rules, IgnoredInputs_stopWinsOverEndInOneReaction) {
    PlanRun run(planOf(kTwoInSequence, "(seq (act ActAtom a))"));
    run.react();
    run.react("Ract(a, ok)");
    EXPECT_EQ(run.react("Ract(a, end), Ract(a, stop)"), Texts{"Qalarm(a, interrupt)"});
    EXPECT_EQ(run.ignoredReasons(), Texts{"stop wins over end in one reaction"});
}

namespace {

class RecordingObserver : public exec::InterpreterObserver {
public:
    void statusChanged(const std::string &id, exec::NodeStatus status) override {
        events.push_back(id + " " + exec::statusName(status));
    }
    void loopIteration(const std::string &id, int iteration) override {
        events.push_back(id + " iteration " + std::to_string(iteration));
    }
    void signalEmitted(const exec::Signal &signal) override {
        events.push_back(exec::toText(signal));
    }
    std::vector<std::string> events;
};

} // namespace

TEST(Observer, reportsStatusChangesAndSignalsInFiringOrder) {
    PlanRun run(planOf("(condition more (< *n 1)) (action a step (who \"w\"))",
                       "(seq (tq (condition more) (seq (act ActAtom a))))"));
    RecordingObserver observer;
    Subscription watching = run.interpreter().observe(observer);
    run.react();
    run.react("Rcond(more, ok)");
    run.react("Ract(a, ok)");
    run.react("Ract(a, end)");
    run.react("Rcond(more, nok)");
    EXPECT_EQ(observer.events,
              (Texts{"0 running", "0.0 running", "Qcond(more, {})", "0.0 checking",
                     "0.0 iteration 1", "0.0 running", "0.0.0 running", "Qact(a, pre, {who: w})",
                     "0.0.0.0 checking", "Qact(a, start, {who: w})", "0.0.0.0 running",
                     "Qact(a, effet, {who: w})", "0.0.0.0 done", "0.0.0 done", "Qcond(more, {})",
                     "0.0 checking", "0.0 done", "0 done"}));
}
