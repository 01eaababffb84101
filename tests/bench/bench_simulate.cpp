// `yalta simulate --explore` against issue 7's target (< 5 s): a generated plan of 12
// binary alternatives (4,096 combinations of choices) and 100 actions. In each of the
// twelve blocks only the second branch makes the fact that the block's check needs, so a
// wrong choice fails early, inside its block, and the search prunes every execution that
// shares that prefix. A par of two sequences in each block makes duration bounds choices
// too. The counters give the executions visited; a second case puts every check at the
// end, where no pruning helps (the blind enumeration, for comparison).

#include "kb/world_file.h"
#include "lang/analysis.h"
#include "script/environment_script.h"
#include "sim/explorer.h"

#include <benchmark/benchmark.h>

using namespace yalta;

namespace {

constexpr int kAlternatives = 12;
constexpr int kActions = 100;

std::string act(const std::string &name) {
    return "(act ActAtom " + name + ")";
}

// checksAtEnd: every block's check after the last block, and no par (no duration choice).
std::string generatePlan(bool checksAtEnd) {
    std::string text = "(yalta 1)\n(relation ok 1)\n"
                       "(class work (kind atomic) (duration 1 3))\n"
                       "(class make (kind atomic) (params k) (duration 1 2)"
                       " (effects (add (ok k))))\n"
                       "(class check (kind atomic) (params k) (duration 0.5 0.5) (pre (ok k)))\n";
    std::string body;
    std::string checks;
    int declared = 0;
    auto declare = [&](const std::string &name, const std::string &cls) {
        text += "(action " + name + " " + cls + ")\n";
        ++declared;
        return name;
    };
    for (int k = 1; k <= kAlternatives; ++k) {
        std::string n = std::to_string(k);
        std::string wrong = declare("wrong" + n, "work");
        std::string right = declare("right" + n, "make (k " + n + ")");
        body += "(alt " + n + " (seq " + act(wrong) + ") (seq " + act(right) + "))\n";
        std::string fillers[4];
        for (int i = 0; i < 4; ++i)
            fillers[i] = declare("fill" + n + "_" + std::to_string(i), "work");
        if (checksAtEnd)
            body += act(fillers[0]) + act(fillers[1]) + act(fillers[2]) + act(fillers[3]) + "\n";
        else
            body += "(par none (seq " + act(fillers[0]) + act(fillers[1]) + ") (seq "
                    + act(fillers[2]) + act(fillers[3]) + "))\n";
        std::string check = declare("check" + n, "check (k " + n + ")");
        (checksAtEnd ? checks : body) += act(check) + "\n";
    }
    body += checks;
    while (declared < kActions)
        body += act(declare("tail" + std::to_string(declared), "work")) + "\n";
    return text + "(plan p (params) (seq " + body + "))\n";
}

void explore(benchmark::State &state, bool checksAtEnd) {
    lang::Analysis analysis = lang::analyze(generatePlan(checksAtEnd));
    if (lang::hasErrors(analysis.diagnostics)) {
        state.SkipWithError("the generated plan does not check");
        return;
    }
    auto program = std::make_shared<lang::Program>(std::move(analysis.program));
    Result<kb::WorldFile> world = kb::readWorldFile(R"({"objects": {}})");
    sim::SimOptions options;
    options.chooseDurations = true;
    sim::Simulator simulator(program, kb::worldJson(world.value().kb, {}), std::nullopt, options);
    long long executions = 0;
    bool found = false;
    for (auto _ : state) {
        Result<sim::ExploreResult> result = sim::Explorer(simulator, 10'000).explore();
        executions = result ? result.value().executions : 0;
        found = result && result.value().found;
    }
    if (!found)
        state.SkipWithError("no witness found");
    state.counters["executions"] = static_cast<double>(executions);
}

void BM_ExploreEarlyFailures(benchmark::State &state) {
    explore(state, false);
}
BENCHMARK(BM_ExploreEarlyFailures)->Unit(benchmark::kMillisecond);

void BM_ExploreChecksAtTheEnd(benchmark::State &state) {
    explore(state, true);
}
BENCHMARK(BM_ExploreChecksAtTheEnd)->Unit(benchmark::kMillisecond)->Iterations(1);

} // namespace
