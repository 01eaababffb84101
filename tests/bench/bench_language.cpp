// The textual front end against the foundation issue's targets: parse + check + print of
// a 100,000-action plan (about 5 MB) in at most 150 ms and 80 MB, check time linear in
// the plan (10k, 100k, 1M), and a 10,000-rule synchronisation graph checked in 20 ms.

#include "lang/checker.h"
#include "lang/parser.h"
#include "lang/printer.h"
#include "lang/sync_graph.h"
#include "plan_generator.h"

#include <benchmark/benchmark.h>
#include <sys/resource.h>

using namespace yalta;

namespace {

double peakRssMegabytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

void setBytes(benchmark::State &state, const std::string &text) {
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
    state.counters["text_MB"] = static_cast<double>(text.size()) / 1e6;
}

void BM_ParseCheckPrint(benchmark::State &state) {
    std::string text = bench::generatePlan(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        lang::ParseResult parsed = lang::parse(text);
        lang::Diagnostics found = lang::check(parsed.program);
        std::string printed = lang::print(parsed.program);
        if (!parsed.diagnostics.empty() || !found.empty() || printed.empty())
            state.SkipWithError("the generated plan does not check cleanly");
        benchmark::DoNotOptimize(printed.data());
    }
    setBytes(state, text);
    state.counters["peak_rss_MB"] = peakRssMegabytes();
}

void BM_Parse(benchmark::State &state) {
    std::string text = bench::generatePlan(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        lang::ParseResult parsed = lang::parse(text);
        benchmark::DoNotOptimize(parsed.program.plan->body.children.size());
    }
    setBytes(state, text);
}

void BM_Check(benchmark::State &state) {
    std::string text = bench::generatePlan(static_cast<int>(state.range(0)));
    lang::ParseResult parsed = lang::parse(text);
    for (auto _ : state) {
        lang::Diagnostics found = lang::check(parsed.program);
        benchmark::DoNotOptimize(found.size());
    }
    state.SetComplexityN(state.range(0));
}

void BM_Print(benchmark::State &state) {
    std::string text = bench::generatePlan(static_cast<int>(state.range(0)));
    lang::ParseResult parsed = lang::parse(text);
    for (auto _ : state) {
        std::string printed = lang::print(parsed.program);
        benchmark::DoNotOptimize(printed.data());
    }
    setBytes(state, text);
}

// The deadlock check alone, on one par whose graph has 10,000 `before` rules.
void BM_DeadlockCheck(benchmark::State &state) {
    lang::ParseResult parsed =
        lang::parse(bench::generateChainedPar(static_cast<int>(state.range(0))));
    const lang::Node &par = parsed.program.plan->body.children.front();
    const lang::SyncDecl *rules = parsed.program.findSync("chain");
    for (auto _ : state) {
        lang::SyncGraph graph = lang::SyncGraph::build(par, rules);
        benchmark::DoNotOptimize(graph.findDeadlock().has_value());
    }
    state.SetComplexityN(state.range(0));
}

} // namespace

// The 100k case first, so that its peak RSS is not the 1M case's.
BENCHMARK(BM_ParseCheckPrint)->Arg(100000)->Arg(10000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Parse)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Check)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity();
BENCHMARK(BM_Print)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DeadlockCheck)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->Complexity();
