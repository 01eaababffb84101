// Faults the generated plans found that no other test names (see issue 13): each is its
// seed's case cut down by hand, checked by the same oracles as the seeds.

#include "oracles.h"

#include <gtest/gtest.h>

using namespace yalta;

namespace {

gen::CaseReport check(const char *plan,
                      const char *script,
                      std::map<std::string, char> kinds,
                      gen::CaseKind kind = gen::CaseKind::Scripted) {
    gen::GeneratedCase c;
    c.kind = kind;
    c.plan = plan;
    c.script = script;
    c.kinds = std::move(kinds);
    gen::CaseOptions options;
    options.mutations = 0;
    return gen::checkCase(c, options);
}

} // namespace

// Seed 220: the group {a, w, b} is fixed when the par starts (semantics.md §4); after a
// has left, b (armed) must still start with w, also in a run resumed from a checkpoint
// written then (§8).
TEST(GeneratedFaults, aWithGroupJoinedThroughAMemberThatLeftSurvivesACheckpoint) {
    gen::CaseReport r = check(R"((class step (kind atomic))
(class watch (kind continuous))
(action a step)
(action w watch)
(action b step)
(sync G (with a w) (with b a))
(plan p (params) (seq (par G (seq (act ActAtom a)) (seq (act ActCont w)) (seq (act ActAtom b)))))
)",
                              R"(on Qact(a, pre) send Ract(a, nok) times 1
on Qalarm(a, pre) after 1 send Ract(a, terminate)
on Qact(w, pre) send Ract(w, nok) times 1
on Qalarm(w, pre) after 2 send Ract(w, redo)
on Qact(*, pre) send Ract($1, ok)
on Qact(*, start) after 1 send Ract($1, end)
)",
                              {{"a", 'a'}, {"w", 'c'}, {"b", 'a'}});
    EXPECT_EQ(r.outcome, "completed");
    EXPECT_TRUE(r.faults.empty()) << gen::reproducer(r);
}

// Seed 15: after an exact resume, the inner loop's body not run in the outer loop's
// second iteration is `skipped`, as in the uninterrupted run (semantics.md §7, §8): the
// resumed run's checkpoint one step on is the whole run's.
TEST(GeneratedFaults, aNestedLoopsBodyStatusIsTheSameAfterAResume) {
    gen::CaseReport r = check(R"((condition c (= 1 1))
(condition d (= 1 1))
(class step (kind atomic))
(action a step)
(action b step)
(plan p (params) (seq (tq (condition c) (seq (act ActAtom a) (tq (condition d) (seq (act ActAtom b)))))))
)",
                              R"(on Qcond(c) send Rcond(c, ok) times 2
on Qcond(c) send Rcond(c, nok)
on Qcond(d) send Rcond(d, ok) times 1
on Qcond(d) send Rcond(d, nok)
on Qact(*, pre) send Ract($1, ok)
on Qact(*, start) after 1 send Ract($1, end)
)",
                              {{"a", 'a'}, {"b", 'a'}});
    EXPECT_EQ(r.outcome, "completed");
    EXPECT_TRUE(r.faults.empty()) << gen::reproducer(r);
}

// Seeds 1032, 1342 (and eight more of 20,000): an operator's stop from the script, in the
// embedded world, halts the motion on the robot (semantics.md §10 "Stop, then redo"):
// redo restarts it, never refused as "already running", and no `late` while trapped.
TEST(GeneratedFaults, aScriptedStopHaltsTheActionOnTheRobotSoRedoRestartsIt) {
    gen::CaseReport r = check(R"((class aller (kind atomic) (params effecteur ou) (duration 0.5 20)
  (primitive move (effector effecteur) (target ou)))
(action x aller (effecteur "bras2") (ou (vec 0.5 0.3 0.05)))
(plan p (params) (seq (act ActAtom x)))
)",
                              R"(at 1 send Ract(x, stop)
on Qalarm(x, interrupt) after 0.5 send Ract(x, redo)
)",
                              {{"x", 'a'}}, gen::CaseKind::World);
    EXPECT_EQ(r.outcome, "completed");
    EXPECT_TRUE(r.faults.empty()) << gen::reproducer(r);
}
