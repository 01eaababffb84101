// Generated plans (issue 13): for each CI seed, a random plan and script and every oracle
// of oracles.h (check accepts it, fmt, check on damaged texts, determinism, the trace's
// shape and counts, the protocol, exact resume at every step, inputs never lost silently,
// simulate and run agreeing). A failing seed prints its reproducer; the soak
// (tests/soak/) runs the same on thousands of seeds.

#include "oracles.h"

#include <gtest/gtest.h>

using namespace yalta;

namespace {

#ifndef YALTA_GEN_CI_SEEDS
#define YALTA_GEN_CI_SEEDS 300
#endif

class GeneratedPlan : public testing::TestWithParam<int> {};

std::string seedName(const testing::TestParamInfo<int> &param) {
    return "seed_" + std::to_string(param.param);
}

} // namespace

TEST_P(GeneratedPlan, everyOracleHolds) {
    gen::CaseReport report =
        gen::checkCase(gen::generateCase(static_cast<std::uint64_t>(GetParam())));
    EXPECT_TRUE(report.faults.empty()) << gen::reproducer(report);
}

INSTANTIATE_TEST_SUITE_P(Seeds, GeneratedPlan, testing::Range(1, YALTA_GEN_CI_SEEDS + 1), seedName);

// The generator itself: the same seed gives the same case, and the first 300 seeds reach
// every construct of the language and every kind of answer.
TEST(PlanGenerator, isDeterministicAndCoversTheLanguage) {
    EXPECT_EQ(gen::generateCase(42).plan, gen::generateCase(42).plan);
    EXPECT_EQ(gen::generateCase(42).script, gen::generateCase(42).script);
    std::string all;
    std::string scripts;
    for (int seed = 1; seed <= 300; ++seed) {
        gen::GeneratedCase c = gen::generateCase(static_cast<std::uint64_t>(seed));
        all += c.plan;
        scripts += c.script;
    }
    for (const char *construct : {"(par G",
                                  "(par none",
                                  "(before ",
                                  "(with ",
                                  "(cond ",
                                  "(condition T)",
                                  "(tq ",
                                  "(alt ",
                                  "(react ",
                                  "ActAtom",
                                  "ActCont",
                                  "ActComp",
                                  "(kind composite)",
                                  "(sync G0",
                                  " *v",
                                  "(body (seq",
                                  "(params p",
                                  "(primitive move",
                                  "(primitive grasp",
                                  "(primitive track",
                                  "(interrupt)",
                                  "(mode semi)",
                                  "(rule ",
                                  "(seq (seq"})
        EXPECT_NE(all.find(construct), std::string::npos) << construct;
    for (const char *answer : {", redo)", ", back)", ", terminate)", ", stop", ", nok",
                               "Revent(unused)", "Ralt(", "at ", "times ", ", end, \"why\")"})
        EXPECT_NE(scripts.find(answer), std::string::npos) << answer;
}
