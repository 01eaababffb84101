// The execution controller against the simulated world (control.md §4-§6): the report's
// §4.1 plan end to end against the embedded world, a safety rule, a blocked arm, an
// interrupted action, a failed grasp recovered by redo, and the semi and manual modes.

#include "control/controller.h"
#include "control/embedded_run.h"
#include "lang/analysis.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>

using namespace yalta;
using namespace yalta::test;
using nlohmann::json;

namespace {

std::shared_ptr<lang::Program> checked(const std::string &text) {
    lang::Analysis analysis = lang::analyze(text);
    EXPECT_FALSE(lang::hasErrors(analysis.diagnostics)) << describe(analysis.diagnostics);
    return std::make_shared<lang::Program>(analysis.program);
}

kb::WorldFile worldOf(const std::string &text) {
    Result<kb::WorldFile> world = kb::readWorldFile(text);
    EXPECT_TRUE(world) << (world ? "" : world.error());
    return world ? std::move(world).value() : kb::WorldFile{};
}

struct RunLog {
    control::RunResult result;
    std::vector<json> lines;

    std::vector<json> of(const std::string &kind) const {
        std::vector<json> out;
        for (const json &line : lines)
            if (line["kind"] == kind)
                out.push_back(line);
        return out;
    }
};

RunLog runIn(const std::string &plan, const std::string &world, const std::string &script = "") {
    std::ostringstream out;
    control::TraceWriter trace(out);
    Result<script::EnvironmentScript> parsed = script::parseEnvironmentScript(script);
    EXPECT_TRUE(parsed) << (parsed ? "" : parsed.error());
    script::ScriptedEnvironment environment(parsed ? parsed.value() : script::EnvironmentScript{});
    RunLog run;
    run.result = control::runEmbedded(checked(plan), worldOf(world),
                                      script.empty() ? nullptr : &environment, {}, trace);
    std::istringstream lines(out.str());
    for (std::string line; std::getline(lines, line);)
        run.lines.push_back(json::parse(line));
    return run;
}

// One arm, one connector: go to it, take it.
const char *kFetch = R"((relation free 1)
(relation holds 2)
(class aller (kind atomic) (params effecteur ou) (duration 0.5 4)
  (primitive move (effector effecteur) (target ou))
  (rule securite
    (when (and (< (attr effecteur "min_clearance") 0.05) (> (dist effecteur ou) 0.05)))
    (then (alarm "aller: distance de securite non respectee") (stop))))
(class prendre (kind atomic) (params effecteur quoi) (duration 0 5)
  (primitive grasp (effector effecteur) (object quoi))
  (pre (free effecteur)) (effects (add (holds effecteur quoi)) (del (free effecteur))))
(action go aller (effecteur "bras1") (ou (vec 0.5 0 0)))
(action take prendre (effecteur "bras1") (quoi "male"))
(plan fetch (params) (seq (act ActAtom go) (act ActAtom take)))
)";

std::string armWorld(const std::string &extraObjects = "", const std::string &faults = "") {
    return R"({"classes": {"arm": {}, "thing": {}},
  "objects": {"bras1": {"class": "arm", "effector": true, "position": [0, 0, 0],
                        "speed": 0.5, "reach": 2.0},
              "male": {"class": "thing", "position": [0.5, 0, 0]})"
           + extraObjects + "},\n  \"facts\": [[\"free\", \"bras1\"]]" + faults + "}";
}

} // namespace

TEST(Controller, theReportsConnectorAssemblyCompletesAgainstTheEmbeddedWorld) {
    RunLog run =
        runIn(readText(sourceDir() / "plans" / "connecteurs.yalta"), control::defaultWorldText());
    EXPECT_EQ(run.result.outcome, control::Outcome::Completed);
    // Both arms hold their connectors before the assembly starts, and it mates them.
    std::vector<std::string> facts;
    bool assemblyAsked = false;
    for (const json &line : run.lines) {
        if (line["kind"] == "kb" && line["change"] == "add")
            facts.push_back(line["subject"]);
        if (line["kind"] == "reaction")
            for (const json &out : line["out"])
                if (out[0] == "Qact" && out[1] == "assemblage" && out[2] == "pre"
                    && !assemblyAsked) {
                    assemblyAsked = true;
                    EXPECT_NE(std::find(facts.begin(), facts.end(), R"((holds "bras1" "male"))"),
                              facts.end());
                    EXPECT_NE(std::find(facts.begin(), facts.end(), R"((holds "bras2" "femelle"))"),
                              facts.end());
                }
    }
    EXPECT_TRUE(assemblyAsked);
    ASSERT_FALSE(facts.empty());
    EXPECT_EQ(facts.back(), R"((assembled "male" "femelle"))");
    EXPECT_TRUE(run.of("alarm").empty()) << run.of("alarm").front().dump();
    // The robot moved and ended each primitive.
    EXPECT_EQ(run.of("robot").front()["event"], "start");
    EXPECT_EQ(run.lines.back()["outcome"], "completed");
}

TEST(Controller, aMoveTakesDistanceOverSpeedAndAGraspAttaches) {
    RunLog run = runIn(kFetch, armWorld());
    EXPECT_EQ(run.result.outcome, control::Outcome::Completed);
    // 0.5 m at 0.5 m/s: the move ends at the tick that reaches 1 s.
    json moved;
    for (const json &r : run.of("robot"))
        if (r["action"] == "go" && r["event"] == "end")
            moved = r;
    ASSERT_FALSE(moved.is_null());
    EXPECT_NEAR(moved["time"].get<double>(), 1.0, 0.05 + 1e-9);
    bool holds = false;
    for (const json &k : run.of("kb"))
        holds = holds || k["subject"] == R"((holds "bras1" "male"))";
    EXPECT_TRUE(holds);
}

TEST(Controller, aSafetyRuleStopsTheArmAndTheRunStallsWithTheAlarm) {
    // An obstacle on the arm's way: the clearance rule of aller fires and stops it.
    RunLog run =
        runIn(kFetch, armWorld(R"(, "obstacle": {"class": "thing", "position": [0.25, 0.02, 0]})"));
    EXPECT_EQ(run.result.outcome, control::Outcome::Stalled);
    ASSERT_FALSE(run.of("rule").empty());
    EXPECT_EQ(run.of("rule").front()["rule"], "securite");
    EXPECT_EQ(run.of("rule").front()["action"], "go");
    bool alarmed = false;
    for (const json &a : run.of("alarm"))
        alarmed = alarmed || a["reason"] == "aller: distance de securite non respectee";
    EXPECT_TRUE(alarmed);
    const json &end = run.lines.back();
    ASSERT_EQ(end["waiting"].size(), 1u);
    EXPECT_EQ(end["waiting"][0]["name"], "go");
    EXPECT_EQ(end["waiting"][0]["state"], "trap");
}

TEST(Controller, aBlockedArmRaisesLateAndTheMoveStillEnds) {
    RunLog run = runIn(kFetch, armWorld("", R"(, "faults": [{"at": 0.2, "effector": "bras1",
        "kind": "blocked", "for": 5}])"));
    EXPECT_EQ(run.result.outcome, control::Outcome::Completed);
    std::vector<json> late;
    for (const json &a : run.of("alarm"))
        if (a["cause"] == "late")
            late.push_back(a);
    ASSERT_EQ(late.size(), 1u);
    EXPECT_EQ(late[0]["action"], "go");
    EXPECT_GT(late[0]["time"].get<double>(), 4.0);
}

TEST(Controller, semiModeWaitsForTheConfirmationAndManualForTheOperatorsEnd) {
    std::string plan = R"((class step (kind atomic) (params mode) (duration 0 2))
(action a step (mode "semi"))
(action b step (mode "manual"))
(plan modes (params) (seq (act ActAtom a) (act ActAtom b)))
)";
    std::string world = R"({"objects": {}})";
    RunLog unconfirmed = runIn(plan, world);
    EXPECT_EQ(unconfirmed.result.outcome, control::Outcome::Stalled);
    EXPECT_EQ(unconfirmed.lines.back()["waiting"][0]["name"], "a");
    EXPECT_EQ(unconfirmed.lines.back()["waiting"][0]["state"], "exec");
    RunLog confirmed =
        runIn(plan, world, "on Qconfirm(a) after 1 send Rconfirm(a)\nat 5 send Ract(b, end)\n");
    EXPECT_EQ(confirmed.result.outcome, control::Outcome::Completed);
    bool operatorEnd = false;
    for (const json &line : confirmed.lines)
        if (line["kind"] == "reaction")
            for (const json &in : line["in"])
                operatorEnd = operatorEnd || (in[1] == "b" && in[2] == "end" && line["time"] == 5);
    EXPECT_TRUE(operatorEnd);
}

// Driving the controller as the monitor does: interrupt all, then resume; a failed
// grasp, the world fixed, then redo.
class ControllerDriven : public testing::Test {
protected:
    void SetUp() override { load(armWorld()); }
    void load(const std::string &worldText) {
        m_file = worldOf(worldText);
        m_world = std::make_unique<world::World>(m_file.kb, m_file.faults);
        m_controller = std::make_unique<control::Controller>(
            checked(kFetch), m_file.kb, *m_world, nullptr, m_trace, control::Controller::Options{});
    }
    // Advances until pred holds or nothing can happen; false if it never held.
    template<class Pred>
    bool runUntil(Pred pred) {
        for (int i = 0; i < 10000; ++i) {
            if (pred())
                return true;
            if (m_controller->advance() == control::Controller::Advance::Idle)
                return pred();
        }
        return false;
    }
    exec::NodeStatus statusOf(const std::string &id) const {
        return m_controller->interpreter().status(id);
    }

    std::ostringstream m_out;
    control::TraceWriter m_trace{m_out};
    kb::WorldFile m_file;
    std::unique_ptr<world::World> m_world;
    std::unique_ptr<control::Controller> m_controller;
};

TEST_F(ControllerDriven, anInterruptedActionResumesWithBackFromWhereItStopped) {
    ASSERT_TRUE(runUntil([&] { return m_controller->time() >= 0.5; }));
    m_controller->interruptAll();
    ASSERT_TRUE(runUntil([&] { return statusOf("0.0") == exec::NodeStatus::Trapped; }));
    expr::Value stoppedAt = *m_file.kb.read("bras1.position");
    // Paused: time does not move while interrupted.
    double pausedAt = m_controller->time();
    EXPECT_EQ(m_controller->advance(), control::Controller::Advance::Idle);
    EXPECT_EQ(m_controller->time(), pausedAt);
    m_controller->resumeAll();
    ASSERT_TRUE(runUntil([&] { return m_controller->interpreter().completed(); }));
    EXPECT_NE(*m_file.kb.read("bras1.position"), stoppedAt);
    EXPECT_EQ(*m_file.kb.read("bras1.position"), expr::Value(expr::Vec3{0.5, 0, 0}));
}

TEST_F(ControllerDriven, aFailedGraspTrapsAndRedoAfterFixingTheWorldRecoversIt) {
    ASSERT_TRUE(m_file.kb.setValue("male.position", expr::Vec3{0.7, 0, 0}));
    ASSERT_TRUE(runUntil([&] { return statusOf("0.1") == exec::NodeStatus::Trapped; }));
    EXPECT_NE(m_out.str().find(R"("action":"take","event":"fail")"), std::string::npos)
        << m_out.str();
    // The operator puts the connector within reach of the gripper, then asks to redo.
    ASSERT_TRUE(m_file.kb.setValue("male.position", expr::Vec3{0.5, 0, 0}));
    m_controller->queueOperatorInput(exec::Signal::ract("take", "redo"));
    ASSERT_TRUE(runUntil([&] { return m_controller->interpreter().completed(); }));
    EXPECT_TRUE(m_file.kb.hasFact({"holds", {std::string("bras1"), std::string("male")}}));
    EXPECT_NE(m_out.str().find(R"("kind":"operator","time")"), std::string::npos);
}

// semantics.md §10 "Stop, then redo": ActAtom 6 traps a running action on the operator's
// stop; ActAtom 8 (redo) restarts it from nil, and the robot, which halted the motion,
// takes the new start instead of refusing it as "already running".
TEST_F(ControllerDriven, ActAtom8_redoAfterAStopRestartsTheHaltedActionFromNil) {
    ASSERT_TRUE(runUntil([&] { return m_controller->time() >= 0.5; }));
    m_controller->queueOperatorInput(exec::Signal::ract("go", "stop"));
    ASSERT_TRUE(runUntil([&] { return statusOf("0.0") == exec::NodeStatus::Trapped; }));
    m_controller->queueOperatorInput(exec::Signal::ract("go", "redo"));
    ASSERT_TRUE(runUntil([&] { return m_controller->interpreter().completed(); }));
    EXPECT_EQ(m_out.str().find("already running"), std::string::npos) << m_out.str();
    // The redo asked the preconditions again, and the arm reached its target.
    std::size_t pres = 0;
    for (std::size_t at = m_out.str().find(R"(["Qact","go","pre")"); at != std::string::npos;
         at = m_out.str().find(R"(["Qact","go","pre")", at + 1))
        ++pres;
    EXPECT_EQ(pres, 2u);
    EXPECT_NE(m_out.str().find(R"("action":"go","event":"cancel","detail":"restarted")"),
              std::string::npos)
        << m_out.str();
    EXPECT_EQ(*m_file.kb.read("bras1.position"), expr::Value(expr::Vec3{0.5, 0, 0}));
}

// control.md §5: lateness counts only while the action runs (from start to end or stop,
// again from back): an action trapped by a stop raises no `late` while it waits.
TEST_F(ControllerDriven, aStoppedActionRaisesNoLateAlarmWhileItIsTrapped) {
    ASSERT_TRUE(runUntil([&] { return m_controller->time() >= 0.5; }));
    m_controller->queueOperatorInput(exec::Signal::ract("go", "stop"));
    ASSERT_TRUE(runUntil([&] { return statusOf("0.0") == exec::NodeStatus::Trapped; }));
    // Nothing waits but the operator: the controller has no moment to move on to.
    EXPECT_EQ(m_controller->advance(), control::Controller::Advance::Idle);
    EXPECT_EQ(m_out.str().find(R"("cause":"late")"), std::string::npos) << m_out.str();
    // Back resumes it; it had run 0.5 s of its 4 s maximum and ends on arrival, on time.
    m_controller->queueOperatorInput(exec::Signal::ract("go", "back"));
    ASSERT_TRUE(runUntil([&] { return m_controller->interpreter().completed(); }));
    EXPECT_EQ(m_out.str().find(R"("cause":"late")"), std::string::npos) << m_out.str();
}

// cli.md §3: the end line's time is the last reaction's, though the clock went on to the
// `late` deadline of a manual action nobody ends.
TEST(Controller, theEndLinesTimeIsTheLastReactionsNotTheLastDeadlines) {
    RunLog run = runIn("(class step (kind atomic) (mode manual) (duration 0 1))\n"
                       "(action a step)\n(plan p (params) (seq (act ActAtom a)))\n",
                       R"({"objects": {}})");
    EXPECT_EQ(run.result.outcome, control::Outcome::Stalled);
    ASSERT_EQ(run.of("alarm").size(), 1u);
    EXPECT_EQ(run.of("alarm")[0]["cause"], "late");
    EXPECT_GT(run.of("alarm")[0]["time"].get<double>(), 1.0);
    EXPECT_EQ(run.lines.back()["time"], 0);
    EXPECT_EQ(run.lines.back()["step"], 2);
}

// issue 18: while the run waits for a scheduled input, the monitor moves the controller's
// clock along with the one it shows; an operator's input queued then reacts at the time
// shown, not at the last reaction's.
TEST(Controller, anOperatorInputQueuedAfterTheClockAdvancedReactsAtThatTime) {
    const std::string plan = "(event go_on \"the operator lets the plan go on\")\n"
                             "(event bell \"the cell's bell\")\n"
                             "(plan p (params) (seq (react go_on) (react bell)))\n";
    kb::WorldFile file = worldOf(R"({"objects": {}})");
    world::World world(file.kb, file.faults);
    Result<script::EnvironmentScript> parsed =
        script::parseEnvironmentScript("at 20 send Revent(bell)\n");
    ASSERT_TRUE(parsed) << parsed.error();
    script::ScriptedEnvironment script(parsed.value());
    std::ostringstream out;
    control::TraceWriter trace(out);
    control::Controller controller(checked(plan), file.kb, world, &script, trace,
                                   control::Controller::Options{});
    ASSERT_EQ(controller.advance(), control::Controller::Advance::Reacted);
    EXPECT_EQ(controller.time(), 0.0);
    // Nothing due before the bell at 20.
    ASSERT_EQ(controller.nextTime(), std::optional<double>(20.0));

    // Not backwards, not past the next scheduled input.
    EXPECT_EQ(controller.advanceClockTo(-1.0), 0.0);
    EXPECT_EQ(controller.advanceClockTo(25.0), 0.0);
    EXPECT_EQ(controller.advanceClockTo(7.5), 7.5);
    EXPECT_EQ(controller.advanceClockTo(12.0), 12.0);
    EXPECT_EQ(controller.time(), 12.0);
    EXPECT_EQ(file.kb.time(), 12.0);
    EXPECT_EQ(controller.lastReactionTime(), 0.0);

    controller.queueOperatorInput([] {
        exec::Signal go;
        go.kind = exec::SignalKind::Revent;
        go.subject = "go_on";
        return go;
    }());
    EXPECT_EQ(controller.nextTime(), std::optional<double>(12.0));
    // Something is due now: the clock does not move on without its reaction.
    EXPECT_EQ(controller.advanceClockTo(13.0), 12.0);
    ASSERT_EQ(controller.advance(), control::Controller::Advance::Reacted);
    EXPECT_EQ(controller.lastReactionTime(), 12.0);
    // Then the wait for the bell goes on.
    EXPECT_EQ(controller.advanceClockTo(13.0), 13.0);

    std::vector<json> lines;
    std::istringstream text(out.str());
    for (std::string line; std::getline(text, line);)
        lines.push_back(json::parse(line));
    bool reactedAt12 = false, loggedAt12 = false;
    for (const json &line : lines) {
        if (line["kind"] == "operator")
            loggedAt12 = loggedAt12 || line["time"] == 12;
        if (line["kind"] == "reaction")
            for (const json &in : line["in"])
                if (in[0] == "Revent" && in[1] == "go_on") {
                    EXPECT_EQ(line["time"], 12) << line.dump();
                    reactedAt12 = true;
                }
    }
    EXPECT_TRUE(reactedAt12) << out.str();
    EXPECT_TRUE(loggedAt12) << out.str();

    // The bell still comes at 20, and the plan completes then.
    for (int i = 0; i < 100 && !controller.completed(); ++i)
        controller.advance();
    EXPECT_TRUE(controller.completed());
    EXPECT_EQ(controller.lastReactionTime(), 20.0);
}
