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
    std::string program = CGFS_PROGRAM;
};

// Throws BenchOptionError for a bad command line; prints the usage and exits 0 for --help.
Options ParseOptions(int argc, char** argv);

} // namespace cgfs::performance
