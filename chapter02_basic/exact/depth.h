#pragma once
// The depth view's t under --precision exact (docs/views.md, "depth"): the root TraceRay
// keeps, rounded to a long double and then to a double, placed between two doubles (most
// often one) by arithmetic in a wide type W with the filter's bounds. W is long double in
// the view, whatever its width (53, 64 or 113 significand bits); the tests also run it on
// double.

#include "chapter02_basic/exact/exact_numbers.h"

#include <optional>
#include <vector>

namespace cgfs {

template <typename T> struct DepthInterval { T low, high; };

template <typename W> class ExactDepthIn {
  public:
    ExactDepthIn(const ExactNumbers& numbers, int Cw, int Ch);

    // The bounds hold only when this is true: W rounding to nearest with its full precision,
    // and the filter's magnitudes (ExactFilter::Applies).
    bool Applies() const { return applies_; }

    // Doubles low <= t <= high for canvas pixel (x, y) and sphere i's root
    // (beta + side sqrt(disc)) / a: t itself when they are equal; empty when the bounds
    // cannot place it.
    std::optional<DepthInterval<double>> Depth(int x, int y, int sphere, int side) const;

    // The root itself between two W, low <= root <= high, from which Depth's come.
    std::optional<DepthInterval<W>> Enclosure(int x, int y, int sphere, int side) const;

  private:
    struct Sphere {
        W cx, cy, cz, abs_cx, abs_cy, abs_cz, r2, c, abs_c;
    };
    struct Ray {
        W Dx, Dy, Dz, abs_Dx, abs_Dy, abs_Dz, a;
    };
    W Vw_, Vh_, d_;
    int Cw_, Ch_;
    std::vector<Sphere> spheres_;
    bool applies_;
};

extern template class ExactDepthIn<double>;
extern template class ExactDepthIn<long double>;

using ExactDepth = ExactDepthIn<long double>;

} // namespace cgfs
