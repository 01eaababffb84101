// Online modification (semantics.md §9): an edit touches only pending nodes, the edited
// plan must check, and the running par's graph follows the edit.

#include "interpreter_support.h"
#include "lang/parser.h"

using namespace yalta;
using namespace yalta::test;

namespace {

lang::Node term(const std::string &instruction) {
    lang::ParseResult parsed = lang::parse("(plan p (params) (seq " + instruction + "))");
    EXPECT_TRUE(parsed.diagnostics.empty());
    return parsed.program.plan->body.children.at(0);
}

const char *const kPlan = "(class step (kind atomic))\n"
                          "(action a step) (action b step) (action c step) (action d step)\n"
                          "(action e step)\n"
                          "(sync G (before c b))\n"
                          "(plan p (params) (seq (par G (seq (act ActAtom a) (act ActAtom b))\n"
                          "                             (seq (act ActAtom c) (act ActAtom d)))))";

} // namespace

TEST(PlanEdit, aPendingNodeIsReplacedAndTheNextReactionRunsTheEditedPlan) {
    PlanRun run(kPlan);
    EXPECT_EQ(run.react(), (Texts{"Qact(a, pre, {})", "Qact(c, pre, {})"}));
    exec::EditVerdict verdict = run.interpreter().apply({"0.0.1.1", term("(act ActAtom e)")});
    EXPECT_TRUE(verdict.accepted) << verdict.reason;
    run.react("Ract(c, ok)");
    EXPECT_EQ(run.react("Ract(c, end)"), (Texts{"Qact(c, effet, {})", "Qact(e, pre, {})"}));
}

TEST(PlanEdit, aNodeThatLeftPendingIsRefusedWithItsStatus) {
    PlanRun run(kPlan);
    run.react();
    exec::EditVerdict verdict = run.interpreter().verify({"0.0.0.0", term("(act ActAtom e)")});
    EXPECT_FALSE(verdict.accepted);
    EXPECT_EQ(verdict.node, "0.0.0.0");
    EXPECT_EQ(verdict.status, exec::NodeStatus::Checking);
    // A branch that holds a running action is not pending either.
    exec::EditVerdict branch = run.interpreter().verify({"0.0.1", term("(seq (act ActAtom e))")});
    EXPECT_FALSE(branch.accepted);
    EXPECT_EQ(branch.node, "0.0.1");
}

TEST(PlanEdit, anEditThatBreaksTheSyncRulesOrTheNamesIsRefused) {
    PlanRun run(kPlan);
    run.react();
    // b is still pending, but sync G names it: replaced by e, the rule names nothing.
    exec::EditVerdict rule = run.interpreter().verify({"0.0.0.1", term("(act ActAtom e)")});
    EXPECT_FALSE(rule.accepted);
    EXPECT_NE(rule.reason.find("sync 'G': 'b'"), std::string::npos) << rule.reason;
    // A replacement naming an action twice does not check.
    exec::EditVerdict twice = run.interpreter().verify({"0.0.1.1", term("(act ActAtom a)")});
    EXPECT_FALSE(twice.accepted);
    EXPECT_NE(twice.reason.find("used more than once"), std::string::npos) << twice.reason;
    exec::EditVerdict unknown = run.interpreter().verify({"0.0.1.1", term("(act ActAtom ghost)")});
    EXPECT_FALSE(unknown.accepted);
    EXPECT_NE(unknown.reason.find("unknown action 'ghost'"), std::string::npos);
    EXPECT_FALSE(run.interpreter().verify({"0.9", term("nothing")}).accepted);
}

TEST(PlanEdit, theRunningParsGraphIsRecomputedAndItsDelayedActionsCheckAgain) {
    // b waits for c; the edit moves c's successor d out, and b still waits for c only.
    PlanRun run(kPlan);
    run.react();
    EXPECT_EQ(run.interpreter().status("0.0.0.1"), exec::NodeStatus::Pending); // a still runs
    run.react("Ract(a, ok), Ract(c, ok)");
    run.react("Ract(a, end)");
    EXPECT_EQ(run.interpreter().status("0.0.0.1"), exec::NodeStatus::Delayed);
    exec::EditVerdict waiting = run.interpreter().verify({"0.0.0.1", term("(act ActAtom e)")});
    EXPECT_FALSE(waiting.accepted); // a delayed action waits: it has left pending
    EXPECT_EQ(waiting.status, exec::NodeStatus::Delayed);
    ASSERT_TRUE(run.interpreter().apply({"0.0.1.1", term("(act ActAtom e)")}).accepted);
    EXPECT_EQ(run.react(), Texts{}); // b checks again and is still delayed: c runs on
    EXPECT_EQ(run.interpreter().status("0.0.0.1"), exec::NodeStatus::Delayed);
    EXPECT_EQ(run.react("Ract(c, end)"),
              (Texts{"Qact(c, effet, {})", "Qact(e, pre, {})", "Qact(b, pre, {})"}));
}
