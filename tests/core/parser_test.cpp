#include "lang/gathered_nodes.h"
#include "lang/parser.h"
#include "lang/printer.h"
#include "test_support.h"
#include "util/large_stack.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace yalta::lang;
using yalta::test::describe;

namespace {

const Node &planBody(const ParseResult &r) {
    return r.program.plan->body;
}

ParseResult parseOk(const std::string &text) {
    ParseResult r = parse(text);
    EXPECT_TRUE(r.diagnostics.empty()) << describe(r.diagnostics);
    EXPECT_TRUE(r.program.plan.has_value());
    return r;
}

} // namespace

TEST(Parser, everyTopLevelForm) {
    ParseResult r = parseOk(R"((yalta 1)
(relation holds 2)
(event door_open "the door opened")
(condition ready (holds "bras1" "male"))
(class step (kind atomic) (params who) (duration 1 inf) (mode semi)
  (primitive move (effector who) (target (vec 0 0.5 1)))
  (pre (not (holds who "x")))
  (rule watch (when (< *battery 10)) (then (alarm "low") (stop)))
  (effects (add (holds who "x")) (del (holds who "y")) (set *battery (- *battery 1))))
(action a1 step (who "bras1"))
(sync G (before a1 a1))
(rule global (when (> *battery 100)) (then (interrupt)))
(plan p (params (speed 0.5)) (seq (act ActAtom a1)))
)");
    const Program &p = r.program;
    ASSERT_TRUE(p.header);
    EXPECT_EQ(p.header->version, 1);
    ASSERT_EQ(p.relations.size(), 1u);
    EXPECT_EQ(p.relations[0].arity, 2);
    EXPECT_EQ(p.events[0].description, "the door opened");
    EXPECT_EQ(p.conditions[0].expr.kind, ExprKind::Call);
    const ClassDecl &c = p.classes[0];
    EXPECT_EQ(c.kind, ClassKind::Atomic);
    EXPECT_EQ(c.params.size(), 1u);
    EXPECT_EQ(c.duration->min, 1.0);
    EXPECT_TRUE(std::isinf(c.duration->max));
    EXPECT_EQ(c.mode, Mode::Semi);
    EXPECT_EQ(c.primitive->name.text, "move");
    EXPECT_EQ(c.primitive->args.size(), 2u);
    EXPECT_EQ(c.rules[0].then.size(), 2u);
    EXPECT_EQ(c.rules[0].then[1].kind, EffectKind::Stop);
    ASSERT_EQ(c.effects.size(), 3u);
    EXPECT_EQ(c.effects[2].kind, EffectKind::Set);
    EXPECT_EQ(c.effects[2].text, "battery");
    EXPECT_EQ(p.actions[0].actuals[0].value.text, "bras1");
    EXPECT_EQ(p.syncs[0].rules[0].kind, SyncKind::Before);
    EXPECT_EQ(p.rules[0].then[0].kind, EffectKind::Interrupt);
    EXPECT_EQ(p.plan->params[0].value.number, 0.5);
}

TEST(Parser, positionsOfDeclarationsAndNodes) {
    ParseResult r = parseOk("(class step (kind atomic))\n(action a1 step)\n"
                            "(plan p (params)\n  (seq\n    (act ActAtom a1)))");
    EXPECT_EQ(r.program.classes[0].pos.line, 1);
    EXPECT_EQ(r.program.classes[0].name.pos.column, 8);
    EXPECT_EQ(r.program.actions[0].className.pos.column, 12);
    const Node &act = planBody(r).children[0];
    EXPECT_EQ(act.pos.line, 5);
    EXPECT_EQ(act.pos.column, 5);
    EXPECT_EQ(act.name.pos.column, 18);
}

TEST(Parser, statesOfEveryConstruct) {
    ParseResult r = parseOk(R"((plan p (params) (seq
  (act ActAtom a delay) (act ActAtom b await) (act ActAtom c armed) (act ActAtom d exec)
  (act ActAtom e final) (act ActAtom f trap) (act ActAtom g nil)
  (par exec none (seq (react ev await)))
  (par final G (seq nothing))
  (alt await 3 (seq nothing))
  (cond (condition c1 await) (seq nothing))
  (tq (condition c2 nil) (seq nothing)))))");
    const auto &i = planBody(r).children;
    EXPECT_EQ(i[0].state, State::Delay);
    EXPECT_EQ(i[1].state, State::Await);
    EXPECT_EQ(i[2].state, State::Armed);
    EXPECT_EQ(i[3].state, State::Exec);
    EXPECT_EQ(i[4].state, State::Final);
    EXPECT_EQ(i[5].state, State::Trap);
    EXPECT_EQ(i[6].state, State::Nil);
    EXPECT_EQ(i[7].state, State::Exec);
    EXPECT_EQ(i[7].children[0].children[0].state, State::Await);
    EXPECT_EQ(i[8].state, State::Final);
    EXPECT_EQ(i[8].name.text, "G");
    EXPECT_EQ(i[9].state, State::Await);
    EXPECT_EQ(i[9].name.text, "3");
    EXPECT_EQ(i[10].guards[0].state, State::Await);
    EXPECT_EQ(i[11].guards[0].state, State::Nil);
}

TEST(Parser, aStateWordAloneIsTheNumberOrTheSyncName) {
    // `begin` followed by a branch is the alternative's (symbolic) number, not a state.
    ParseResult r =
        parseOk("(plan p (params) (seq (alt begin (seq nothing)) (par exec (seq nothing))))");
    EXPECT_EQ(planBody(r).children[0].name.text, "begin");
    EXPECT_EQ(planBody(r).children[0].state, State::Begin);
    EXPECT_EQ(planBody(r).children[1].name.text, "exec");
    EXPECT_EQ(planBody(r).children[1].state, State::Begin);
}

TEST(Parser, grammarSpellingsOfActionTypesAreAliases) {
    ParseResult r =
        parseOk("(plan p (params) (seq (act Act_Atom a) (act Act_Cont b) (act Act_Comp c)))");
    const auto &i = planBody(r).children;
    EXPECT_EQ(i[0].actType, ActType::Atom);
    EXPECT_EQ(i[1].actType, ActType::Cont);
    EXPECT_EQ(i[2].actType, ActType::Comp);
    EXPECT_NE(print(r.program).find("(act ActCont b)"), std::string::npos);
}

TEST(Parser, aSingleInstructionBranchIsWrappedInASeq) {
    ParseResult r = parseOk("(plan p (params) (par none (act ActAtom a) (seq (act ActAtom b))))");
    const Node &par = planBody(r).children[0];
    ASSERT_EQ(par.children.size(), 2u);
    EXPECT_EQ(par.children[0].kind, NodeKind::Seq);
    EXPECT_EQ(par.children[0].children[0].name.text, "a");
    EXPECT_EQ(planBody(r).kind, NodeKind::Seq); // the plan term itself too
}

TEST(Parser, nestedSeqsAreFlattenedAndIdsFollowTheFlatTerm) {
    ParseResult r = parseOk("(plan p (params) (seq (act ActAtom a) (seq (act ActAtom b) "
                            "(seq (act ActAtom c))) (act ActAtom d)))");
    const Node &body = planBody(r);
    ASSERT_EQ(body.children.size(), 4u);
    EXPECT_EQ(body.id, "0");
    EXPECT_EQ(body.children[2].name.text, "c");
    EXPECT_EQ(body.children[2].id, "0.2");
    EXPECT_EQ(body.children[3].id, "0.3");
}

TEST(Parser, idsArePathsOfSubTerms) {
    ParseResult r = parseOk("(plan p (params) (seq (par none (seq (act ActAtom a)) "
                            "(seq (cond (condition c) (seq (act ActAtom b)) (condition T) "
                            "(seq (tq (condition d) (seq (act ActAtom e)))))))))");
    const Node &par = planBody(r).children[0];
    EXPECT_EQ(par.id, "0.0");
    EXPECT_EQ(par.children[0].children[0].id, "0.0.0.0");
    const Node &cond = par.children[1].children[0];
    EXPECT_EQ(cond.id, "0.0.1.0");
    EXPECT_EQ(cond.children[1].children[0].id, "0.0.1.0.1.0");
    EXPECT_EQ(cond.children[1].children[0].children[0].children[0].id, "0.0.1.0.1.0.0.0");
}

TEST(Parser, aCheckpointKeepsNestedSeqsAndInstancePaths) {
    ParseResult r = parse("(plan p (params) (seq (seq (act ActAtom cm.go exec) "
                          "(act ActComp cm final))))\n(checkpoint (step 3) (time 1.5))");
    ASSERT_TRUE(r.diagnostics.empty()) << describe(r.diagnostics);
    ASSERT_TRUE(r.program.isCheckpoint());
    const Node &marker = planBody(r).children[0];
    EXPECT_EQ(marker.kind, NodeKind::Seq);
    EXPECT_EQ(marker.children[0].name.text, "cm.go");
    ASSERT_EQ(r.program.checkpoint->items.size(), 2u);
    EXPECT_EQ(r.program.checkpoint->items[1].items[1].number, 1.5);
}

TEST(Parser, commentsAttachToTheNextForm) {
    ParseResult r = parseOk("; about the class\n(class step (kind atomic)\n  ; the duration\n"
                            "  (duration 1 2))\n(action a step)\n(plan p (params)\n  (seq\n"
                            "    ; first\n    (act ActAtom a)\n    ; at the end\n  ))\n; bye\n");
    EXPECT_EQ(r.program.classes[0].comments, Comments{"; about the class"});
    EXPECT_EQ(r.program.classes[0].clauseComments[static_cast<int>(ClassClause::Duration)],
              Comments{"; the duration"});
    const Node &body = planBody(r);
    EXPECT_EQ(body.children[0].comments.leading(), Comments{"; first"});
    EXPECT_EQ(body.comments.trailing(), Comments{"; at the end"});
    EXPECT_EQ(r.program.trailing, Comments{"; bye"});
}

TEST(Parser, errorsAreReportedAndParsingGoesOn) {
    ParseResult r = parse("(relation r)\n(bogus 1)\n(event e \"x\" \"y\")\n"
                          "(plan p (params) (seq (act ActAtom a) (frobnicate) (act ActAtom b)))");
    ASSERT_EQ(r.diagnostics.size(), 4u) << describe(r.diagnostics);
    EXPECT_EQ(r.diagnostics[0].pos.line, 1);
    EXPECT_EQ(r.diagnostics[1].pos.line, 2);
    EXPECT_NE(r.diagnostics[1].message.find("unknown form 'bogus'"), std::string::npos);
    EXPECT_EQ(r.diagnostics[2].pos.line, 3);
    EXPECT_NE(r.diagnostics[3].message.find("unknown instruction 'frobnicate'"), std::string::npos);
    ASSERT_TRUE(r.program.plan);
    EXPECT_EQ(planBody(r).children.size(), 2u); // a and b survive
}

TEST(Parser, unclosedListNamesTheLineOfItsParenthesis) {
    ParseResult r = parse("(plan p (params)\n  (seq (act ActAtom a)\n");
    ASSERT_EQ(r.diagnostics.size(), 1u) << describe(r.diagnostics);
    EXPECT_NE(r.diagnostics[0].message.find("to close '(' at line 2"), std::string::npos);
    EXPECT_EQ(r.diagnostics[0].pos.line, 3);
}

TEST(Parser, strayClosingParenthesis) {
    ParseResult r = parse("(plan p (params) (seq nothing)))\n");
    ASSERT_EQ(r.diagnostics.size(), 1u);
    EXPECT_EQ(r.diagnostics[0].message, "unbalanced parentheses: unexpected ')'");
    EXPECT_EQ(r.diagnostics[0].pos.column, 32);
}

TEST(Parser, nestingAtTheLimitIsReadAndPastItRefused) {
    auto nested = [](int depth) {
        std::string text = "(plan p (params) ";
        int lists = 2; // plan, and the seq below
        text += "(seq ";
        std::string close = "))";
        while (lists + 2 <= depth) {
            text += "(par none (seq ";
            close += "))";
            lists += 2;
        }
        return text + "nothing" + close;
    };
    // Programs read files on a large stack (util/large_stack.h); so does this test.
    yalta::runWithLargeStack([&] {
        ParseResult atLimit = parse(nested(kMaxNesting));
        EXPECT_TRUE(atLimit.diagnostics.empty()) << describe(atLimit.diagnostics);
        EXPECT_FALSE(atLimit.refused);
        ParseResult past = parse(nested(kMaxNesting + 2));
        EXPECT_EQ(past.diagnostics.size(), 1u) << describe(past.diagnostics);
        EXPECT_NE(past.diagnostics.front().message.find("nesting deeper than 10000"),
                  std::string::npos);
        EXPECT_TRUE(past.refused);
        return 0;
    });
}

// A list long enough to be counted ahead (GatheredNodes::kLongList) reads as a short one
// does, with its children's vector sized once, exactly, even when comments and strings
// around its items hold parentheses.
TEST(Parser, aLongListReadsWholeIntoChildrenSizedExactly) {
    const int count = 3 * static_cast<int>(GatheredNodes::kLongList) + 7;
    std::string text = "(class step (kind atomic) (params who))\n";
    std::string seq = "(plan p (params) (seq\n";
    for (int i = 0; i < count; ++i) {
        const std::string name = "a" + std::to_string(i);
        text += "(action " + name + " step (who \"(" + name + "\"))\n";
        seq += "  (act ActAtom " + name + ")" + (i % 100 == 0 ? " ; (a comment (\n" : "\n");
    }
    ParseResult r = parseOk(text + seq + "))\n");
    const Node &body = planBody(r);
    ASSERT_EQ(body.children.size(), static_cast<std::size_t>(count));
    EXPECT_EQ(body.children.capacity(), body.children.size());
    for (int i = 0; i < count; ++i)
        ASSERT_EQ(body.children[static_cast<std::size_t>(i)].name.text, "a" + std::to_string(i));
    EXPECT_EQ(body.children[1].comments.leading().size(), 1u); // the comment after a0
}
