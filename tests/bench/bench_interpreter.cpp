// The interpreter against the interpreter issues' targets (in-process, no trace): a
// sequence of 100,000 atomic actions answered at once (with its allocations per action);
// end events in a par of many running branches; a `with` group of many actions starting
// in one reaction; the heap a loaded and running plan holds per action.

#include "counting_allocator.h"
#include "exec/block_pool.h"
#include "exec/interpreter.h"
#include "lang/analysis.h"

#include <benchmark/benchmark.h>
#include <chrono>

using namespace yalta;

namespace {

std::string sequencePlan(int actions) {
    std::string text = "(class step (kind atomic))\n";
    std::string seq = "(plan p (params) (seq";
    for (int i = 0; i < actions; ++i) {
        text += "(action a" + std::to_string(i) + " step)\n";
        seq += " (act ActAtom a" + std::to_string(i) + ")";
    }
    return text + seq + "))";
}

// branches branches of `depth` actions each, every branch in one par, with or without a
// `with` rule joining the first action of every branch.
std::string parPlan(int branches, int depth, bool withGroup) {
    std::string text = "(class step (kind atomic))\n";
    std::string sync = "(sync G";
    std::string par = "(plan p (params) (seq (par " + std::string(withGroup ? "G" : "none");
    for (int b = 0; b < branches; ++b) {
        par += " (seq";
        for (int k = 0; k < depth; ++k) {
            std::string name = "a";
            name.append(std::to_string(b)).append("_").append(std::to_string(k));
            text.append("(action ").append(name).append(" step)\n");
            par.append(" (act ActAtom ").append(name).append(")");
        }
        par += ")";
        if (withGroup && b > 0)
            sync += " (with a0_0 a" + std::to_string(b) + "_0)";
    }
    return text + (withGroup ? sync + ")\n" : "") + par + ")))";
}

// The answers an environment that replies at once gives to outputs, into `in`.
void answer(const std::vector<exec::Signal> &outputs, std::vector<exec::Signal> &in) {
    in.clear();
    for (const exec::Signal &s : outputs) {
        if (s.kind != exec::SignalKind::Qact)
            continue;
        if (s.word == "pre")
            in.push_back(exec::Signal::ract(s.subject, "ok"));
        else if (s.word == "start")
            in.push_back(exec::Signal::ract(s.subject, "end"));
    }
}

std::vector<exec::Signal> answers(const std::vector<exec::Signal> &outputs) {
    std::vector<exec::Signal> in;
    answer(outputs, in);
    return in;
}

void BM_SequenceOfAtomicActions(benchmark::State &state) {
    auto program = std::make_shared<lang::Program>(
        lang::analyze(sequencePlan(static_cast<int>(state.range(0)))).program);
    long long reactions = 0;
    long long allocationsBefore = bench::heapCounts().allocations;
    for (auto _ : state) {
        // A driver's loop: one reaction and one input vector, reused from step to step.
        exec::Interpreter interpreter(program);
        std::vector<exec::Signal> inputs;
        exec::Reaction r;
        while (!interpreter.completed()) {
            interpreter.react(inputs, r);
            answer(r.outputs, inputs);
            ++reactions;
        }
    }
    double actions = static_cast<double>(state.range(0)) * static_cast<double>(state.iterations());
    state.counters["ns_per_action"] =
        benchmark::Counter(actions, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.counters["allocs_per_action"] =
        static_cast<double>(bench::heapCounts().allocations - allocationsBefore) / actions;
    state.counters["reactions"] =
        static_cast<double>(reactions) / static_cast<double>(state.iterations());
}

// Every branch runs its first action; then one branch's action ends per reaction.
void BM_EndEventInAParOfRunningBranches(benchmark::State &state) {
    int branches = static_cast<int>(state.range(0));
    auto program =
        std::make_shared<lang::Program>(lang::analyze(parPlan(branches, 2, false)).program);
    std::vector<std::string> names;
    for (int b = 0; b < branches; ++b)
        names.push_back(std::string("a").append(std::to_string(b)).append("_0"));
    // As a driver does (scripted_run, the controller): one input vector and one reaction
    // kept from one reaction to the next.
    std::vector<exec::Signal> input(1);
    exec::Reaction reaction;
    for (auto _ : state) {
        state.PauseTiming();
        exec::Interpreter interpreter(program);
        std::vector<exec::Signal> inputs = answers(interpreter.react({}).outputs);
        interpreter.react(inputs); // every first action is running now
        state.ResumeTiming();
        for (int b = 0; b < branches; ++b) {
            input.front() = exec::Signal::ract(names[static_cast<std::size_t>(b)], "end");
            interpreter.react(input, reaction);
        }
    }
    state.counters["us_per_end_event"] =
        benchmark::Counter(static_cast<double>(branches) * static_cast<double>(state.iterations()),
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// A `with` group across all branches: the reaction in which the last member passes
// starts them all.
void BM_WithGroupStartsInOneReaction(benchmark::State &state) {
    int branches = static_cast<int>(state.range(0));
    auto program =
        std::make_shared<lang::Program>(lang::analyze(parPlan(branches, 1, true)).program);
    for (auto _ : state) {
        state.PauseTiming();
        exec::Interpreter interpreter(program);
        std::vector<exec::Signal> inputs = answers(interpreter.react({}).outputs);
        state.ResumeTiming();
        exec::Reaction r = interpreter.react(inputs);
        benchmark::DoNotOptimize(r.outputs.size());
    }
}

// The heap a plan holds per action once loaded (the program), and once its interpreter
// runs (every branch's first action running): for a sequence (`branches` 0) or for a par
// of `branches` branches of `depth` actions.
void reportHeapPerAction(benchmark::State &state, const std::string &text, int actions) {
    long long program = 0;
    long long running = 0;
    for (auto _ : state) {
        // What the run holds, its pool's chunks included: none left from earlier runs.
        exec::detail::BlockPool::emptyCache();
        long long before = bench::heapCounts().liveBytes;
        auto loaded = std::make_shared<lang::Program>(lang::analyze(text).program);
        program = bench::heapCounts().liveBytes - before;
        {
            exec::Interpreter interpreter(loaded);
            interpreter.react(answers(interpreter.react({}).outputs));
            running = bench::heapCounts().liveBytes - before;
        }
    }
    state.counters["program_B_per_action"] = static_cast<double>(program) / actions;
    state.counters["running_B_per_action"] = static_cast<double>(running) / actions;
}

void BM_HeapOfASequence(benchmark::State &state) {
    int actions = static_cast<int>(state.range(0));
    reportHeapPerAction(state, sequencePlan(actions), actions);
}

void BM_HeapOfRunningBranches(benchmark::State &state) {
    int branches = static_cast<int>(state.range(0));
    reportHeapPerAction(state, parPlan(branches, 10, false), branches * 10);
}

} // namespace

BENCHMARK(BM_SequenceOfAtomicActions)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EndEventInAParOfRunningBranches)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WithGroupStartsInOneReaction)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HeapOfASequence)->Arg(100000)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HeapOfRunningBranches)->Arg(1000)->Iterations(1)->Unit(benchmark::kMillisecond);
