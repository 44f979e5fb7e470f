#pragma once
// --probe X,Y: every value the chapter computes for one canvas pixel.

#include "scene.h"
#include "variant.h"

#include <iosfwd>

namespace cgfs {

// Prints the probe of canvas pixel (x, y) (the book's centered coordinates)
// of a Cw x Ch canvas, computed with the variant's arithmetic.
void PrintProbe(std::ostream& out, const Scene& scene, int Cw, int Ch, int x, int y,
                const Variant& variant);

} // namespace cgfs
