// The core benchmarks' main: Google Benchmark's, after the allocator policy every YALTA
// program sets (util/allocator_policy.h), so that a figure does not depend on what the
// benchmark process happened to free before it.
#include "util/allocator_policy.h"

#include <benchmark/benchmark.h>

int main(int argc, char **argv) {
    yalta::keepFreedMemoryForReuse();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
