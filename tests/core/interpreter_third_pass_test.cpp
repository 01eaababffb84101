// The decisions of semantics.md §10 and the two phases of a reaction (§3), found by
// running unseen plans: one test each, named after the rule it concerns.

#include "interpreter_support.h"

using namespace yalta;
using namespace yalta::test;
using exec::NodeStatus;

namespace {

const char *const kStep = "(class step (kind atomic) (params who))\n";

std::string planOf(const std::string &declarations, const std::string &term) {
    return std::string(kStep) + declarations + "\n(plan p (params) " + term + ")";
}

// `a` reads *x.side; b and c are plain.
const char *const kReader = "(action a step (who *x.side)) (action b step (who \"b\"))"
                            " (action c step (who \"c\"))";

} // namespace

TEST(ThirdPass, ActAtom3_startReadsTheDataAfresh_ActAtom7_andSoDoesEffet) {
    PlanRun run(planOf(kReader, "(seq (act ActAtom a))"));
    EXPECT_EQ(run.react(), Texts{"Qval(x.side)"});
    EXPECT_EQ(run.react("Rval(x.side, left)"), Texts{"Qact(a, pre, {who: left})"});
    EXPECT_EQ(run.react("Ract(a, ok)"), Texts{"Qval(x.side)"});
    EXPECT_EQ(run.interpreter().waiting().front().state, "values");
    EXPECT_EQ(run.react("Rval(x.side, right)"), Texts{"Qact(a, start, {who: right})"});
    EXPECT_EQ(run.react("Ract(a, end)"), Texts{"Qval(x.side)"});
    EXPECT_EQ(run.react("Rval(x.side, up)"), Texts{"Qact(a, effet, {who: up})"});
    EXPECT_TRUE(run.interpreter().completed());
}

TEST(ThirdPass, ActAtom9_backReadsTheDataAfresh) {
    PlanRun run(planOf(kReader, "(seq (act ActAtom a))"));
    run.react();
    run.react("Rval(x.side, left)");
    run.react("Ract(a, ok)");
    run.react("Rval(x.side, left)");
    EXPECT_EQ(run.react("Ract(a, stop)"), Texts{"Qalarm(a, interrupt)"});
    EXPECT_EQ(run.react("Ract(a, back)"), Texts{"Qval(x.side)"});
    EXPECT_EQ(run.react("Rval(x.side, down)"), Texts{"Qact(a, back, {who: down})"});
    EXPECT_EQ(run.interpreter().status("0.0"), NodeStatus::Running);
}

TEST(ThirdPass, ActCont3_theStartAndItsEffetShareOneRead) {
    PlanRun run(planOf("(class follow (kind continuous) (params who))"
                       " (action t follow (who *x.side))",
                       "(seq (act ActCont t))"));
    run.react();
    run.react("Rval(x.side, left)");
    EXPECT_EQ(run.react("Ract(t, ok)"), Texts{"Qval(x.side)"});
    EXPECT_EQ(
        run.react("Rval(x.side, right)"),
        (Texts{"Qact(t, start, {who: right})", "Qact(t, effet, {who: right})", "Qact(t, end)"}));
}

TEST(ThirdPass, ActAtom10_terminateEvaluatesTheParametersAndTrapsAgainIfTheyFail) {
    PlanRun run(planOf("(action a step (who (/ 1 *n)))", "(seq (act ActAtom a))"));
    EXPECT_EQ(run.react(), Texts{"Qval(n)"});
    EXPECT_EQ(run.react("Rval(n, 0)"), Texts{"Qalarm(a, pre, who: division by zero)"});
    // terminate -> final -> effet with the action's own parameters, which still fail.
    EXPECT_EQ(run.react("Ract(a, terminate)"), Texts{"Qval(n)"});
    EXPECT_EQ(run.react("Rval(n, 0)"), Texts{"Qalarm(a, pre, who: division by zero)"});
    EXPECT_EQ(run.interpreter().status("0.0"), NodeStatus::Trapped);
    run.react("Ract(a, terminate)");
    EXPECT_EQ(run.react("Rval(n, 4)"), Texts{"Qact(a, effet, {who: 0.25})"});
    EXPECT_TRUE(run.interpreter().completed());
}

TEST(ThirdPass, Par6_aContinuousActionLaunchedByTwoIterationsIsStoppedOnce) {
    PlanRun run(planOf("(class follow (kind continuous) (params who))"
                       " (action t follow (who \"t\")) (condition more (> 1 0))",
                       "(seq (par none (seq (tq (condition more) (seq (act ActCont t))))))"));
    run.react();
    for (int i = 0; i < 2; ++i) {
        EXPECT_EQ(run.react("Rcond(more, ok)"), Texts{"Qact(t, pre, {who: t})"});
        EXPECT_EQ(run.react("Ract(t, ok)"), (Texts{"Qact(t, start, {who: t})",
                                                   "Qact(t, effet, {who: t})", "Qcond(more, {})"}));
    }
    EXPECT_EQ(run.react("Rcond(more, nok)"), Texts{"Qact(t, end)"});
    EXPECT_TRUE(run.interpreter().completed());
}

// Phase 1 (semantics.md §3): the node whose last Rval arrives sends its signal there;
// the next instruction of its sequence fires in phase 2, after what phase 1 emitted for
// the nodes behind it in term order.
TEST(ThirdPass, Seq2_theNextInstructionFiresInPhase2AfterTheLastRvalsSignal) {
    PlanRun run(planOf(
        kReader, "(seq (par none (seq (act ActAtom a) (act ActAtom c)) (seq (act ActAtom b))))"));
    EXPECT_EQ(run.react(), (Texts{"Qval(x.side)", "Qact(b, pre, {who: b})"}));
    run.react("Rval(x.side, left)");
    run.react("Ract(a, ok)");
    run.react("Rval(x.side, left)");
    EXPECT_EQ(run.react("Ract(a, end)"), Texts{"Qval(x.side)"});
    EXPECT_EQ(run.react("Rval(x.side, left), Ract(b, nok)"),
              (Texts{"Qact(a, effet, {who: left})", "Qalarm(b, pre)", "Qact(c, pre, {who: c})"}));
}

TEST(ThirdPass, Par6_theEndOfAParWhoseLastBranchReducesInPhase1FiresInPhase2) {
    PlanRun run(planOf("(class follow (kind continuous) (params who)) (event ev)"
                       " (action t follow (who \"t\")) (action b step (who \"b\"))",
                       "(seq (par none (seq (par none (seq (act ActCont t)) (seq (react ev))))"
                       " (seq (act ActAtom b))))"));
    run.react();
    run.react("Ract(t, ok)");
    EXPECT_EQ(run.react("Revent(ev), Ract(b, nok)"), (Texts{"Qalarm(b, pre)", "Qact(t, end)"}));
}

TEST(ThirdPass, With_anArmedPartnerFreedInPhase1StartsInPhase2) {
    PlanRun run(planOf("(action a step (who \"a\")) (action b step (who \"b\"))"
                       " (action d step (who \"d\")) (condition c (> 1 0)) (sync G (with a b))",
                       "(seq (par G (seq (act ActAtom a)) (seq (cond (condition c) (seq (act "
                       "ActAtom b)))) (seq (act ActAtom d))))"));
    run.react();
    EXPECT_EQ(run.react("Ract(a, ok)"), Texts{});
    EXPECT_EQ(run.interpreter().status("0.0.0.0"), NodeStatus::Armed);
    EXPECT_EQ(run.react("Rcond(c, nok), Ract(d, nok)"),
              (Texts{"Qalarm(d, pre)", "Qact(a, start, {who: a})"}));
}

TEST(ThirdPass, IgnoredInputs_anInputWithMoreArgumentsThanItsSignalTakesIsIgnored) {
    PlanRun run(planOf(kReader, "(seq (act ActAtom b))"));
    run.react();
    run.react("Ract(b, ok)");
    EXPECT_EQ(run.react("Ract(b, end, \"why\")"), Texts{});
    EXPECT_EQ(run.ignoredReasons(), Texts{"too many arguments"});
    EXPECT_EQ(run.interpreter().status("0.0"), NodeStatus::Running);
    // nok and stop carry a reason.
    EXPECT_EQ(run.react("Ract(b, stop, \"obstacle\")"), Texts{"Qalarm(b, interrupt, obstacle)"});
}

TEST(ThirdPass, Cond1_aConditionReadingItsDataIsListedAsValues) {
    PlanRun run(std::string(kStep)
                + "(condition c (> n 1)) (action b step (who \"b\"))\n"
                  "(plan p (params (n *x)) (seq (cond (condition c) (seq (act ActAtom b)))))");
    EXPECT_EQ(run.react(), Texts{"Qval(x)"});
    ASSERT_EQ(run.interpreter().waiting().size(), 1u);
    EXPECT_EQ(run.interpreter().waiting().front().what, "condition");
    EXPECT_EQ(run.interpreter().waiting().front().state, "values");
}
