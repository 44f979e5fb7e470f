#pragma once
// TraceRay's decisions made in GMP rationals, with no rounding anywhere
// (docs/exact.md, "The decision procedure").

#include "chapter02_basic/exact/decimal.h"
#include "chapter02_basic/exact/stages.h"
#include "chapter02_basic/exact/written_scene.h"
#include "chapter02_basic/scene.h"

#include <gmpxx.h>

#include <array>
#include <vector>

namespace cgfs {

// sign(p + sigma sqrt(A)) for A >= 0 and sigma in {-1, 0, 1}.
int SignPlusSqrt(const mpq_class& p, int sigma, const mpq_class& A);

// sign(p + sigma sqrt(A) + tau sqrt(B)) for A, B >= 0 and sigma, tau in {-1, 0, 1}.
int SignPlusTwoSqrts(const mpq_class& p, int sigma, const mpq_class& A, int tau,
                     const mpq_class& B);

// A root of a t^2 - 2 beta t + c = 0 as t = (beta + s sqrt(disc)) / a, disc = beta^2 - a c:
// s = +1 is Listing 2-4's t1, s = -1 its t2 (beta = -b/2, disc = (b^2 - 4ac)/4).
struct ExactRoot {
    mpq_class a, beta, disc;
    int s = 0;
};

// t rounded to the nearest long double (ties to even), for a root t > 0 (a > 0). Exact
// comparisons fix every bit of a guess made without cancellation; galloping and bisection
// bound them (about five, never more than about 180), counted in *comparisons if given.
long double RoundToLongDouble(const ExactRoot& root, int* comparisons = nullptr);

// A decimal's value: its significand times or over a power of ten, exactly.
mpq_class Rational(const Decimal& decimal);

// The double nearest to q, ties to even: what std::from_chars reads a decimal as.
double NearestDouble(const mpq_class& q);
// The long double nearest to q, ties to even (for a q whose magnitude a long double can hold).
long double NearestLongDouble(const mpq_class& q);

// The scene's numbers as exact rationals, in Scene's order (docs/exact.md, "The scene as
// written"): the decimals as written when there are any, else the doubles themselves.
struct ExactNumbers {
    mpq_class Vw, Vh, d;
    std::vector<std::array<mpq_class, 4>> spheres; // center x, y, z, then radius
};

// Throws std::invalid_argument as CheckExactScene does, and unless the decimals are those of
// the scene: one set per sphere, each decimal's nearest double the scene's.
ExactNumbers NumbersOf(const WrittenScene& written);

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

// Throws std::invalid_argument unless every number of the scene is finite and d > 0.
void CheckExactScene(const Scene& scene);

} // namespace cgfs
