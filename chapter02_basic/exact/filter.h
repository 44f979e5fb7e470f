#pragma once
// The floating-point filter of the exact image: each of TraceRay's decisions
// in double with a proven error bound, or "undecided" (docs/exact.md, "The filter").

#include "chapter02_basic/exact/exact_numbers.h"
#include "chapter02_basic/exact/stages.h"
#include "chapter02_basic/scene.h"

#include <vector>

namespace cgfs {

class ExactFilter {
  public:
    // The scene's doubles, each its number rounded to nearest (NumbersOf checks that), and
    // its numbers, exact: the bound covers both the inputs' rounding and the arithmetic's.
    ExactFilter(const Scene& scene, const ExactNumbers& numbers, int Cw, int Ch);
    // The scene's doubles as its numbers.
    ExactFilter(const Scene& scene, int Cw, int Ch);

    // The filter's bound holds only when this is true (magnitudes, canvas size, rounding
    // mode); otherwise every pixel must be settled exactly. The second stage's as well.
    bool Applies() const { return applies_; }
    static bool Applies(const Scene& scene, int Cw, int Ch);

    static constexpr int kUndecided = -2;
    // The sphere TraceRay truly chooses for canvas pixel (x, y), -1 for none,
    // or kUndecided when some decision is too close to call in double; and in `side` the
    // root it keeps, (beta + side sqrt(disc)) / a.
    int Trace(int x, int y, int* side = nullptr) const;

    // Every decision the filter can make for pixel (x, y), sphere by sphere: the spheres that
    // may still be chosen, in scene order, each with its root when decided and bounds on
    // N = beta + s sqrt(disc) (unscaled); none proven farther than a decided root is kept.
    void Sift(int x, int y, std::vector<Contender>& contenders) const;

    // For the views (docs/views.md): the signs, for pixel (x, y) and each sphere in scene
    // order, of E11's disc = beta^2 - a c, of beta, of beta - a and of f(1) = a - 2 beta + c;
    // each 0 when too close to call in double (an exact 0 is always too close).
    struct Signs {
        int disc, beta, beta_minus_a, f1;
    };
    void SignsOf(int x, int y, std::vector<Signs>& signs) const;

    // What the filter computes once per sphere, since the camera is at the origin.
    struct FilterSphere {
        double cx, cy, cz, abs_cx, abs_cy, abs_cz;
        double r2;       // r * r, of the rounded r
        double c, abs_c; // the exact <C, C> - r^2 rounded toward 0, and |c|
    };
    const std::vector<FilterSphere>& Spheres() const { return spheres_; }

  private:
    struct Ray {
        double Dx, Dy, Dz, abs_Dx, abs_Dy, abs_Dz, a;
    };
    Ray RayOf(int x, int y) const;
    double Vw_, Vh_, d_;
    int Cw_, Ch_;
    std::vector<FilterSphere> spheres_;
    bool applies_;
};

} // namespace cgfs
