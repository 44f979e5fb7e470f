#pragma once
// The processor a measurement ran on, for the performance page.

#include <string>

namespace cgfs {

struct Processor {
    std::string name; // "unknown (...)" when the system does not say
    int logical_cpus = 0;
};

Processor ThisProcessor();

} // namespace cgfs
