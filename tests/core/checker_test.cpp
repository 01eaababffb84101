#include "lang/analysis.h"
#include "test_support.h"

#include <gtest/gtest.h>

using namespace yalta::lang;
using namespace yalta::test;

TEST(Checker, everyExamplePlanChecksWithoutAnyDiagnostic) {
    auto files = filesIn(sourceDir() / "plans", ".yalta");
    ASSERT_GE(files.size(), 6u);
    for (const auto &path : files) {
        Analysis a = analyze(readText(path));
        EXPECT_TRUE(a.diagnostics.empty()) << path << "\n" << describe(a.diagnostics);
    }
}

TEST(Checker, keepsGoingAfterAnErrorAndReportsThemAllInFileOrder) {
    Analysis a = analyze("(class step (kind atomic) (params who))\n"
                         "(action a step)\n"
                         "(action b nosuch)\n"
                         "(plan p (params) (seq (act ActAtom a) (act ActComp a) (react ghost)))\n");
    ASSERT_EQ(a.diagnostics.size(), 6u) << describe(a.diagnostics);
    EXPECT_NE(a.diagnostics[0].message.find("lacks parameter 'who'"), std::string::npos);
    EXPECT_NE(a.diagnostics[1].message.find("unused action 'b'"), std::string::npos);
    EXPECT_NE(a.diagnostics[2].message.find("unknown class 'nosuch'"), std::string::npos);
    EXPECT_NE(a.diagnostics[3].message.find("ActComp disagrees with class 'step'"),
              std::string::npos);
    EXPECT_NE(a.diagnostics[4].message.find("used more than once"), std::string::npos);
    EXPECT_NE(a.diagnostics[5].message.find("unknown event 'ghost'"), std::string::npos);
    for (std::size_t i = 1; i < a.diagnostics.size(); ++i)
        EXPECT_FALSE(a.diagnostics[i].pos < a.diagnostics[i - 1].pos);
}

TEST(Checker, aModeParameterMayFallBackOnTheClassMode) {
    Analysis a = analyze("(class go (kind atomic) (params who mode) (mode semi))\n"
                         "(action g go (who \"bras1\"))\n(plan p (params) (seq (act ActAtom g)))");
    EXPECT_TRUE(a.diagnostics.empty()) << describe(a.diagnostics);
    Analysis b = analyze("(class go (kind atomic) (params who mode))\n"
                         "(action g go (who \"bras1\"))\n(plan p (params) (seq (act ActAtom g)))");
    ASSERT_EQ(b.diagnostics.size(), 1u);
    EXPECT_NE(b.diagnostics[0].message.find("lacks parameter 'mode'"), std::string::npos);
}

TEST(Checker, aCheckpointResolvesInstancePaths) {
    Analysis a =
        analyze("(class go (kind atomic))\n"
                "(class fetch (kind composite) (action g go) (body (seq (act ActAtom g))))\n"
                "(action f fetch)\n"
                "(plan p (params) (seq (seq (act ActAtom f.g exec) (act ActComp f final))))\n"
                "(checkpoint (step 4))");
    EXPECT_TRUE(a.diagnostics.empty()) << describe(a.diagnostics);
    Analysis b = analyze("(class go (kind atomic))\n(action g go)\n"
                         "(plan p (params) (seq (act ActAtom g.x)))");
    ASSERT_EQ(b.diagnostics.size(), 2u) << describe(b.diagnostics);
    EXPECT_EQ(b.diagnostics[1].message, "unknown action 'g.x'");
}

TEST(Checker, aBackupTargetCountsAsUsed) {
    Analysis a =
        analyze("(class go (kind atomic))\n"
                "(class rescue (kind composite) (action g go) (body (seq (act ActAtom g))))\n"
                "(action h go)\n(action r rescue)\n"
                "(rule panic (when (> *temperature 80)) (then (backup r)))\n"
                "(plan p (params) (seq (act ActAtom h)))");
    EXPECT_TRUE(a.diagnostics.empty()) << describe(a.diagnostics);
}

TEST(Checker, deadlockCheckOfTenThousandRulesIsLinear) {
    // 10,000 branches chained by before rules: the check must not blow up.
    std::string text = "(class s (kind atomic))\n";
    std::string sync = "(sync G";
    std::string par = "(plan p (params) (seq (par G";
    for (int i = 0; i < 10000; ++i) {
        text += "(action a" + std::to_string(i) + " s)\n";
        par += " (seq (act ActAtom a" + std::to_string(i) + "))";
        if (i > 0)
            sync += " (before a" + std::to_string(i - 1) + " a" + std::to_string(i) + ")";
    }
    Analysis a = analyze(text + sync + ")\n" + par + ")))");
    EXPECT_TRUE(a.diagnostics.empty()) << describe(a.diagnostics).substr(0, 500);
}

// language.md §5: a recursive composite is reported at the `(` of the first use, in file
// order, that closes the cycle, once per cycle.
TEST(Checker, aRecursiveCompositeIsReportedAtTheUseThatClosesTheCycleOnce) {
    Analysis a = analyze("(class A (kind composite) (action ib B) (body (seq (act ActComp ib))))\n"
                         "(class B (kind composite) (action ia A) (action ja A)\n"
                         "  (body (seq (act ActComp ia) (act ActComp ja))))\n"
                         "(action a A)\n(plan p (params) (seq (act ActComp a)))\n");
    ASSERT_EQ(a.diagnostics.size(), 1u) << describe(a.diagnostics);
    EXPECT_EQ(a.diagnostics[0].message, "composite class 'B' uses itself: B -> A -> B");
    EXPECT_EQ(a.diagnostics[0].pos.line, 3);
    EXPECT_EQ(a.diagnostics[0].pos.column, 14); // the ( of (act ActComp ia)
}

TEST(Checker, aFileWithASyntaxErrorGetsOnlySyntaxDiagnostics) {
    // The unterminated string swallows the plan: no "no plan", no unknown or unused names.
    Analysis a = analyze("(class step (kind atomic))\n(action a ghost)\n"
                         "(rule r (when (> *x 1)) (then (alarm \"oops)))\n"
                         "(plan p (params) (seq (act ActAtom a)))\n");
    ASSERT_EQ(a.diagnostics.size(), 1u) << describe(a.diagnostics);
    EXPECT_EQ(a.diagnostics[0].message, "unterminated string");
    EXPECT_EQ(a.diagnostics[0].pos.line, 3);
}
