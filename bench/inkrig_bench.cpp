#include <benchmark/benchmark.h>

#include "inkrig/base/tune_allocator.h"

// The allocator setting of the command line and the studio, so the numbers are theirs.
int main(int argc, char** argv) {
    inkrig::keepFreedMemoryForReuse();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
