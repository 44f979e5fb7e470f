#include "bench/bench_common.h"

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
    std::ifstream cpuinfo("/proc/cpuinfo");
    std::string line;
    while (std::getline(cpuinfo, line)) {
        if (line.rfind("processor", 0) == 0)
            machine.logical_cpus++;
        if (machine.cpu.empty() && line.rfind("model name", 0) == 0) {
            const std::size_t colon = line.find(':');
            if (colon != std::string::npos)
                machine.cpu = line.substr(line.find_first_not_of(' ', colon + 1));
        }
    }
    if (machine.cpu.empty())
        machine.cpu = "unknown (no model name in /proc/cpuinfo)";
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
