#include "common/system/machine.h"

#include <fstream>
#include <thread>

namespace cgfs {

Processor ThisProcessor() {
    Processor processor;
    std::ifstream cpuinfo("/proc/cpuinfo"); // Linux's; elsewhere the fallbacks below
    std::string line;
    while (std::getline(cpuinfo, line)) {
        if (line.rfind("processor", 0) == 0)
            processor.logical_cpus++;
        if (processor.name.empty() && line.rfind("model name", 0) == 0) {
            const std::size_t colon = line.find(':');
            if (colon != std::string::npos)
                processor.name = line.substr(line.find_first_not_of(' ', colon + 1));
        }
    }
    if (processor.name.empty())
        processor.name = "unknown (no model name in /proc/cpuinfo)";
    if (processor.logical_cpus == 0)
        processor.logical_cpus = static_cast<int>(std::thread::hardware_concurrency());
    return processor;
}

} // namespace cgfs
