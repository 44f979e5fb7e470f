#include "bench/performance/options.h"

#include "bench/bench_common.h"

#include <cstdlib>
#include <iostream>
#include <string>

namespace cgfs::performance {

const char* const kCommand = "cmake --preset default && cmake --build --preset default && "
                             "build/default/bench/performance --write-docs docs";

namespace {

const char* kUsage =
    R"(Usage: performance [--write-docs DIR] [--reps N] [--quick] [--program PATH]
                   [--max-spread PCT]

Measures the ladder from Listing 2-2 in double to the fastest exact image, the
cost as canvas, spheres and threads grow, and whole -o runs of the program, and
prints the page; with --write-docs, writes DIR/performance.md and its plots.

  --write-docs DIR   write DIR/performance.md and DIR/images/perf_*.svg
  --reps N           odd number of timed runs of each measurement (default 5)
  --quick            small sizes only, to check the tool (numbers meaningless)
  --program PATH     the chapter's program for whole runs (default: this build's)
  --max-spread PCT   a run whose runs of one measurement spread by more than PCT
                     percent (upper quartile over lower; default 25) was disturbed:
                     the page says so and gives no verdicts
)";

} // namespace

Options ParseOptions(int argc, char** argv) {
    Options options;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const auto value = [&] { return OptionValue(argc, argv, i); };
        if (arg == "--write-docs")
            options.docs = value();
        else if (arg == "--reps")
            options.reps = ParseReps(value(), 999);
        else if (arg == "--quick")
            options.quick = true;
        else if (arg == "--program")
            options.program = value();
        else if (arg == "--max-spread")
            options.max_spread = ParseInt(arg, value(), 0, 1000) / 100.0;
        else if (arg == "-h" || arg == "--help") {
            std::cout << kUsage;
            std::exit(0);
        } else
            throw BenchOptionError("unknown option '" + arg + "'");
    }
    return options;
}
} // namespace cgfs::performance
