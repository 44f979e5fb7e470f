#pragma once
// What --probe X,Y prints of the pixel's square: each color's certified area, the predominant
// and average colors, and what one ray through its corner and its center give.

#include "chapter02_basic/exact/written_scene.h"
#include "chapter02_basic/variants/variant.h"

#include <ostream>

namespace cgfs {

void PrintSquareProbe(std::ostream& out, const WrittenScene& scene, int Cw, int Ch, int x, int y,
                      const Variant& variant);

} // namespace cgfs
