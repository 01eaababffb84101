#include "lang/parser.h"
#include "lang/sync_graph.h"
#include "test_support.h"

#include <algorithm>
#include <gtest/gtest.h>

using namespace yalta::lang;

namespace {

struct Built {
    ParseResult parsed;
    SyncGraph graph;
};

// The graph of the first instruction of the plan, a par using sync G (if declared).
Built build(const std::string &text) {
    Built b{parse(text), {}};
    EXPECT_TRUE(b.parsed.diagnostics.empty()) << yalta::test::describe(b.parsed.diagnostics);
    const Node &par = b.parsed.program.plan->body.children.at(0);
    b.graph = SyncGraph::build(par, b.parsed.program.findSync(par.name.text));
    return b;
}

bool hasEdge(const SyncGraph &g, const std::string &a, const std::string &b) {
    auto e = std::make_pair(g.find(a), g.find(b));
    return std::find(g.edges().begin(), g.edges().end(), e) != g.edges().end();
}

} // namespace

TEST(SyncGraph, reportExampleSection42) {
    Built b =
        build(yalta::test::readText(yalta::test::sourceDir() / "plans" / "synchronisation.yalta"));
    const SyncGraph &g = b.graph;
    EXPECT_EQ(g.size(), 6u);
    EXPECT_TRUE(hasEdge(g, "act1", "act2"));
    EXPECT_TRUE(hasEdge(g, "act3", "act4"));
    EXPECT_TRUE(hasEdge(g, "act5", "act6"));
    EXPECT_TRUE(hasEdge(g, "act1", "act5"));
    EXPECT_TRUE(hasEdge(g, "act4", "act6"));
    EXPECT_FALSE(hasEdge(g, "act2", "act3"));
    EXPECT_EQ(g.sequenceEdgeCount(), 3u);
    ASSERT_EQ(g.withPairs().size(), 1u);
    EXPECT_EQ(g.group(g.find("act2")), g.group(g.find("act4")));
    EXPECT_NE(g.group(g.find("act1")), g.group(g.find("act4")));
    EXPECT_FALSE(g.findDeadlock());
}

TEST(SyncGraph, sequenceEdgesPassThroughCondAltTqReactAndNestedPars) {
    Built b =
        build("(plan p (params) (seq (par none (seq (act ActAtom a) (react e) "
              "(cond (condition c) (seq (act ActAtom b)) (condition T) (seq (act ActAtom c))) "
              "(tq (condition d) (seq (act ActAtom x) (act ActAtom y))) "
              "(par none (seq (act ActAtom inner))) (act ActAtom z)))))");
    const SyncGraph &g = b.graph;
    EXPECT_EQ(g.find("inner"), -1); // a nested par has its own graph
    EXPECT_TRUE(hasEdge(g, "a", "b"));
    EXPECT_TRUE(hasEdge(g, "a", "c"));
    EXPECT_FALSE(hasEdge(g, "a", "x")); // the cond with T always runs a branch
    EXPECT_TRUE(hasEdge(g, "b", "x"));
    EXPECT_TRUE(hasEdge(g, "c", "x"));
    EXPECT_TRUE(hasEdge(g, "x", "y"));
    EXPECT_FALSE(hasEdge(g, "y", "x")); // no edge back to the loop's start
    EXPECT_TRUE(hasEdge(g, "y", "z"));
    EXPECT_TRUE(hasEdge(g, "b", "z")); // the loop may run zero times
    EXPECT_TRUE(g.vertex(g.find("b")).conditional);
    EXPECT_FALSE(g.vertex(g.find("x")).conditional);
}

TEST(SyncGraph, aCycleThroughBeforeRulesIsADeadlock) {
    Built b = build("(sync G (before b a)) (plan p (params) (seq (par G "
                    "(seq (act ActAtom a) (act ActAtom b)))))");
    auto deadlock = b.graph.findDeadlock();
    ASSERT_TRUE(deadlock);
    EXPECT_EQ(deadlock->description, "deadlock: a -> b -> a");
}

TEST(SyncGraph, aCycleThroughAWithGroupNamesBothPartners) {
    // a -> b (seq), b with c, c -> d (seq), d before a: b and c start together.
    Built b =
        build("(sync G (with b c) (before d a)) (plan p (params) (seq (par G "
              "(seq (act ActAtom a) (act ActAtom b)) (seq (act ActAtom c) (act ActAtom d)))))");
    auto deadlock = b.graph.findDeadlock();
    ASSERT_TRUE(deadlock);
    EXPECT_EQ(deadlock->description, "deadlock: a -> b (with c) -> d -> a");
}

TEST(SyncGraph, anOrderInsideAWithGroupIsADeadlock) {
    Built b = build("(sync G (with a b)) (plan p (params) (seq (par G "
                    "(seq (act ActAtom a) (act ActAtom b)))))");
    auto deadlock = b.graph.findDeadlock();
    ASSERT_TRUE(deadlock);
    EXPECT_NE(deadlock->description.find("must start together"), std::string::npos);
}

TEST(SyncGraph, unresolvedRuleNamesAreListed) {
    Built b =
        build("(sync G (before a ghost)) (plan p (params) (seq (par G (seq (act ActAtom a)))))");
    ASSERT_EQ(b.graph.unresolvedRules().size(), 1u);
    EXPECT_EQ(b.graph.unresolvedRules()[0]->second.text, "ghost");
}

TEST(SyncGraph, aLongChainIsCheckedWithoutRecursion) {
    // 20,000 before rules chaining 20,001 branches, then one closing the cycle.
    std::string sync = "(sync G";
    std::string par = "(plan p (params) (seq (par G";
    const int n = 20000;
    for (int i = 0; i <= n; ++i) {
        par += " (seq (act ActAtom a" + std::to_string(i) + "))";
        if (i < n)
            sync += " (before a" + std::to_string(i) + " a" + std::to_string(i + 1) + ")";
    }
    Built ok = build(sync + ")" + par + ")))");
    EXPECT_FALSE(ok.graph.findDeadlock());
    Built cyclic = build(sync + " (before a" + std::to_string(n) + " a0))" + par + ")))");
    auto deadlock = cyclic.graph.findDeadlock();
    ASSERT_TRUE(deadlock);
    EXPECT_EQ(deadlock->description.rfind("deadlock: a0 -> a1 -> a2", 0), 0u);
}
