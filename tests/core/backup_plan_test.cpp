// Backup plans (control.md §2, language.md §4): a rule's `(backup ACTION)` runs the
// composite instance ACTION as a plan of its own beside the main one; its answers, robot
// events and operator inputs reach it and not the main plan.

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

// Once the arm holds the connector, a plan-wide rule sends it back home by a backup plan
// that first waits for the operator's event `clear` (tests/data/backup_home.yalta).
std::string backupPlan() {
    return readText(sourceDir() / "tests" / "data" / "backup_home.yalta");
}

const char *kWorld = R"({"classes": {"arm": {}, "thing": {}},
  "objects": {"bras1": {"class": "arm", "effector": true, "position": [0, 0, 0],
                        "speed": 0.5, "reach": 2.0},
              "male": {"class": "thing", "position": [0.5, 0, 0]}},
  "facts": [["free", "bras1"]]})";

struct Traced {
    control::RunResult result;
    std::vector<json> lines;
    std::string text;
};

Traced runWith(const std::string &script) {
    lang::Analysis analysis = lang::analyze(backupPlan());
    EXPECT_FALSE(lang::hasErrors(analysis.diagnostics)) << describe(analysis.diagnostics);
    Result<kb::WorldFile> world = kb::readWorldFile(kWorld);
    EXPECT_TRUE(world) << (world ? "" : world.error());
    Result<script::EnvironmentScript> parsed = script::parseEnvironmentScript(script);
    EXPECT_TRUE(parsed) << (parsed ? "" : parsed.error());
    script::ScriptedEnvironment environment(parsed ? parsed.value() : script::EnvironmentScript{});
    std::ostringstream out;
    control::TraceWriter trace(out);
    Traced run;
    run.result = control::runEmbedded(std::make_shared<lang::Program>(analysis.program),
                                      std::move(world).value(),
                                      script.empty() ? nullptr : &environment, {}, trace);
    run.text = out.str();
    std::istringstream lines(run.text);
    for (std::string line; std::getline(lines, line);)
        run.lines.push_back(json::parse(line));
    return run;
}

} // namespace

TEST(BackupPlan, aRulesBackupEffectRunsTheCompositeBesideTheMainPlanToItsEnd) {
    Traced run = runWith("at 3 send Revent(clear)\n");
    EXPECT_EQ(run.result.outcome, control::Outcome::Completed) << run.text;
    // The launch is announced as an alarm naming the rule.
    bool announced = false;
    for (const json &line : run.lines)
        if (line["kind"] == "alarm" && line["cause"] == "backup") {
            announced = true;
            EXPECT_EQ(line["action"], "home");
            EXPECT_NE(line["reason"].get<std::string>().find("rule secours"), std::string::npos);
        }
    EXPECT_TRUE(announced) << run.text;
    // The backup plan's reactions say whose they are; the event went to it, and it moved
    // the arm home with its own instance path.
    bool eventToBackup = false, backupStarted = false;
    for (const json &line : run.lines) {
        if (line["kind"] != "reaction")
            continue;
        const bool backup = line.contains("plan");
        if (backup) {
            EXPECT_EQ(line["plan"], "home");
        }
        for (const json &in : line["in"])
            if (in[0] == "Revent" && in[1] == "clear")
                eventToBackup = backup;
        for (const json &out : line["out"])
            if (out[0] == "Qact" && out[1] == "home.retour" && out[2] == "start")
                backupStarted = backup;
        EXPECT_TRUE(line["ignored"].empty()) << line.dump();
    }
    EXPECT_TRUE(eventToBackup) << run.text;
    EXPECT_TRUE(backupStarted) << run.text;
    // The run ended only once the backup had: the arm is home again.
    const json &last = run.lines.back();
    EXPECT_EQ(last["outcome"], "completed");
    bool home = false;
    for (const json &line : run.lines)
        if (line["kind"] == "kb" && line["subject"] == "bras1.position")
            home = line["after"] == json::array({0, 0, 0});
    EXPECT_TRUE(home) << run.text;
}

TEST(BackupPlan, aBackupWaitingForTheOperatorStallsTheRunAndSaysWhatItWaitsFor) {
    Traced run = runWith("");
    EXPECT_EQ(run.result.outcome, control::Outcome::Stalled) << run.text;
    const json &last = run.lines.back();
    ASSERT_EQ(last["waiting"].size(), 1u) << last.dump();
    EXPECT_EQ(last["waiting"][0]["what"], "event");
    EXPECT_EQ(last["waiting"][0]["name"], "clear");
    // The backup's node ids are prefixed with its name.
    EXPECT_EQ(last["waiting"][0]["node"].get<std::string>().rfind("home/", 0), 0u) << last.dump();
}

TEST(BackupPlan, theControllerNamesItsBackupsAndReportsTheirStatusesPrefixed) {
    lang::Analysis analysis = lang::analyze(backupPlan());
    ASSERT_FALSE(lang::hasErrors(analysis.diagnostics));
    Result<kb::WorldFile> file = kb::readWorldFile(kWorld);
    ASSERT_TRUE(file);
    kb::WorldFile world = std::move(file).value();
    world::World robot(world.kb);
    std::ostringstream out;
    control::TraceWriter trace(out);
    control::Controller controller(std::make_shared<lang::Program>(analysis.program), world.kb,
                                   robot, nullptr, trace, {});
    struct Statuses : exec::InterpreterObserver {
        std::vector<std::string> ids;
        void statusChanged(const std::string &id, exec::NodeStatus) override { ids.push_back(id); }
    } statuses;
    Subscription watching = controller.observeInterpreters(statuses);
    for (int i = 0; i < 1000 && controller.advance() != control::Controller::Advance::Idle; ++i) {
    }
    EXPECT_TRUE(controller.interpreter().completed());
    EXPECT_FALSE(controller.completed()); // the backup waits for `clear`
    EXPECT_EQ(controller.backups(), std::vector<std::string>{"home"});
    EXPECT_NE(std::find(statuses.ids.begin(), statuses.ids.end(), "home/0.0"), statuses.ids.end());
    exec::Signal clear;
    clear.kind = exec::SignalKind::Revent;
    clear.subject = "clear";
    controller.queueOperatorInput(clear);
    for (int i = 0; i < 1000 && controller.advance() != control::Controller::Advance::Idle; ++i) {
    }
    EXPECT_TRUE(controller.completed()) << out.str();
}
