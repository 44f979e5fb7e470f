#pragma once
// What the two benchmarks share: their errors, a whole-number option, a page written whole
// or not at all, and the machine and compiler a page names.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace cgfs {

// A bad command line: exit 2.
struct BenchOptionError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// A failure to write a page or its images: exit 1.
struct WriteError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// `text` as a whole number in [low, high]; throws BenchOptionError naming the option otherwise.
int ParseInt(const std::string& option, const std::string& text, int low, int high);

// --reps: a whole number in [1, high], and odd, so that the median is one of the timings.
int ParseReps(const std::string& text, int high);

// The value of the option argv[i], argv[i + 1], moving i onto it; BenchOptionError if none.
std::string OptionValue(int argc, char** argv, int& i);

// Writes the file through a temporary renamed over it; throws WriteError.
void WriteText(const std::filesystem::path& path, const std::string& text);

struct Machine {
    std::string cpu, compiler, flags;
    int logical_cpus = 0;
};

// From /proc/cpuinfo and the compiler's own macros; flags as CMake built the chapter.
Machine ThisMachine();

} // namespace cgfs
