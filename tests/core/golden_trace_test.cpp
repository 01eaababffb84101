// Golden traces (tests/golden/traces/<case>/plan.yalta, script.env, expected.jsonl): the
// JSONL trace of `yalta run --no-world --script` must be exactly the expected one, and
// the same on every run.

#include "control/scripted_run.h"
#include "lang/analysis.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>

using namespace yalta;
using namespace yalta::test;

namespace {

std::string traceOf(const std::filesystem::path &folder) {
    lang::Analysis analysis = lang::analyze(readText(folder / "plan.yalta"));
    EXPECT_FALSE(lang::hasErrors(analysis.diagnostics)) << describe(analysis.diagnostics);
    Result<script::EnvironmentScript> script =
        script::parseEnvironmentScript(readText(folder / "script.env"));
    EXPECT_TRUE(script) << (script ? "" : script.error());
    script::ScriptedEnvironment environment(script ? script.value() : script::EnvironmentScript{});
    std::ostringstream out;
    control::TraceWriter trace(out);
    control::runScripted(std::make_shared<lang::Program>(analysis.program), environment, {}, trace);
    return out.str();
}

class GoldenTrace : public testing::TestWithParam<std::filesystem::path> {};

std::string caseName(const testing::TestParamInfo<std::filesystem::path> &info) {
    return testNameOf(info.param);
}

} // namespace

TEST_P(GoldenTrace, traceIsTheExpectedOne) {
    EXPECT_EQ(traceOf(GetParam()), readText(GetParam() / "expected.jsonl"));
}

TEST_P(GoldenTrace, traceIsDeterministic) {
    EXPECT_EQ(traceOf(GetParam()), traceOf(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Traces, GoldenTrace, testing::ValuesIn(goldenTraceFolders()), caseName);

TEST(GoldenTraceFolder, holdsTheCasesOfTheInterpreterIssue) {
    EXPECT_GE(goldenTraceFolders().size(), 7u);
}

TEST(TraceJson, everyLineIsValidJsonAndStringsAreEscaped) {
    for (const auto &folder : goldenTraceFolders()) {
        std::istringstream lines(readText(folder / "expected.jsonl"));
        for (std::string line; std::getline(lines, line);)
            EXPECT_TRUE(nlohmann::json::accept(line)) << folder << ": " << line;
    }
    exec::Reaction reaction;
    exec::Signal nok = exec::Signal::ract("a", "nok", std::string("say \"no\"\n\\ \x01 é"));
    reaction.outputs.push_back(nok);
    std::ostringstream out;
    control::TraceWriter trace(out);
    trace.reaction(1, 0.25, {nok}, reaction);
    nlohmann::json parsed = nlohmann::json::parse(out.str());
    EXPECT_EQ(parsed["in"][0][3], "say \"no\"\n\\ \x01 é");
    EXPECT_EQ(parsed["time"], 0.25);
}
