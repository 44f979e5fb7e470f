#pragma once
// docs/performance.md, written from one run's measurements.

#include "bench/performance/measure.h"

#include <string>

namespace cgfs::performance {

std::string Markdown(const Results& r, const Options& options);

} // namespace cgfs::performance
