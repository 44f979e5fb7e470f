#pragma once
// The page's conclusions and the price of a better image, written from the measurements.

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

// What a better image than the book's costs, scene by scene: double/stable and exact
// against double/book.
void PriceOfBetterImages(std::ostream& md, const std::vector<SceneResult>& results);

// What each variant costs, where it breaks, which to use when: sentences from the numbers.
void Conclusions(std::ostream& md, const std::vector<SceneResult>& results);

} // namespace cgfs::accuracy
