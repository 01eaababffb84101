// The simulated world (control.md §3): motions at the effector's speed, grasps, two-arm
// primitives, stop/back, faults, sensors, and the calls made from a class's primitive.

#include "kb/world_file.h"
#include "lang/parser.h"
#include "world/world.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace yalta;
using expr::Value;
using expr::Vec3;
using world::PrimitiveCall;
using world::World;
using world::WorldEvent;
using world::WorldEventKind;

namespace {

const char *const kCell = R"({
  "classes": { "arm": { "attributes": { "effector": true, "speed": 0.1, "reach": 1.0 } },
               "part": {} },
  "objects": { "bras1":  { "class": "arm", "position": [0, 0, 0] },
               "bras2":  { "class": "arm", "position": [0.5, 0, 0] },
               "male":   { "class": "part", "position": [0.01, 0, 0] },
               "female": { "class": "part", "position": [2, 0, 0] } }
})";

class WorldTest : public testing::Test {
protected:
    void load(std::vector<kb::FaultSpec> faults = {}) {
        Result<kb::WorldFile> file = kb::readWorldFile(kCell);
        ASSERT_TRUE(file) << file.error();
        sim.reset(); // before the knowledge base it refers to
        kb = std::make_unique<kb::KnowledgeBase>(std::move(file.value().kb));
        sim = std::make_unique<World>(*kb, std::move(faults));
    }
    void SetUp() override { load(); }

    static PrimitiveCall call(std::string action,
                              std::string primitive,
                              std::map<std::string, Value> args,
                              double duration = 0.0) {
        return {std::move(action), std::move(primitive), std::move(args), duration};
    }
    static PrimitiveCall moveTo(std::string action, std::string arm, Vec3 target) {
        return call(std::move(action), "move", {{"effector", std::move(arm)}, {"target", target}});
    }
    // Ticks until action ends or fails (at most limit ticks); the number of ticks taken.
    int ticksUntilDone(const std::string &action, WorldEvent &done, int limit = 10000) {
        for (int n = 1; n <= limit; ++n)
            for (const WorldEvent &e : sim->tick())
                if (e.action == action && e.kind != WorldEventKind::Fault) {
                    done = e;
                    return n;
                }
        return -1;
    }
    Vec3 at(const std::string &object) { return std::get<Vec3>(*kb->read(object + ".position")); }

    std::unique_ptr<kb::KnowledgeBase> kb;
    std::unique_ptr<World> sim;
};

void expectNear(const Vec3 &a, const Vec3 &b) {
    EXPECT_NEAR(a.x, b.x, 1e-9);
    EXPECT_NEAR(a.y, b.y, 1e-9);
    EXPECT_NEAR(a.z, b.z, 1e-9);
}

} // namespace

TEST_F(WorldTest, moveTakesDistanceOverSpeedAndEndsOnArrival) {
    EXPECT_TRUE(sim->start(moveTo("go", "bras1", {0.3, 0, 0})).empty());
    WorldEvent done;
    int ticks = ticksUntilDone("go", done);
    EXPECT_EQ(done.kind, WorldEventKind::Ended);
    EXPECT_EQ(ticks, 60); // 0.3 m at 0.1 m/s = 3 s = 60 ticks of 50 ms
    EXPECT_NEAR(done.time, 3.0, 1e-9);
    expectNear(at("bras1"), {0.3, 0, 0});
    // The knowledge base holds the positions, and traces each tick's.
    EXPECT_EQ(kb->historyOf("bras1.position").size(), 60u);
    EXPECT_NEAR(kb->historyOf("bras1.position").front().time, 0.05, 1e-12);
    EXPECT_FALSE(sim->isRunning("go"));
}

TEST_F(WorldTest, moveToAnObjectGoesToItsPosition) {
    sim->start(
        call("go", "move", {{"effector", std::string("bras2")}, {"target", std::string("male")}}));
    WorldEvent done;
    EXPECT_EQ(ticksUntilDone("go", done), 98); // 0.49 m at 0.1 m/s: 4.9 s
    expectNear(at("bras2"), {0.01, 0, 0});
}

TEST_F(WorldTest, aTargetOutOfReachFailsAtOnceWithTheReason) {
    std::vector<WorldEvent> events = sim->start(moveTo("go", "bras1", {1.5, 0, 0}));
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].kind, WorldEventKind::Failed);
    EXPECT_EQ(events[0].reason, "target out of reach of bras1 (1.5 m from its base, reach 1 m)");
    EXPECT_FALSE(sim->isRunning("go"));
}

TEST_F(WorldTest, graspAttachesTheObjectWhichThenMovesWithTheEffector) {
    std::vector<WorldEvent> events = sim->start(
        call("g", "grasp", {{"effector", std::string("bras1")}, {"object", std::string("male")}}));
    ASSERT_EQ(events, (std::vector<WorldEvent>{{WorldEventKind::Ended, "g", "", 0.0}}));
    EXPECT_EQ(sim->holding("bras1"), "male");
    EXPECT_EQ(kb->read("bras1.holding"), Value(std::string("male")));
    sim->start(moveTo("go", "bras1", {0, 0.2, 0}));
    WorldEvent done;
    ticksUntilDone("go", done);
    expectNear(at("male"), {0.01, 0.2, 0}); // keeps its offset
    sim->start(call("r", "release", {{"effector", std::string("bras1")}}));
    sim->start(moveTo("back", "bras1", {0, 0, 0}));
    ticksUntilDone("back", done);
    expectNear(at("male"), {0.01, 0.2, 0}); // released: it stays
    EXPECT_EQ(sim->holding("bras1"), "");
}

TEST_F(WorldTest, graspNeedsTheObjectWithin2cmAndInReach) {
    auto grasp = [&](const std::string &arm, const std::string &object) {
        std::vector<WorldEvent> events =
            sim->start(call("g", "grasp", {{"effector", arm}, {"object", object}}));
        EXPECT_EQ(events.size(), 1u);
        return events.empty() ? std::string() : events[0].reason;
    };
    EXPECT_EQ(grasp("bras2", "male"), "male is not within 2 cm of bras2 (0.49 m)");
    EXPECT_EQ(grasp("bras1", "female"), "female is out of reach of bras1 (2 m from its base)");
    EXPECT_EQ(grasp("male", "female"), "'male' is not an effector");
    EXPECT_EQ(grasp("bras1", "ghost"), "no position for 'ghost'");
    EXPECT_EQ(sim->holding("bras1"), "");
    std::vector<WorldEvent> release =
        sim->start(call("r", "release", {{"effector", std::string("bras1")}}));
    EXPECT_EQ(release.at(0).reason, "bras1 holds nothing");
}

TEST_F(WorldTest, stopHaltsWhereItIsAndBackResumesFromThere) {
    sim->start(moveTo("go", "bras1", {0.3, 0, 0}));
    for (int i = 0; i < 20; ++i)
        sim->tick();
    sim->stop("go");
    Vec3 stoppedAt = at("bras1");
    expectNear(stoppedAt, {0.1, 0, 0});
    EXPECT_EQ(kb->read("bras1.moving"), Value(false));
    for (int i = 0; i < 30; ++i)
        EXPECT_TRUE(sim->tick().empty());
    expectNear(at("bras1"), stoppedAt);
    sim->back("go");
    EXPECT_EQ(kb->read("bras1.moving"), Value(true));
    WorldEvent done;
    EXPECT_EQ(ticksUntilDone("go", done), 40); // the 0.2 m left
    expectNear(at("bras1"), {0.3, 0, 0});
}

TEST_F(WorldTest, twoArmPrimitivesNeedBothEffectorsWithin2cmAndTakeTheNominalDuration) {
    auto insert =
        call("ins", "insert",
             {{"effector1", std::string("bras1")}, {"effector2", std::string("bras2")}}, 2.0);
    std::vector<WorldEvent> refused = sim->start(insert);
    ASSERT_EQ(refused.size(), 1u);
    EXPECT_EQ(refused[0].reason, "bras1 and bras2 are not within 2 cm (0.5 m)");
    ASSERT_TRUE(kb->setValue("bras2.position", Vec3{0.015, 0, 0}));
    EXPECT_TRUE(sim->start(insert).empty());
    // Both arms are busy meanwhile.
    EXPECT_EQ(sim->start(moveTo("go", "bras2", {0, 0, 0})).at(0).reason,
              "bras2 is busy with action ins");
    WorldEvent done;
    EXPECT_EQ(ticksUntilDone("ins", done), 40); // 2 s
    EXPECT_EQ(done.kind, WorldEventKind::Ended);
}

TEST_F(WorldTest, waitEndsAfterItsDurationAndAZeroOneAtOnce) {
    EXPECT_TRUE(sim->start(call("w", "wait", {}, 0.5)).empty());
    WorldEvent done;
    EXPECT_EQ(ticksUntilDone("w", done), 10);
    std::vector<WorldEvent> now = sim->start(call("now", "wait", {}, 0.0));
    ASSERT_EQ(now.size(), 1u);
    EXPECT_EQ(now[0].kind, WorldEventKind::Ended);
    EXPECT_NEAR(now[0].time, 0.5, 1e-9);
}

TEST_F(WorldTest, unknownPrimitivesAndBadArgumentsFail) {
    EXPECT_EQ(sim->start(call("x", "fly", {})).at(0).reason, "unknown primitive 'fly'");
    EXPECT_EQ(sim->start(call("x", "move", {{"effector", std::string("bras1")}})).at(0).reason,
              "move needs (target)");
    EXPECT_EQ(sim->start(call("x", "move", {{"effector", 3.0}, {"target", Vec3{}}})).at(0).reason,
              "argument effector of move must be an object name, found 3");
    EXPECT_EQ(sim->start(call("x", "move", {{"effector", std::string("bras1")}, {"target", true}}))
                  .at(0)
                  .reason,
              "target of move must be a vector or an object name, found true");
}

TEST_F(WorldTest, trackKeepsFollowingUntilCancelled) {
    EXPECT_TRUE(
        sim->start(call("t", "track",
                        {{"effector", std::string("bras2")}, {"object", std::string("female")}}))
            .at(0)
            .reason.find("out of reach")
        != std::string::npos);
    EXPECT_TRUE(
        sim->start(call("t", "track",
                        {{"effector", std::string("bras2")}, {"object", std::string("male")}}))
            .empty());
    for (int i = 0; i < 200; ++i)
        EXPECT_TRUE(sim->tick().empty()); // continuous: it never ends by itself
    expectNear(at("bras2"), {0.01, 0, 0});
    ASSERT_TRUE(kb->setValue("male.position", Vec3{0.01, 0.1, 0}));
    for (int i = 0; i < 20; ++i)
        sim->tick();
    expectNear(at("bras2"), {0.01, 0.1, 0});
    sim->cancel("t");
    EXPECT_FALSE(sim->isRunning("t"));
}

TEST_F(WorldTest, aBlockedEffectorDoesNotMoveForTheFaultsDuration) {
    load({{1.0, "bras1", kb::FaultKind::Blocked, 1.5}});
    sim->start(moveTo("go", "bras1", {0.3, 0, 0}));
    std::vector<WorldEvent> faults;
    int ticks = 0;
    bool ended = false;
    while (!ended && ticks < 1000) {
        ++ticks;
        for (const WorldEvent &e : sim->tick()) {
            if (e.kind == WorldEventKind::Fault)
                faults.push_back(e);
            ended = ended || (e.kind == WorldEventKind::Ended && e.action == "go");
        }
        if (ticks == 30) { // 1.5 s: inside the blocked interval
            EXPECT_EQ(kb->read("bras1.blocked"), Value(true));
        }
    }
    EXPECT_EQ(ticks, 90); // 3 s of motion + 1.5 s blocked
    ASSERT_EQ(faults.size(), 1u);
    EXPECT_EQ(faults[0].action, "go");
    EXPECT_EQ(faults[0].reason, "bras1 blocked for 1.5 s");
    EXPECT_NEAR(faults[0].time, 1.0, 1e-9);
    EXPECT_EQ(kb->read("bras1.blocked"), Value(false));
}

TEST_F(WorldTest, aSlipDropsTheGraspedObjectWhereItIs) {
    load({{1.0, "bras1", kb::FaultKind::Slip, 0.0}});
    sim->start(
        call("g", "grasp", {{"effector", std::string("bras1")}, {"object", std::string("male")}}));
    sim->start(moveTo("go", "bras1", {0, 0.2, 0}));
    WorldEvent done;
    ticksUntilDone("go", done);
    // It moved with the arm for the first second (0.1 m), then fell behind.
    expectNear(at("male"), {0.01, 0.1, 0});
    expectNear(at("bras1"), {0, 0.2, 0});
    EXPECT_EQ(sim->holding("bras1"), "");
    EXPECT_EQ(kb->read("bras1.holding"), Value(std::string("")));
}

TEST_F(WorldTest, jogMovesAnIdleEffectorAtOnceWithWhatItHolds) {
    sim->start(
        call("g", "grasp", {{"effector", std::string("bras1")}, {"object", std::string("male")}}));
    ASSERT_TRUE(sim->jog("bras1", {0, 0.1, 0}));
    expectNear(at("bras1"), {0, 0.1, 0});
    expectNear(at("male"), {0.01, 0.1, 0});
    EXPECT_EQ(sim->jog("bras1", {0, 1, 0}).error(), "out of reach of bras1 (1.1 m from its base)");
    sim->start(moveTo("go", "bras1", {0, 0, 0}));
    EXPECT_EQ(sim->jog("bras1", {0, 0.1, 0}).error(), "bras1 is busy with action go");
    expectNear(at("bras1"), {0, 0.1, 0});
}

TEST_F(WorldTest, sensorsGiveClearanceAndMotion) {
    // bras1's nearest other body is male (1 cm), unless it holds it.
    EXPECT_NEAR(std::get<double>(*kb->read("bras1.min_clearance")), 0.01, 1e-12);
    sim->start(
        call("g", "grasp", {{"effector", std::string("bras1")}, {"object", std::string("male")}}));
    EXPECT_NEAR(std::get<double>(*kb->read("bras1.min_clearance")), 0.5, 1e-12);
    EXPECT_NEAR(std::get<double>(*kb->read("female.min_clearance")), 1.5, 1e-12);
    EXPECT_TRUE(kb->isSensor("bras1.min_clearance"));
    EXPECT_EQ(kb->read("bras1.moving"), Value(false));
    EXPECT_EQ(kb->read("male.moving"), std::nullopt); // not an effector
}

TEST(PrimitiveCall, argumentsAreEvaluatedWithTheActionsParameters) {
    lang::ParseResult parsed =
        lang::parse("(class reach (kind atomic) (params arm dx) (duration 2 4)"
                    " (primitive move (effector arm) (target (vec dx 0 *height))))\n"
                    "(class pause (kind atomic) (duration 1 inf))");
    ASSERT_TRUE(parsed.diagnostics.empty());
    kb::KnowledgeBase kb;
    ASSERT_TRUE(kb.setValue("height", 0.25));
    Result<PrimitiveCall> c =
        world::primitiveCall(parsed.program.classes[0],
                             {"r", "reach", {{"arm", std::string("bras1")}, {"dx", 0.5}}}, kb);
    ASSERT_TRUE(c) << c.error();
    EXPECT_EQ(c.value().primitive, "move");
    EXPECT_EQ(c.value().args.at("effector"), Value(std::string("bras1")));
    EXPECT_EQ(c.value().args.at("target"), Value(Vec3{0.5, 0, 0.25}));
    EXPECT_EQ(c.value().duration, 3.0); // the middle of (2, 4)
    Result<PrimitiveCall> wait =
        world::primitiveCall(parsed.program.classes[1], {"p", "pause", {}}, kb);
    EXPECT_EQ(wait.value().primitive, "wait"); // no primitive: it waits its nominal duration
    EXPECT_EQ(wait.value().duration, 1.0);
    ASSERT_TRUE(kb.setValue("height", std::string("high")));
    EXPECT_EQ(world::primitiveCall(parsed.program.classes[0],
                                   {"r", "reach", {{"arm", std::string("bras1")}, {"dx", 0.5}}}, kb)
                  .error(),
              "argument target of move: 'vec' needs a number, found a string high");
}

TEST_F(WorldTest, aSavedStateOverTheSavedKbRunsOnExactlyTheSame) {
    load({{4.0, "bras1", kb::FaultKind::Blocked, 0.5}, {9.0, "bras1", kb::FaultKind::Slip, 0.0}});
    std::vector<kb::FaultSpec> faults = {{4.0, "bras1", kb::FaultKind::Blocked, 0.5},
                                         {9.0, "bras1", kb::FaultKind::Slip, 0.0}};
    sim->start(
        call("g", "grasp", {{"effector", std::string("bras1")}, {"object", std::string("male")}}));
    sim->start(moveTo("go", "bras1", {0, 0.9, 0}));
    sim->start(call("w", "wait", {}, 20.0));
    for (int i = 0; i < 30; ++i)
        sim->tick();
    sim->stop("w");

    Result<kb::WorldFile> savedKb = kb::readWorldFile(kb::writeWorldFile(*kb, faults));
    ASSERT_TRUE(savedKb) << savedKb.error();
    kb::KnowledgeBase copy = std::move(savedKb.value().kb);
    World restored(copy, faults);
    nlohmann::json state = sim->saveState();
    ASSERT_TRUE(restored.restoreState(state));
    EXPECT_EQ(restored.saveState(), state);

    for (int i = 0; i < 250; ++i)
        ASSERT_EQ(restored.tick(), sim->tick()) << "tick " << i;
    EXPECT_TRUE(copy.sameContent(*kb));
    EXPECT_EQ(restored.holding("bras1"), ""); // the slip at 9 s happened in both
    EXPECT_TRUE(restored.isRunning("w"));     // still stopped
}

TEST_F(WorldTest, aMalformedStateIsRefusedAndChangesNothing) {
    sim->start(moveTo("go", "bras1", {0.3, 0, 0}));
    nlohmann::json state = sim->saveState();
    state["tasks"][0]["kind"] = "fly";
    EXPECT_EQ(sim->restoreState(state).error(), "world state: unknown task kind 'fly'");
    state.erase("time");
    EXPECT_FALSE(sim->restoreState(state));
    EXPECT_TRUE(sim->isRunning("go"));
    WorldEvent done;
    EXPECT_EQ(ticksUntilDone("go", done), 60);
}
