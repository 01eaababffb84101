// Replaying a trace (control::TraceReplay, gui.md §3): every golden trace re-runs through
// a fresh interpreter of its plan to the same outputs, its status changes chain (each
// one's "before" is the last "after" of that node) and reach the interpreter's own end
// statuses; a trace of another plan, a malformed line, a reaction out of order, and
// signals that cannot be read, are refused with their line.

#include "control/json_signal.h"
#include "control/json_text.h"
#include "control/trace_replay.h"
#include "exec/interpreter.h"
#include "lang/analysis.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <map>
#include <nlohmann/json.hpp>

using namespace yalta;
using namespace yalta::test;

namespace {

std::shared_ptr<lang::Program> planOf(const std::filesystem::path &plan) {
    lang::Analysis analysis = lang::analyze(readText(plan));
    EXPECT_FALSE(lang::hasErrors(analysis.diagnostics)) << describe(analysis.diagnostics);
    return std::make_shared<lang::Program>(analysis.program);
}

class GoldenReplay : public testing::TestWithParam<std::filesystem::path> {};

std::string caseName(const testing::TestParamInfo<std::filesystem::path> &info) {
    return testNameOf(info.param);
}

} // namespace

TEST_P(GoldenReplay, reRunsToTheTracesOutputsAndChainsItsStatuses) {
    const std::string trace = readText(GetParam() / "expected.jsonl");
    Result<control::TraceReplay> replay =
        control::TraceReplay::load(planOf(GetParam() / "plan.yalta"), trace);
    ASSERT_TRUE(replay.ok()) << replay.error();
    std::size_t reactionLines = 0;
    for (std::size_t at = trace.find("\"kind\":\"reaction\""); at != std::string::npos;
         at = trace.find("\"kind\":\"reaction\"", at + 1))
        ++reactionLines;
    EXPECT_EQ(replay.value().reactions().size(), reactionLines);
    EXPECT_FALSE(replay.value().outcome().empty());
    std::map<std::string, exec::NodeStatus> now;
    long long step = 0;
    for (const control::ReplayReaction &reaction : replay.value().reactions()) {
        EXPECT_EQ(reaction.step, ++step);
        for (const control::StatusStep &change : reaction.statuses) {
            auto [it, fresh] = now.try_emplace(change.node, exec::NodeStatus::Pending);
            EXPECT_EQ(change.before, it->second) << change.node << " at step " << step;
            it->second = change.after;
            (void)fresh;
        }
    }
    if (replay.value().outcome() == "completed") {
        EXPECT_EQ(now["0"], exec::NodeStatus::Done);
    }
}

INSTANTIATE_TEST_SUITE_P(Traces, GoldenReplay, testing::ValuesIn(goldenTraceFolders()), caseName);

namespace {

std::string refusal(const std::string &trace) {
    const std::filesystem::path report = sourceDir() / "tests/golden/traces/report-4.1/plan.yalta";
    Result<control::TraceReplay> replay = control::TraceReplay::load(planOf(report), trace);
    EXPECT_FALSE(replay.ok());
    return replay.ok() ? std::string() : replay.error();
}

const std::string kFirst =
    R"({"kind":"reaction","step":1,"time":0,"in":[],"out":[["Qval","male.position"],["Qval","femelle.position"]]})";

} // namespace

TEST(TraceReplayRefuses, aLineThatIsNotJson) {
    EXPECT_EQ(refusal(kFirst + "\n{\"kind\":\n"), "line 2: not a JSON object");
}

TEST(TraceReplayRefuses, aLineWithoutKind) {
    EXPECT_EQ(refusal("\n[1, 2]\n"), "line 2: a trace line is an object with a \"kind\"");
}

TEST(TraceReplayRefuses, outputsOfAnotherPlan) {
    const std::string error = refusal(
        R"({"kind":"reaction","step":1,"time":0,"in":[],"out":[["Qval","male.position"]]})");
    EXPECT_EQ(error.rfind("line 1: not a trace of this plan: output 2 is missing in the trace", 0),
              0u)
        << error;
}

TEST(TraceReplayRefuses, aReactionOutOfOrderOrAfterTheEnd) {
    EXPECT_EQ(refusal(kFirst + "\n" + kFirst + "\n"),
              "line 2: reaction 1 where reaction 2 was due");
    EXPECT_EQ(refusal(kFirst + "\n{\"kind\":\"end\",\"outcome\":\"stalled\"}\n" + kFirst),
              "line 3: the trace goes on after its \"end\" line");
}

TEST(TraceReplayRefuses, anUnreadableInputSignal) {
    const std::string error = refusal(
        kFirst
        + "\n{\"kind\":\"reaction\",\"step\":2,\"time\":0,\"in\":[[\"Rzzz\",\"x\"]],\"out\":[]}\n");
    EXPECT_EQ(error, "line 2: \"in\": unknown signal \"Rzzz\"");
}

TEST(TraceReplayRefuses, anEmptyTrace) {
    EXPECT_EQ(refusal(""), "line 0: the trace has no reaction");
}

TEST(JsonSignal, readsBackWhatAppendJsonSignalWrites) {
    exec::Signal qact =
        exec::Signal::qact("a.b", "start",
                           expr::Params{{"who", expr::Value{std::string("bras1")}},
                                        {"to", expr::Value{expr::Vec3{0.5, 0, 0.25}}},
                                        {"n", expr::Value{2.0}},
                                        {"ok", expr::Value{true}},
                                        {"none", expr::Value{}}});
    exec::Signal ralt;
    ralt.kind = exec::SignalKind::Ralt;
    ralt.subject = "3";
    ralt.branch = 2;
    exec::Signal rval;
    rval.kind = exec::SignalKind::Rval;
    rval.subject = "male.position";
    rval.value = expr::Vec3{1, 2, 3};
    for (const exec::Signal &s :
         {qact, exec::Signal::ract("a", "stop", std::string("operator")), ralt, rval}) {
        std::string text;
        control::appendJsonSignal(text, s);
        Result<exec::Signal> back = control::signalFromJson(nlohmann::ordered_json::parse(text));
        ASSERT_TRUE(back.ok()) << back.error();
        EXPECT_EQ(back.value(), s) << text;
    }
    EXPECT_FALSE(control::signalFromJson(nlohmann::ordered_json::parse(R"(["Ralt","1","x"])")));
    EXPECT_FALSE(control::signalFromJson(nlohmann::ordered_json::parse(R"(["Ract","a"])")));
    EXPECT_FALSE(control::signalFromJson(nlohmann::ordered_json::parse(R"(["Ract","a","ok",3])")));
}
