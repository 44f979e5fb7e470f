#pragma once
// The performance benchmark's command line.

#include <optional>
#include <string>

namespace cgfs::performance {

// The command that regenerates docs/performance.md, as the page prints it.
extern const char* const kCommand;

struct Options {
    std::optional<std::string> docs;
    int reps = 5;
    bool quick = false;
    // A run whose measurements spread more than this (0.25: an upper quartile 25% over the
    // lower) was disturbed: the page says so and withholds its verdicts.
    double max_spread = 0.25;
    std::string program = CGFS_PROGRAM;
};

// Throws BenchOptionError for a bad command line; prints the usage and exits 0 for --help.
Options ParseOptions(int argc, char** argv);

} // namespace cgfs::performance
