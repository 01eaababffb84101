// The interpreter's run-time form (issue 14): term keys held inline, the action table,
// statuses by term-order place, a reaction kept by the driver. What each must keep is
// the behaviour of the form it replaced: term order, the first declaration of a name,
// a status by node id whatever holds it.

#include "exec/action_table.h"
#include "exec/status_table.h"
#include "exec/term_key.h"
#include "interpreter_support.h"
#include "lang/parser.h"

#include <thread>

using namespace yalta;
using namespace yalta::test;
using exec::detail::ActionTable;
using exec::detail::StatusTable;
using exec::detail::TermKey;

namespace {

TermKey keyOf(std::initializer_list<std::uint32_t> slots) {
    TermKey key;
    for (std::uint32_t slot : slots)
        key.push_back(slot);
    return key;
}

lang::Program parsed(const std::string &text) {
    lang::ParseResult result = lang::parse(text);
    EXPECT_TRUE(result.diagnostics.empty());
    return std::move(result.program);
}

} // namespace

TEST(TermKey, keysDeeperThanTheirInlineSlotsOrderByTermPositionAsShallowOnesDo) {
    TermKey deep = keyOf({0, 1, 2, 3, 4, 5, 6, 7, 8});
    TermKey deeper = keyOf({0, 1, 2, 3, 4, 5, 6, 7, 8, 0});
    TermKey later = keyOf({0, 1, 2, 3, 4, 5, 6, 7, 9});
    TermKey shallow = keyOf({0, 1, 3});
    EXPECT_EQ(deep.size(), 9U);
    EXPECT_LT(deep, deeper); // a node's sub-terms follow it
    EXPECT_LT(deeper, later);
    EXPECT_LT(later, shallow);
    EXPECT_LT(TermKey{}, shallow); // the root comes first
    EXPECT_EQ(deep, keyOf({0, 1, 2, 3, 4, 5, 6, 7, 8}));
    EXPECT_FALSE(deep < deep);
    TermKey copied = deeper;
    copied.push_back(4);
    EXPECT_LT(deeper, copied);
    EXPECT_EQ(deeper.size(), 10U); // the copy has its own slots
}

TEST(ActionTable, findsEveryActionOfALargePlanWithItsClassAndTheFirstOfTwoDeclarations) {
    std::string text = "(class step (kind atomic)) (class move (kind continuous))\n";
    for (int i = 0; i < 5000; ++i)
        text += "(action a" + std::to_string(i) + (i % 2 ? " move)\n" : " step)\n");
    text += "(action a7 step)\n(plan p (params) (seq (act ActAtom a0)))";
    lang::Program program = parsed(text);
    ActionTable::ClassIndex classes;
    for (const lang::ClassDecl &c : program.classes)
        classes.emplace(c.name.text, &c);
    ActionTable table(program.actions, classes);
    for (int i = 0; i < 5000; ++i) {
        std::string name = "a" + std::to_string(i);
        const exec::detail::ResolvedAction *found = table.find(name);
        ASSERT_NE(found, nullptr) << name;
        EXPECT_EQ(found->decl->name.text, name);
        EXPECT_EQ(found->cls->name.text, i % 2 ? "move" : "step");
    }
    // The second (action a7 step) does not replace the first, a move.
    EXPECT_EQ(table.find("a7")->decl, &program.actions[7]);
    EXPECT_EQ(table.find("a5000"), nullptr);
    EXPECT_EQ(table.find(""), nullptr);
    EXPECT_EQ(ActionTable().find("a0"), nullptr);
}

TEST(StatusTable, aNodesPlaceIsItsIndexInTermOrderAndItsStatusIsFoundByIdToo) {
    lang::Program program =
        parsed("(class step (kind atomic)) (action a step) (action b step)\n"
               "(plan p (params) (seq (act ActAtom a)\n"
               "  (par none (act ActAtom b) (act ActAtom a)) (act ActAtom b)))");
    const lang::Node &plan = program.plan->body;
    StatusTable table;
    table.index(plan);
    // Term order: 0 the seq, 1 a, 2 the par, 3 its first branch (a seq), 4 b, 5 the
    // second branch, 6 a, 7 b.
    StatusTable::ChildHint hint;
    EXPECT_EQ(table.childPlace(0, 0, hint), 1);
    EXPECT_EQ(table.childPlace(0, 1, hint), 2);
    EXPECT_EQ(table.childPlace(0, 2, hint), 7);
    EXPECT_EQ(table.childPlace(0, 1, hint), 2); // asked again, backwards
    StatusTable::ChildHint inner;
    EXPECT_EQ(table.childPlace(2, 1, inner), 5);
    EXPECT_EQ(table.childPlace(StatusTable::kNoPlace, 0, inner), StatusTable::kNoPlace);

    const std::string &innerB = plan.children[1].children[0].children[0].id;
    EXPECT_TRUE(table.set(4, innerB, exec::NodeStatus::Running));
    EXPECT_FALSE(table.set(4, innerB, exec::NodeStatus::Running)); // no change
    EXPECT_EQ(table.get(innerB), exec::NodeStatus::Running);
    // Set by id, read by place's id: one status per node.
    EXPECT_TRUE(table.set(StatusTable::kNoPlace, plan.children[2].id, exec::NodeStatus::Done));
    EXPECT_FALSE(table.set(7, plan.children[2].id, exec::NodeStatus::Done));
    EXPECT_EQ(table.get(plan.id), exec::NodeStatus::Pending);
    // A composite body's node, its id prefixed, is held by id.
    EXPECT_TRUE(table.set(StatusTable::kNoPlace, "0.0:0", exec::NodeStatus::Trapped));
    EXPECT_EQ(table.get("0.0:0"), exec::NodeStatus::Trapped);

    std::map<std::string, exec::NodeStatus> before = table.all();
    EXPECT_EQ(before.size(), 3U);
    table.keepById();
    EXPECT_FALSE(table.byPlace());
    EXPECT_EQ(table.all(), before);
    EXPECT_EQ(table.get(innerB), exec::NodeStatus::Running);
    EXPECT_EQ(table.childPlace(0, 0, hint), StatusTable::kNoPlace);
    EXPECT_TRUE(table.set(4, innerB, exec::NodeStatus::Done)); // a place no longer counts
    EXPECT_EQ(table.get(innerB), exec::NodeStatus::Done);
}

TEST(Interpreter, aReactionIntoOneTheDriverKeepsIsTheReactionReturned) {
    const char *plan = "(class step (kind atomic)) (action a step) (action b step)\n"
                       "(plan p (params) (seq (act ActAtom a)\n"
                       "  (cond (c1 (act ActAtom b)) (else nothing)) (act ActAtom a)))";
    lang::Analysis analysis = lang::analyze(plan);
    exec::Interpreter returned(analysis.program);
    exec::Interpreter kept(analysis.program);
    exec::Reaction into;
    const char *const inputs[] = {"",
                                  "Ract(a, ok)",
                                  "Ract(a, end)",
                                  "Rcond(c1, ok)",
                                  "Ract(b, ok), Ract(zz, ok)",
                                  "Ract(b, end)",
                                  "Ract(a, ok)",
                                  "Ract(a, end)"};
    for (const char *in : inputs) {
        std::vector<exec::Signal> signals = PlanRun::parseInputs(in);
        exec::Reaction expected = returned.react(signals);
        kept.react(signals, into);
        EXPECT_EQ(into.outputs, expected.outputs) << in;
        EXPECT_EQ(into.internal, expected.internal) << in;
        ASSERT_EQ(into.ignored.size(), expected.ignored.size()) << in;
        for (std::size_t i = 0; i < into.ignored.size(); ++i)
            EXPECT_EQ(into.ignored[i].reason, expected.ignored[i].reason);
    }
    EXPECT_TRUE(kept.completed());
    EXPECT_EQ(kept.status("0.1"), exec::NodeStatus::Done);
    for (const char *id : {"0", "0.0", "0.1", "0.1.0", "0.1.1", "0.2"})
        EXPECT_EQ(kept.status(id), returned.status(id)) << id;
}

TEST(Interpreter, statusesHoldByIdAcrossAnEditOfTheRunningPlanAndInsideACompositeBody) {
    PlanRun run("(class step (kind atomic)) (action a step) (action b step) (action e step)\n"
                "(class pair (kind composite) (action x step) (body (seq (act ActAtom x))))\n"
                "(action cm pair)\n"
                "(plan p (params) (seq (act ActAtom a) (act ActComp cm) (act ActAtom b)))");
    exec::Interpreter &interpreter = run.interpreter();
    run.react();
    EXPECT_EQ(interpreter.status("0.0"), exec::NodeStatus::Checking);
    run.react("Ract(a, ok)");
    EXPECT_EQ(interpreter.status("0.0"), exec::NodeStatus::Running);
    lang::ParseResult edit = lang::parse("(plan p (params) (seq (act ActAtom e)))");
    exec::EditVerdict verdict = interpreter.apply({"0.2", edit.program.plan->body.children.at(0)});
    ASSERT_TRUE(verdict.accepted) << verdict.reason;
    EXPECT_EQ(interpreter.status("0.0"), exec::NodeStatus::Running); // kept through the edit
    EXPECT_EQ(run.react("Ract(a, end)"), (Texts{"Qact(a, effet, {})", "Qact(cm, pre, {})"}));
    EXPECT_EQ(interpreter.status("0.0"), exec::NodeStatus::Done);
    EXPECT_EQ(run.react("Ract(cm, ok)"), (Texts{"Qact(cm.x, pre, {})"}));
    EXPECT_EQ(interpreter.status("0.1"), exec::NodeStatus::Running);
    EXPECT_EQ(interpreter.status("0.1:0.0"), exec::NodeStatus::Checking);
    run.react("Ract(cm.x, ok)");
    EXPECT_EQ(run.react("Ract(cm.x, end)"),
              (Texts{"Qact(cm.x, effet, {})", "Qact(cm, effet, {})", "Qact(e, pre, {})"}));
    EXPECT_EQ(interpreter.status("0.1:0.0"), exec::NodeStatus::Done);
    EXPECT_EQ(interpreter.status("0.1"), exec::NodeStatus::Done);
    EXPECT_EQ(interpreter.status("0.2"), exec::NodeStatus::Checking); // the edited node runs
}

// A run resumed in a job thread (util/large_stack) goes on and ends in another: its
// runners' memory belongs to the run, not to the thread that made them.
TEST(Interpreter, aRunMadeInOneThreadGoesOnAndEndsInAnother) {
    lang::Analysis analysis =
        lang::analyze("(class step (kind atomic)) (action a step)\n"
                      "(action b step)\n"
                      "(plan p (params) (seq (act ActAtom a) (act ActAtom b)))");
    std::unique_ptr<exec::Interpreter> interpreter;
    std::thread maker([&] {
        interpreter = std::make_unique<exec::Interpreter>(analysis.program);
        interpreter->react({});
        interpreter->react(PlanRun::parseInputs("Ract(a, ok)"));
    });
    maker.join();
    EXPECT_EQ(PlanRun::texts(interpreter->react(PlanRun::parseInputs("Ract(a, end)")).outputs),
              (Texts{"Qact(a, effet, {})", "Qact(b, pre, {})"}));
    interpreter->react(PlanRun::parseInputs("Ract(b, ok)"));
    interpreter->react(PlanRun::parseInputs("Ract(b, end)"));
    EXPECT_TRUE(interpreter->completed());
    interpreter.reset();
}
