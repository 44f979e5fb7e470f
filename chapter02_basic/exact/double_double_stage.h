#pragma once
// The exact image's second stage: the decisions the double filter leaves open, made again
// in double-double with a proven error bound (docs/exact.md, "The staged decision").

#include "chapter02_basic/exact/double_double.h"
#include "chapter02_basic/exact/exact_numbers.h"
#include "chapter02_basic/exact/stages.h"
#include "chapter02_basic/scene.h"

#include <vector>

namespace cgfs {

class ExactDoubleDouble {
  public:
    // The numbers as written, each held as a pair within 2^-104 of it, its hi the scene's
    // double; the bound holds where ExactFilter's Applies() is true.
    ExactDoubleDouble(const Scene& scene, const ExactNumbers& numbers, int Cw, int Ch);
    // The scene's doubles as its numbers.
    ExactDoubleDouble(const Scene& scene, int Cw, int Ch);

    // Decides what it can of the contenders of pixel (x, y): a sphere whose root is now
    // decided gets its s, one proven to offer none or to be farther than a decided root
    // drops out; the bounds are replaced by double-double ones (in the scale Cw Ch).
    void Refine(int x, int y, std::vector<Contender>& contenders) const;

  private:
    // The ray scaled by K = Cw Ch, so that each component is an integer times a pair.
    struct Ray {
        DoubleDouble Dx, Dy, Dz, a, K2;
        double abs_Dx, abs_Dy, abs_Dz, K, twice_K;
    };
    struct Sphere2 {
        DoubleDouble cx, cy, cz;
        double abs_cx, abs_cy, abs_cz;
        DoubleDouble c, r2; // c = <C, C> - r^2 and r^2 from the exact numbers, each within
                            // 2^-104 of it
        double abs_c;
    };
    Ray RayOf(int x, int y) const;
    int Offer(const Sphere2& f, const Ray& ray) const;
    void Bound(const Sphere2& f, const Ray& ray, Contender& c) const;

    DoubleDouble Vw_, Vh_, d_;
    int Cw_, Ch_;
    std::vector<Sphere2> spheres_;
};

} // namespace cgfs
