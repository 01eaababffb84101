// One plan responder (respond::PlanResponder) answers the plan's queries for both the
// execution controller and the simulator: the same plan and world, run through both,
// find the same queries answered the same way, in the same order.

#include "control/controller.h"
#include "control/trace_writer.h"
#include "kb/world_file.h"
#include "lang/analysis.h"
#include "sim/simulator.h"
#include "test_support.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>

using namespace yalta;
using namespace yalta::test;

namespace {

// Each query and its reply, as text; `effet` with no reply.
class Recorder : public respond::ResponderObserver {
public:
    void answered(const exec::Signal &query, const exec::Signal &reply) override {
        lines.push_back(exec::toText(query) + " -> " + exec::toText(reply));
    }
    void applied(const exec::Signal &effet) override { lines.push_back(exec::toText(effet)); }
    std::vector<std::string> lines;
};

// No primitive, so no geometry: what the two answer from is the KB alone. A
// precondition that fails until an effect makes it true (the loop's second turn), a
// condition on a variable the effects count, and a data reference read for each signal.
const char *const kPlan = R"((relation ready 1)
(condition more (< *turns 2))
(class prepare (kind atomic) (params who) (duration 1 1) (effects (add (ready who))))
(class work (kind atomic) (params who) (duration 2 2) (pre (ready who))
  (effects (set *turns (+ *turns 1))))
(action p prepare (who *cell.arm))
(action w work (who *cell.arm))
(plan loop (params) (seq (act ActAtom p) (tq (condition more) (seq (act ActAtom w)))))
)";

const char *const kWorld = R"({"objects": {"cell": {"class": "room", "arm": "bras1"}},
  "classes": {"room": {}}, "variables": {"turns": 0}})";

std::shared_ptr<lang::Program> checked() {
    lang::Analysis analysis = lang::analyze(kPlan);
    EXPECT_FALSE(lang::hasErrors(analysis.diagnostics)) << describe(analysis.diagnostics);
    return std::make_shared<lang::Program>(analysis.program);
}

} // namespace

TEST(PlanResponder, theControllerAndTheSimulatorAskAndAreAnsweredAlike) {
    Recorder simulated;
    sim::SimOptions options;
    options.responderObserver = &simulated;
    sim::Simulator simulator(checked(), nlohmann::json::parse(kWorld), std::nullopt, options);
    Result<sim::Execution> execution = simulator.run();
    ASSERT_TRUE(execution) << execution.error();
    EXPECT_TRUE(execution.value().result.completed());

    Recorder controlled;
    Result<kb::WorldFile> world = kb::readWorldFile(kWorld);
    ASSERT_TRUE(world) << world.error();
    world::World robot(world.value().kb, world.value().faults);
    std::ostringstream trace;
    control::TraceWriter writer(trace);
    control::Controller controller(checked(), world.value().kb, robot, nullptr, writer, {});
    controller.responder().setObserver(&controlled);
    for (int i = 0; i < 10000 && !controller.completed(); ++i)
        if (controller.advance() == control::Controller::Advance::Idle)
            break;
    EXPECT_TRUE(controller.completed());

    ASSERT_FALSE(controlled.lines.empty());
    EXPECT_EQ(controlled.lines, simulated.lines);
    // The loop turned twice, its condition reading the counter the effects wrote.
    EXPECT_EQ(std::count(controlled.lines.begin(), controlled.lines.end(),
                         "Qact(w, pre, {who: bras1}) -> Ract(w, ok)"),
              2);
    EXPECT_EQ(controlled.lines.back(), "Qcond(more, {}) -> Rcond(more, nok)");
}
