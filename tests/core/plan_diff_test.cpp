// The online modification an editor's edited copy of the running plan amounts to
// (semantics.md §9): the smallest subtree holding every difference, replaced whole.

#include "exec/plan_diff.h"
#include "lang/analysis.h"
#include "lang/printer.h"
#include "test_support.h"

#include <gtest/gtest.h>

using namespace yalta;
using namespace yalta::test;

namespace {

const char *const kDeclarations = "(class step (kind atomic))\n"
                                  "(action a step) (action b step) (action c step)\n"
                                  "(action d step) (action e step)\n";

lang::Program programOf(const std::string &term) {
    lang::Analysis analysis =
        lang::analyze(std::string(kDeclarations) + "(plan p (params) " + term + ")");
    EXPECT_FALSE(lang::hasErrors(analysis.diagnostics)) << describe(analysis.diagnostics);
    return analysis.program;
}

std::string editOf(const std::string &running, const std::string &edited) {
    Result<std::optional<exec::PlanEdit>> edit =
        exec::planEditBetween(programOf(running), programOf(edited));
    if (!edit)
        return "refused: " + edit.error();
    if (!edit.value())
        return "none";
    return edit.value()->nodeId + " <- " + lang::printNode(edit.value()->replacement);
}

} // namespace

TEST(PlanDiff, theSmallestSubtreeHoldingTheChangeIsReplaced) {
    const std::string running = "(seq (act ActAtom a) (par none (seq (act ActAtom b)) "
                                "(seq (act ActAtom c) (act ActAtom d))))";
    EXPECT_EQ(editOf(running, running), "none");
    // One action changed: that action alone.
    EXPECT_EQ(editOf(running, "(seq (act ActAtom a) (par none (seq (act ActAtom b)) "
                              "(seq (act ActAtom c) (act ActAtom e))))"),
              "0.1.1.1 <- (act ActAtom e)");
    // An action added to a branch: the branch, whose length changed.
    EXPECT_EQ(editOf(running, "(seq (act ActAtom a) (par none (seq (act ActAtom b) (act ActAtom "
                              "e)) (seq (act ActAtom c) (act ActAtom d))))"),
              "0.1.0 <- (seq (act ActAtom b) (act ActAtom e))");
    // Two branches changed: their par.
    EXPECT_EQ(editOf(running, "(seq (act ActAtom a) (par none (seq (act ActAtom e)) "
                              "(seq (act ActAtom c) (act ActAtom b))))"),
              "0.1 <- (par none (seq (act ActAtom e)) (seq (act ActAtom c) (act ActAtom b)))");
}

TEST(PlanDiff, changedDeclarationsAreRefused) {
    Result<std::optional<exec::PlanEdit>> edit =
        exec::planEditBetween(programOf("(seq (act ActAtom a))"),
                              lang::analyze(std::string(kDeclarations)
                                            + "(action f step)\n(plan p (params) (seq (act "
                                              "ActAtom f)))")
                                  .program);
    ASSERT_FALSE(edit);
    EXPECT_NE(edit.error().find("the declarations changed"), std::string::npos) << edit.error();
}
