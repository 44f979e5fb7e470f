#include "bench/bench_common.h"

#include "common/system/machine.h"

#include <fstream>

namespace cgfs {

namespace fs = std::filesystem;

int ParseInt(const std::string& option, const std::string& text, int low, int high) {
    if (text.empty() || text.size() > 5 ||
        text.find_first_not_of("0123456789") != std::string::npos)
        throw BenchOptionError(option + " '" + text + "': expected a whole number");
    const int value = std::stoi(text);
    if (value < low || value > high)
        throw BenchOptionError(option + " '" + text + "': must be " + std::to_string(low) + ".." +
                               std::to_string(high));
    return value;
}

int ParseReps(const std::string& text, int high) {
    const int reps = ParseInt("--reps", text, 1, high);
    if (reps % 2 == 0)
        throw BenchOptionError("--reps " + std::to_string(reps) +
                               ": must be odd, so that the median is one of the timings");
    return reps;
}

std::string OptionValue(int argc, char** argv, int& i) {
    if (i + 1 >= argc)
        throw BenchOptionError(std::string("option '") + argv[i] + "' needs a value");
    return argv[++i];
}

void WriteText(const fs::path& path, const std::string& text) {
    const fs::path temporary = path.string() + ".tmp";
    {
        std::ofstream out(temporary, std::ios::binary);
        out << text;
        out.flush();
        if (!out) {
            std::error_code ignored;
            fs::remove(temporary, ignored);
            throw WriteError(path.string() + ": cannot write");
        }
    }
    std::error_code error;
    fs::rename(temporary, path, error);
    if (error) {
        fs::remove(temporary, error);
        throw WriteError(path.string() + ": " + error.message());
    }
}

Machine ThisMachine() {
    Machine machine;
    const Processor processor = ThisProcessor();
    machine.cpu = processor.name;
    machine.logical_cpus = processor.logical_cpus;
#if defined(__clang__)
    machine.compiler = "clang++ " __clang_version__;
#elif defined(__GNUC__)
    machine.compiler = "g++ " __VERSION__;
#else
    machine.compiler = "an unknown compiler";
#endif
    machine.flags = CGFS_CXX_FLAGS;
    return machine;
}

} // namespace cgfs
