// Checkpoints of runs against the simulated world (cli.md --checkpoint, control.md §6,
// semantics.md §8): the plan with its states and the controller's own state in C.yalta, the
// KB and the world's state in C.world.json; resuming with both continues exactly.

#include "control/embedded_run.h"
#include "lang/analysis.h"
#include "lang/printer.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <sstream>

using namespace yalta;
using namespace yalta::test;

namespace {

struct WorldRun {
    std::string trace;
    std::string checkpoint; // printed; empty when none was written
    std::string world;      // the world file beside it
    control::RunResult result;
};

WorldRun runIn(const std::string &planText,
               const std::string &worldText,
               const std::string &scriptText,
               std::optional<long long> stopAtStep,
               bool wantCheckpoint) {
    lang::Analysis analysis = lang::analyze(planText);
    EXPECT_FALSE(lang::hasErrors(analysis.diagnostics)) << describe(analysis.diagnostics) << "\n"
                                                        << planText;
    Result<kb::WorldFile> world = kb::readWorldFile(worldText);
    EXPECT_TRUE(world) << (world ? "" : world.error()) << "\n" << worldText;
    Result<script::EnvironmentScript> script = script::parseEnvironmentScript(scriptText);
    EXPECT_TRUE(script) << (script ? "" : script.error());
    script::ScriptedEnvironment environment(script ? script.value() : script::EnvironmentScript{});
    std::ostringstream out;
    control::TraceWriter trace(out);
    control::RunLimits limits;
    limits.stopAtStep = stopAtStep;
    WorldRun r;
    r.result = control::runEmbedded(std::make_shared<lang::Program>(analysis.program),
                                    world ? std::move(world).value() : kb::WorldFile{},
                                    scriptText.empty() ? nullptr : &environment, limits, trace,
                                    wantCheckpoint);
    r.trace = out.str();
    if (r.result.checkpoint)
        r.checkpoint = lang::print(*r.result.checkpoint);
    r.world = r.result.worldCheckpoint.value_or("");
    return r;
}

std::string withoutLastLine(const std::string &trace) {
    std::size_t end = trace.rfind('\n', trace.size() >= 2 ? trace.size() - 2 : 0);
    return end == std::string::npos ? "" : trace.substr(0, end + 1);
}

// Stops the run after each step k, resumes it from C.yalta and C.world.json, and compares
// the two halves of the trace with the uninterrupted one, byte for byte.
void resumesExactlyAtEveryStep(const std::string &plan,
                               const std::string &world,
                               const std::string &script = "") {
    WorldRun full = runIn(plan, world, script, std::nullopt, false);
    const long long steps = full.result.step;
    ASSERT_GT(steps, 1);
    for (long long k = 0; k <= steps; ++k) {
        SCOPED_TRACE("stopped at step " + std::to_string(k));
        WorldRun first = runIn(plan, world, script, k, true);
        ASSERT_FALSE(first.checkpoint.empty()) << first.result.checkpointError;
        ASSERT_FALSE(first.world.empty());
        lang::Analysis reread = lang::analyze(first.checkpoint);
        ASSERT_FALSE(lang::hasErrors(reread.diagnostics)) << describe(reread.diagnostics) << "\n"
                                                          << first.checkpoint;
        EXPECT_EQ(lang::print(reread.program), first.checkpoint);
        WorldRun rest = runIn(first.checkpoint, first.world, script, std::nullopt, false);
        EXPECT_FALSE(rest.result.recovered);
        EXPECT_EQ(rest.result.outcome, full.result.outcome) << rest.result.error;
        EXPECT_EQ(withoutLastLine(first.trace) + rest.trace, full.trace) << first.checkpoint << "\n"
                                                                         << first.world;
    }
}

// An arm fetches a connector it must be told to take (semi mode), through a fault that
// blocks it for a while, under a safety rule and a plan-wide rule that fires once.
const char *kFetch = R"((relation free 1)
(relation holds 2)
(class aller (kind atomic) (params effecteur ou) (duration 0.5 1.5)
  (primitive move (effector effecteur) (target ou))
  (rule securite
    (when (and (< (attr effecteur "min_clearance") 0.05) (> (dist effecteur ou) 0.05)))
    (then (alarm "aller: distance de securite non respectee") (stop))))
(class prendre (kind atomic) (params effecteur quoi) (duration 0 5) (mode semi)
  (primitive grasp (effector effecteur) (object quoi))
  (pre (free effecteur)) (effects (add (holds effecteur quoi)) (del (free effecteur))))
(action go aller (effecteur "bras1") (ou (vec 0.5 0 0)))
(action take prendre (effecteur "bras1") (quoi "male"))
(action back aller (effecteur "bras1") (ou (vec 0 0.2 0)))
(rule tenu (when (holds "bras1" "male")) (then (alarm "bras1 tient le connecteur")))
(plan fetch (params) (seq (act ActAtom go) (act ActAtom take) (act ActAtom back)))
)";

const char *kArmWorld = R"({"classes": {"arm": {}, "thing": {}},
  "objects": {"bras1": {"class": "arm", "effector": true, "position": [0, 0, 0],
                        "speed": 0.5, "reach": 2.0},
              "male": {"class": "thing", "position": [0.5, 0, 0]}},
  "facts": [["free", "bras1"]],
  "faults": [{"at": 0.3, "effector": "bras1", "kind": "blocked", "for": 0.8}]})";

const char *kConfirmLater = "on Qconfirm(*) after 0.4 send Rconfirm($1)\n";

} // namespace

TEST(WorldCheckpoint, theConnectorAssemblyResumesExactlyAtEveryStep) {
    resumesExactlyAtEveryStep(readText(sourceDir() / "plans" / "connecteurs.yalta"),
                              control::defaultWorldText());
}

TEST(WorldCheckpoint, motionsFaultsRulesAndConfirmationsResumeExactlyAtEveryStep) {
    WorldRun full = runIn(kFetch, kArmWorld, kConfirmLater, std::nullopt, false);
    ASSERT_EQ(full.result.outcome, control::Outcome::Completed) << full.trace;
    // The run has what the checkpoint must carry: a late alarm from the blocked arm, a
    // confirmation awaited, a plan-wide rule that fired once (its memory keeps it from
    // firing again after a resume).
    EXPECT_NE(full.trace.find(R"("cause":"late")"), std::string::npos) << full.trace;
    EXPECT_NE(full.trace.find(R"("event":"confirm")"), std::string::npos) << full.trace;
    EXPECT_NE(full.trace.find(R"("rule":"tenu")"), std::string::npos) << full.trace;
    resumesExactlyAtEveryStep(kFetch, kArmWorld, kConfirmLater);
}

TEST(WorldCheckpoint, anotherWorldFileRecoversAndTheWaitingNodesAskAgain) {
    WorldRun first = runIn(kFetch, kArmWorld, kConfirmLater, 3, true);
    ASSERT_FALSE(first.checkpoint.empty());
    // The initial world file, not the one saved beside the checkpoint: no world state.
    WorldRun rest = runIn(first.checkpoint, kArmWorld, kConfirmLater, std::nullopt, false);
    EXPECT_TRUE(rest.result.recovered);
    // Its first reaction asks again, at the checkpoint's time, and the KB is the given
    // world's: the arm is back at the origin, so the grasp fails there.
    EXPECT_EQ(
        rest.trace.rfind(
            R"({"kind":"reaction","step":4,"time":1.8,"in":[],"out":[["Qact","take","pre")", 0),
        0u)
        << rest.trace;
    EXPECT_NE(rest.trace.find(R"("action":"take","event":"fail")"), std::string::npos)
        << rest.trace;
}

TEST(WorldCheckpoint, aMalformedControllerStateIsAPositionedError) {
    WorldRun first = runIn(kFetch, kArmWorld, kConfirmLater, 3, true);
    std::string broken = first.checkpoint;
    const std::string step = "(step ";
    std::size_t at = broken.find(step, broken.find("(controller"));
    ASSERT_NE(at, std::string::npos) << broken;
    broken.insert(at + step.size(), "minus");
    WorldRun rest = runIn(broken, first.world, kConfirmLater, std::nullopt, false);
    EXPECT_EQ(rest.result.outcome, control::Outcome::BadCheckpoint);
    EXPECT_NE(rest.result.error.find("expected a step"), std::string::npos) << rest.result.error;
    EXPECT_TRUE(std::isdigit(static_cast<unsigned char>(rest.result.error[0])))
        << rest.result.error;
}

TEST(WorldCheckpoint, aBadWorldStateIsRefusedWithItsPlace) {
    WorldRun first = runIn(kFetch, kArmWorld, kConfirmLater, 6, true);
    std::string world = first.world;
    // A grasp of an object the KB does not have.
    const std::string key = "\"held\": \"";
    std::size_t at = world.find(key, world.find("\"state\""));
    ASSERT_NE(at, std::string::npos) << world;
    world.insert(at + key.size(), "no-such-");
    WorldRun rest = runIn(first.checkpoint, world, kConfirmLater, std::nullopt, false);
    EXPECT_EQ(rest.result.outcome, control::Outcome::BadCheckpoint);
    EXPECT_NE(rest.result.error.find(
                  "world state: /effectors/bras1/held: no object 'no-such-male' in the knowledge"),
              std::string::npos)
        << rest.result.error;
}
