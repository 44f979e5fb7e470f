#pragma once
// The exact image's second stage: the decisions the double filter leaves open, made again
// in double-double with a proven error bound (docs/exact.md, "The staged decision").

#include "double_double.h"
#include "exact_stages.h"
#include "scene.h"

#include <vector>

namespace cgfs {

class ExactDoubleDouble {
  public:
    // The bound holds where ExactFilter::Applies(scene, Cw, Ch) is true.
    ExactDoubleDouble(const Scene& scene, int Cw, int Ch);

    // Decides what it can of the contenders of pixel (x, y): a sphere whose root is now
    // decided gets its s, one proven to offer none or to be farther than a decided root
    // drops out; the bounds are replaced by double-double ones (in the scale Cw Ch).
    void Refine(int x, int y, std::vector<Contender>& contenders) const;

  private:
    // The ray scaled by K = Cw Ch, so that each component is an exact product of two doubles.
    struct Ray {
        DoubleDouble Dx, Dy, Dz, a, K2;
        double abs_Dx, abs_Dy, abs_Dz, K, twice_K;
    };
    struct Sphere2 {
        double cx, cy, cz, abs_cx, abs_cy, abs_cz;
        DoubleDouble c, r2; // c = <C, C> - r^2 within 2^-104 |c|; r^2 exact
        double abs_c;
    };
    Ray RayOf(int x, int y) const;
    int Offer(const Sphere2& f, const Ray& ray) const;
    void Bound(const Sphere2& f, const Ray& ray, Contender& c) const;

    double Vw_, Vh_, d_;
    int Cw_, Ch_;
    std::vector<Sphere2> spheres_;
};

} // namespace cgfs
