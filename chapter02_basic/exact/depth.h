#pragma once
// The depth view's t under --precision exact (docs/views.md, "depth"): the root TraceRay
// keeps, rounded to a long double and then to a double, placed between two doubles (most
// often one) by long double arithmetic with the filter's bounds.

#include "chapter02_basic/exact/exact_numbers.h"

#include <optional>
#include <vector>

namespace cgfs {

template <typename T> struct DepthInterval { T low, high; };

class ExactDepth {
  public:
    ExactDepth(const ExactNumbers& numbers, int Cw, int Ch);

    // The bounds hold only when this is true: a long double wider than a double, rounding to
    // nearest, and the filter's magnitudes (ExactFilter::Applies).
    bool Applies() const { return applies_; }

    // Doubles low <= t <= high for canvas pixel (x, y) and sphere i's root
    // (beta + side sqrt(disc)) / a: t itself when they are equal; empty when the bounds
    // cannot place it.
    std::optional<DepthInterval<double>> Depth(int x, int y, int sphere, int side) const;

    // The root itself between two long doubles, low <= root <= high, from which Depth's come.
    std::optional<DepthInterval<long double>> Enclosure(int x, int y, int sphere, int side) const;

  private:
    struct Sphere {
        long double cx, cy, cz, abs_cx, abs_cy, abs_cz, r2, c, abs_c;
    };
    struct Ray {
        long double Dx, Dy, Dz, abs_Dx, abs_Dy, abs_Dz, a;
    };
    long double Vw_, Vh_, d_;
    int Cw_, Ch_;
    std::vector<Sphere> spheres_;
    bool applies_;
};

} // namespace cgfs
