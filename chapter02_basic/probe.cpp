#include "probe.h"

#include <ostream>
#include <stdexcept>

namespace cgfs {

// PROVISIONAL: replaced by the probe.
void PrintProbe(std::ostream&, const Scene&, int, int, int, int, const Variant&) {
    throw std::logic_error("--probe is not built yet");
}

} // namespace cgfs
