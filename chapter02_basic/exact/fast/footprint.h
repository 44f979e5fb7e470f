#pragma once
// Which pixels a sphere can cover at all: a box on the canvas holding every pixel whose ray
// meets the sphere at some t >= 1, proven in exact arithmetic (docs/fast_exact.md, "Which
// spheres can matter for a pixel"). Outside it the sphere offers TraceRay no root, so no test is
// needed.

#include <gmpxx.h>

#include <array>

namespace cgfs {

// A box of canvas coordinates, bounds included, its corners cut by bounds on x + y and
// x - y (an octagon; those bounds span the whole box when the pixels are not square); no
// pixel when x0 > x1 or y0 > y1.
struct Footprint {
    int x0 = 0, x1 = -1, y0 = 0, y1 = -1;
    int sum0 = 0, sum1 = -1, difference0 = 0, difference1 = -1; // x + y, x - y
    bool Empty() const { return x0 > x1 || y0 > y1 || sum0 > sum1 || difference0 > difference1; }
    // Might the box [xa, xb] x [ya, yb] hold a pixel of the footprint?
    bool Meets(int xa, int xb, int ya, int yb) const {
        return !Empty() && xa <= x1 && xb >= x0 && ya <= y1 && yb >= y0 && xa + ya <= sum1 &&
               xb + yb >= sum0 && xa - yb <= difference1 && xb - ya >= difference0;
    }
};

// The footprint of the sphere (center x, y, z, radius, as ExactNumbers holds it; a negative
// radius is taken as its magnitude, as the listings' r * r take it) on a
// Cw x Ch canvas for the viewport Vw x Vh at distance d > 0, clipped to the canvas. The
// whole canvas when nothing smaller is proven (a camera inside the sphere, a sphere
// reaching behind the camera, Vw or Vh not positive).
Footprint FootprintOf(const std::array<mpq_class, 4>& sphere, const mpq_class& Vw,
                      const mpq_class& Vh, const mpq_class& d, int Cw, int Ch);

} // namespace cgfs
