#pragma once
// docs/accuracy.md: the page, its scene sections and tables, and the error maps.

#include "bench/accuracy/conclusions.h"
#include "bench/accuracy/options.h"
#include "bench/accuracy/study.h"
#include "bench/accuracy/summary.h"
#include "bench/bench_common.h"
#include "chapter02_basic/exact/render_exact.h"
#include "chapter02_basic/program/progress.h"
#include "chapter02_basic/variants/variant.h"
#include "common/canvas.h"

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace cgfs::accuracy {

namespace fs = std::filesystem;

void PrintTable(std::ostream& out, const SceneResult& r);

// Writes through a temporary file in the same folder, so a failure leaves no half-written page.
void WriteDocs(const fs::path& dir, const std::vector<SceneResult>& results,
               const StudyOptions& options);

} // namespace cgfs::accuracy
