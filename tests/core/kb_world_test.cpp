// The knowledge base, the inference engine and the world together, the way the controller
// will drive them: a rule that watches a distance stops a move; a slip raises an alarm.

#include "kb/inference_engine.h"
#include "kb/world_file.h"
#include "lang/parser.h"
#include "world/world.h"

#include <gtest/gtest.h>

using namespace yalta;
using expr::Value;
using expr::Vec3;

namespace {

const char *const kPlan = R"(
(relation free 1)
(class approach (kind atomic) (params arm obj) (duration 1 10)
  (primitive move (effector arm) (target obj))
  (pre (free arm))
  (rule close (when (< (dist arm obj) 0.1)) (then (alarm "close") (stop))))
(class carry (kind atomic) (params arm) (duration 1 10)
  (primitive move (effector arm) (target (vec 0 0.3 0)))
  (rule dropped (when (= *bras1.holding "")) (then (alarm "dropped"))))
(plan p (params) (seq nothing))
)";

const char *const kWorld = R"({
  "classes": { "arm": { "attributes": { "effector": true, "speed": 0.1, "reach": 1.0 } },
               "part": {} },
  "objects": { "bras1": { "class": "arm", "position": [0, 0, 0] },
               "male":  { "class": "part", "position": [0.5, 0, 0] },
               "small": { "class": "part", "position": [0.01, 0, 0] } },
  "facts": [ ["free", "bras1"] ],
  "faults": [ {"at": 1.0, "effector": "bras1", "kind": "slip"} ]
})";

struct ControlLoop {
    ControlLoop() {
        lang::ParseResult parsed = lang::parse(kPlan);
        EXPECT_TRUE(parsed.diagnostics.empty());
        program = std::move(parsed.program);
        Result<kb::WorldFile> file = kb::readWorldFile(kWorld);
        EXPECT_TRUE(file) << (file ? "" : file.error());
        kb = std::make_unique<kb::KnowledgeBase>(std::move(file.value().kb));
        sim = std::make_unique<world::World>(*kb, file.value().faults);
        engine = std::make_unique<kb::InferenceEngine>(program, *kb);
    }
    // Starts action a of class c as the controller would: preconditions, rules, primitive.
    void start(const kb::ActionInstance &a) {
        ASSERT_TRUE(engine->checkPreconditions(a));
        engine->activate(a);
        Result<world::PrimitiveCall> call =
            world::primitiveCall(*program.findClass(a.className), a, *kb);
        ASSERT_TRUE(call) << call.error();
        EXPECT_TRUE(sim->start(call.value()).empty());
        requests = engine->evaluate();
    }
    // One tick: world first, then the rules; a stop request halts the action in the world.
    void tick() {
        sim->tick();
        for (const kb::ControlRequest &r : engine->tick()) {
            requests.push_back(r);
            if (r.kind == kb::RequestKind::Stop)
                sim->stop(r.action);
        }
    }

    lang::Program program;
    std::unique_ptr<kb::KnowledgeBase> kb;
    std::unique_ptr<world::World> sim;
    std::unique_ptr<kb::InferenceEngine> engine;
    std::vector<kb::ControlRequest> requests;
};

} // namespace

TEST(KbAndWorld, aRuleOnADistanceStopsTheMoveWhereItBecameTrue) {
    ControlLoop run;
    run.start({"a", "approach", {{"arm", std::string("bras1")}, {"obj", std::string("male")}}});
    for (int i = 0; i < 100; ++i)
        run.tick();
    ASSERT_EQ(run.requests.size(), 2u);
    EXPECT_EQ(run.requests[0].text, "close");
    EXPECT_EQ(run.requests[1].kind, kb::RequestKind::Stop);
    // It stopped within one tick (5 mm) of the distance the rule watches.
    double x = std::get<Vec3>(*run.kb->read("bras1.position")).x;
    EXPECT_GT(x, 0.4);
    EXPECT_LE(x, 0.405 + 1e-9);
    EXPECT_TRUE(run.sim->isRunning("a")); // stopped, not finished: `back` would resume it
    ASSERT_EQ(run.engine->firings().size(), 1u);
    EXPECT_EQ(run.engine->firings()[0].rule, "close");
}

TEST(KbAndWorld, aSlipRaisesTheAlarmOfTheCarryingActionsRule) {
    ControlLoop run;
    ASSERT_TRUE(run.sim
                    ->start({"g",
                             "grasp",
                             {{"effector", std::string("bras1")}, {"object", std::string("small")}},
                             0})
                    .at(0)
                    .kind
                == world::WorldEventKind::Ended);
    run.start({"c", "carry", {{"arm", std::string("bras1")}}});
    EXPECT_TRUE(run.requests.empty()); // holding: the rule is false
    double alarmAt = -1;
    for (int i = 0; i < 40 && alarmAt < 0; ++i) {
        run.tick();
        if (!run.requests.empty())
            alarmAt = run.kb->time();
    }
    ASSERT_EQ(run.requests.size(), 1u);
    EXPECT_EQ(run.requests[0],
              (kb::ControlRequest{kb::RequestKind::Alarm, "c", "dropped", "dropped"}));
    EXPECT_NEAR(alarmAt, 1.0, 1e-9); // the tick of the slip
    EXPECT_EQ(run.engine->firings()[0].values,
              (std::vector<std::pair<std::string, Value>>{{"bras1.holding", std::string("")}}));
}
