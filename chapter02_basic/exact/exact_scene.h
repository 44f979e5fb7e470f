#pragma once
// TraceRay's decisions made in GMP rationals, with no rounding anywhere
// (docs/exact.md, "The decision procedure").

#include "chapter02_basic/exact/exact_numbers.h"
#include "chapter02_basic/exact/rational.h"
#include "chapter02_basic/exact/stages.h"
#include "chapter02_basic/scene.h"

#include <gmpxx.h>

#include <vector>

namespace cgfs {

// The scene's numbers and the canvas's ray steps Vw / Cw, Vh / Ch as rationals.
class ExactScene {
  public:
    // Throws std::invalid_argument for d <= 0 (then a = 0 can happen) or a canvas smaller
    // than 1 x 1.
    ExactScene(const ExactNumbers& numbers, int Cw, int Ch);
    // The scene's doubles as its numbers; throws as NumbersOf does, too.
    ExactScene(const Scene& scene, int Cw, int Ch);

    // The sphere TraceRay truly chooses for canvas pixel (x, y), -1 for none,
    // and (when one is chosen) its nearest root with t >= t_min = 1.
    int Trace(int x, int y, ExactRoot* nearest = nullptr) const;

    // Sphere `sphere`'s nearest root with t >= t_min = 1 for pixel (x, y), as Trace finds it
    // when that sphere is chosen; false when the sphere offers none.
    bool RootOf(int x, int y, int sphere, ExactRoot* root) const;

    // The same among the contenders' spheres only (in scene order), the others left out:
    // the later stages' choice, once the earlier ones proved the others cannot be chosen.
    int Trace(int x, int y, const std::vector<Contender>& among) const;

  private:
    struct ExactSphere {
        mpq_class cx, cy, cz, c; // C and c = <C, C> - r^2 (E11 with CO = -C)
    };
    struct Pixel {
        mpq_class Dx, Dy, a; // the exact ray's D_x, D_y and a = <D, D>
    };
    Pixel PixelOf(int x, int y) const;
    void Consider(std::size_t i, const Pixel& p, int* chosen, ExactRoot* best) const;
    mpq_class Vw_over_Cw_, Vh_over_Ch_, d_;
    std::vector<ExactSphere> spheres_;
};

} // namespace cgfs
