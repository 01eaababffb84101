// One tick of the simulated world and the inference engine against the control issue's
// target (<= 1 ms): 100 effectors all moving, 1,000 other objects, 1,000 active rules
// (900 read two positions, one of which moves every tick; 100 read a sensor, so they are
// due at every tick). Also one read of the clearance sensor, which walks every body.

#include "control/embedded_run.h"
#include "kb/inference_engine.h"
#include "lang/analysis.h"
#include "lang/parser.h"
#include "world/world.h"

#include <benchmark/benchmark.h>
#include <fstream>
#include <sstream>

using namespace yalta;

namespace {

constexpr int kEffectors = 100;
constexpr int kObjects = 1000;
constexpr int kDistRulesPerEffector = 9;

const char *const kClasses =
    "(class watch (kind continuous) (params arm obj)\n"
    "  (rule near (when (< (dist arm obj) 0.05)) (then (alarm \"near\"))))\n"
    "(class guard (kind continuous) (params arm)\n"
    "  (rule halted (when (not *guarded.moving)) (then (alarm \"halted\"))))\n"
    "(plan p (params) (seq nothing))\n";

std::string armName(int i) {
    return "arm" + std::to_string(i);
}

// The knowledge base, world, program and engine of one benchmark, every effector started
// on a long move.
struct Cell {
    Cell() {
        // Each guard rule names its own effector through a path, so the class text is
        // specialised per effector.
        std::string text = kClasses;
        for (int i = 0; i < kEffectors; ++i) {
            std::string cls = "guard" + std::to_string(i);
            std::string rule =
                std::string(kClasses).substr(std::string(kClasses).find("(class guard"));
            rule = rule.substr(0, rule.find("(plan"));
            rule.replace(rule.find("guard"), 5, cls);
            rule.replace(rule.find("guarded"), 7, armName(i));
            text += rule;
        }
        lang::ParseResult parsed = lang::parse(text);
        program = std::move(parsed.program);

        (void)kb.defineClass("arm", "", {{"effector", true}, {"speed", 0.1}, {"reach", 1e6}});
        (void)kb.defineClass("part", "", {});
        for (int i = 0; i < kEffectors; ++i)
            (void)kb.createObject(armName(i), "arm", {{"position", expr::Vec3{double(i), 0, 0}}});
        for (int i = 0; i < kObjects; ++i)
            (void)kb.createObject(
                "part" + std::to_string(i), "part",
                {{"position", expr::Vec3{double(i % 100), 1.0, double(i / 100)}}});
        kb.setHistoryCapacity(10000); // a long run keeps the newest changes only

        sim = std::make_unique<world::World>(kb);
        engine = std::make_unique<kb::InferenceEngine>(program, kb);
        for (int i = 0; i < kEffectors; ++i) {
            for (int k = 0; k < kDistRulesPerEffector; ++k) {
                std::string path = "w" + std::to_string(i) + "_" + std::to_string(k);
                std::string part =
                    "part" + std::to_string((i * kDistRulesPerEffector + k) % kObjects);
                engine->activate({path, "watch", {{"arm", armName(i)}, {"obj", part}}});
            }
            engine->activate({"g" + std::to_string(i), "guard" + std::to_string(i), {}});
            sim->start({"m" + std::to_string(i),
                        "move",
                        {{"effector", armName(i)}, {"target", expr::Vec3{double(i), 1e5, 0}}},
                        0});
        }
        engine->evaluate();
    }

    lang::Program program;
    kb::KnowledgeBase kb;
    std::unique_ptr<world::World> sim;
    std::unique_ptr<kb::InferenceEngine> engine;
};

void BM_TickWorldAndInference(benchmark::State &state) {
    Cell cell;
    if (cell.engine->activeRuleCount() != kEffectors * (kDistRulesPerEffector + 1)) {
        state.SkipWithError("the rules did not all activate");
        return;
    }
    std::size_t before = cell.engine->evaluationCount();
    for (auto _ : state) {
        std::vector<world::WorldEvent> events = cell.sim->tick();
        std::vector<kb::ControlRequest> requests = cell.engine->tick();
        benchmark::DoNotOptimize(events);
        benchmark::DoNotOptimize(requests);
    }
    state.counters["rules/tick"] = benchmark::Counter(
        static_cast<double>(cell.engine->evaluationCount() - before) / state.iterations());
}
BENCHMARK(BM_TickWorldAndInference)->Unit(benchmark::kMicrosecond);

void BM_ClearanceSensorRead(benchmark::State &state) {
    Cell cell;
    for (auto _ : state)
        benchmark::DoNotOptimize(cell.kb.read("arm0.min_clearance"));
}
BENCHMARK(BM_ClearanceSensorRead)->Unit(benchmark::kMicrosecond);

} // namespace

namespace {

// Discards what the trace writes: the benchmark measures the run, not the disk.
class NullBuffer : public std::streambuf {
protected:
    int_type overflow(int_type c) override { return traits_type::not_eof(c); }
    std::streamsize xsputn(const char *, std::streamsize n) override { return n; }
};

// The report's §4.1 assembly repeated in a (tq T) loop against the embedded world for one
// hour of simulated time, the safety rules active on every approach (target: under 10 s).
void BM_AssemblyCycleForOneHour(benchmark::State &state) {
    std::ifstream file(std::string(YALTA_SOURCE_DIR) + "/tests/bench/assembly_cycle.yalta");
    std::stringstream text;
    text << file.rdbuf();
    auto program = std::make_shared<lang::Program>(lang::analyze(text.str()).program);
    control::RunLimits limits;
    limits.maxTime = 3600.0;
    long long steps = 0;
    for (auto _ : state) {
        NullBuffer discard;
        std::ostream out(&discard);
        control::TraceWriter trace(out);
        Result<kb::WorldFile> world = kb::readWorldFile(control::defaultWorldText());
        control::RunResult r =
            control::runEmbedded(program, std::move(world).value(), nullptr, limits, trace);
        steps = r.step;
    }
    state.counters["reactions"] = static_cast<double>(steps);
}

} // namespace

BENCHMARK(BM_AssemblyCycleForOneHour)->Unit(benchmark::kMillisecond);
