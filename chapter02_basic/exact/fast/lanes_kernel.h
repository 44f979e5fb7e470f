#pragma once
// The body of TraceLanes for vectors of W doubles, included by one file per instruction set,
// each compiled for its own (exact/fast/lanes.cpp, exact/fast/lanes_avx2.cpp,
// exact/fast/lanes_avx512.cpp): GCC compiles a comparison of vectors wider than the registers it
// compiles for lane by lane.

#include "chapter02_basic/exact/fast/lanes.h"
#include "chapter02_basic/exact/filter_constants.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

namespace cgfs {

// The kernels of the other files, for TraceLanes to choose from (x86-64 only).
void TraceLanesAvx2(const FilterArrays& spheres, const int* candidates, int count,
                    const double (&Dx)[kLanes], const double (&Dy)[kLanes], double d,
                    int (&chosen)[kLanes]);
void TraceLanesAvx512(const FilterArrays& spheres, const int* candidates, int count,
                      const double (&Dx)[kLanes], const double (&Dy)[kLanes], double d,
                      int (&chosen)[kLanes]);

// The helpers below take and return vectors as wide as AVX-512's; they are inlined and never
// cross a library's boundary, so GCC's note that such an ABI differs does not apply.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace {

using namespace filter_bounds;

// W doubles and W lane masks (all ones or all zeros) in GCC's and Clang's vector extension,
// W as wide as the machine's registers: wider ones would compare lane by lane. Each lane
// rounds exactly as the scalar filter does.
template <int W> struct VectorsOf;
template <> struct VectorsOf<2> {
    typedef double V __attribute__((vector_size(16)));
    typedef std::int64_t M __attribute__((vector_size(16)));
};
template <> struct VectorsOf<4> {
    typedef double V __attribute__((vector_size(32)));
    typedef std::int64_t M __attribute__((vector_size(32)));
};
template <> struct VectorsOf<8> {
    typedef double V __attribute__((vector_size(64)));
    typedef std::int64_t M __attribute__((vector_size(64)));
};

template <int W> struct Lanes {
    using V = typename VectorsOf<W>::V;
    using M = typename VectorsOf<W>::M;

    // Inlined always, so that each is compiled for the kernel's own instruction set.
    [[gnu::always_inline]] static V Splat(double v) { return V{} + v; }
    [[gnu::always_inline]] static V Select(const M& m, const V& a, const V& b) {
        return (V)((m & (M)a) | (~m & (M)b));
    }
    // Clears the sign bit. (A mask made from Splat(-0.0) would not do: +0.0 + -0.0 is +0.0.)
    [[gnu::always_inline]] static V Abs(const V& v) {
        return (V)((M)v & (M{} + std::numeric_limits<std::int64_t>::max()));
    }
    // Folds the halves together, a few vector instructions rather than a loop over lanes.
    [[gnu::always_inline]] static bool Any(const M& m) {
        if constexpr (W == 2) {
            return (m[0] | m[1]) != 0;
        } else {
            typename Lanes<W / 2>::M low, high;
            std::memcpy(&low, &m, sizeof low);
            std::memcpy(&high, reinterpret_cast<const char*>(&m) + sizeof low, sizeof high);
            return Lanes<W / 2>::Any(low | high);
        }
    }
    [[gnu::always_inline]] static V Sqrt(const V& v) {
        V r;
        for (int i = 0; i < W; ++i)
            r[i] = __builtin_sqrt(v[i]);
        return r;
    }
};

// ExactFilter::Trace, line for line, on W lanes at a time, with "return kUndecided" become
// a lane mask that stays set and "continue" a lane that offers nothing; a lane's result is
// the scalar one.
template <int W>
[[gnu::always_inline]] inline void
Kernel(const FilterArrays& s, const int* candidates, int count, const double (&Dx_in)[kLanes],
       const double (&Dy_in)[kLanes], double d, int (&chosen)[kLanes]) {
    using L = Lanes<W>;
    using V = typename L::V;
    using M = typename L::M;
    for (int lane = 0; lane < kLanes; lane += W) {
        V Dx, Dy;
        for (int i = 0; i < W; ++i)
            Dx[i] = Dx_in[lane + i], Dy[i] = Dy_in[lane + i];
        const V Dz = L::Splat(d);
        const V abs_Dx = L::Abs(Dx), abs_Dy = L::Abs(Dy), abs_Dz = L::Abs(Dz);
        const V a = (Dx * Dx + Dy * Dy) + Dz * Dz; // k = 9; its own magnitude

        M undecided, have, best;
        // The sphere loop, twice at most: first without comparing roots, which settles every
        // lane no two spheres offer a root (TraceRay's choice there needs no comparison);
        // then, when some lane has two, with the comparisons, from the start.
        const auto spheres = [&](auto compare) {
            undecided = M{}, have = M{}, best = M{} - 1;
            M twice{};
            V best_N{}, best_N_error{};
            for (int n = 0; n < count; ++n) {
                const int i = candidates[n];
                const V cx = L::Splat(s.cx[i]), cy = L::Splat(s.cy[i]), cz = L::Splat(s.cz[i]);
                const V abs_cx = L::Splat(s.abs_cx[i]), abs_cy = L::Splat(s.abs_cy[i]),
                        abs_cz = L::Splat(s.abs_cz[i]);
                const V c = L::Splat(s.c[i]), abs_c = L::Splat(s.abs_c[i]);
                const V beta = (cx * Dx + cy * Dy) + cz * Dz; // k = 7
                const V abs_beta = (abs_cx * abs_Dx + abs_cy * abs_Dy) + abs_cz * abs_Dz;
                M f1_negative{}, asks_disc = ~M{};
                if (!s.beyond[i]) {
                    // f(1) = a - 2 beta + c, k = 11.
                    const V f1 = (a - 2 * beta) + c,
                            f1_error = eps(kF1) * ((a + 2 * abs_beta) + abs_c);
                    f1_negative = f1 < -f1_error;
                    const M f1_positive = f1 > f1_error;
                    undecided |= ~(f1_negative | f1_positive);
                    // Both roots on one side of t = 1: beyond it when the vertex beta / a is,
                    // k = 10.
                    const V beta_a = beta - a, beta_a_error = eps(kBetaMinusA) * (abs_beta + a);
                    const M beyond = beta_a > beta_a_error, before = beta_a < -beta_a_error;
                    undecided |= f1_positive & ~(beyond | before);
                    asks_disc = f1_positive & beyond;
                } // else every root is beyond t = 1 (FilterArrays::beyond): disc decides
                // disc = beta^2 - a c first (k = 16, cheap); Lagrange's form when too close.
                const V cheap = beta * beta - a * c,
                        cheap_error = eps(kDisc) * (abs_beta * abs_beta + a * abs_c);
                M disc_positive = cheap > cheap_error, disc_negative = cheap < -cheap_error;
                bool have_lagrange = false;
                V disc{}, disc_error{};
                const auto lagrange = [&] {
                    // disc = a r^2 - |C x D|^2 (Lagrange's identity), k = 16.
                    const V X = cy * Dz - cz * Dy, abs_X = abs_cy * abs_Dz + abs_cz * abs_Dy;
                    const V Y = cz * Dx - cx * Dz, abs_Y = abs_cz * abs_Dx + abs_cx * abs_Dz;
                    const V Z = cx * Dy - cy * Dx, abs_Z = abs_cx * abs_Dy + abs_cy * abs_Dx;
                    const V ar2 = a * L::Splat(s.r2[i]);
                    const V cross2 = (X * X + Y * Y) + Z * Z;
                    const V abs_cross2 = (abs_X * abs_X + abs_Y * abs_Y) + abs_Z * abs_Z;
                    disc = ar2 - cross2;
                    disc_error = eps(kDisc) * (ar2 + abs_cross2);
                    have_lagrange = true;
                };
                const M cheap_undecided = asks_disc & ~(disc_positive | disc_negative);
                if (L::Any(cheap_undecided)) {
                    lagrange();
                    disc_positive |= cheap_undecided & (disc > disc_error);
                    disc_negative |= cheap_undecided & (disc < -disc_error);
                }
                undecided |= asks_disc & ~(disc_positive | disc_negative);
                // s = +1 where f(1) < 0 (t2 < 1 < t1), s = -1 where both roots lie beyond 1.
                const M offers = (f1_negative | (asks_disc & disc_positive)) & ~undecided;
                if constexpr (!decltype(compare)::value) {
                    twice |= offers & have;
                    have |= offers;
                    best = (offers & i) | (~offers & best);
                } else {
                    if (!L::Any(offers))
                        continue;
                    // N = beta + s sqrt(disc) and its error bound (docs/exact.md, "Comparing
                    // roots").
                    if (!have_lagrange)
                        lagrange();
                    const V q = L::Sqrt(L::Select(disc > 0.0, disc, L::Splat(0.0)));
                    const V sqrt_error =
                        L::Select(disc > disc_error, disc_error / q, L::Sqrt(disc_error));
                    const V N = beta + L::Select(f1_negative, q, -q);
                    const V N_error =
                        (eps(kBeta) * abs_beta + sqrt_error) + 3 * u * (L::Abs(beta) + q);
                    // TraceRay's strict <: a later sphere must be certainly nearer to take a
                    // lane.
                    const V difference = N - best_N, error = (N_error + best_N_error) * K;
                    const M farther = difference > error, nearer = difference < -error;
                    undecided |= offers & have & ~(farther | nearer);
                    const M takes = offers & ~undecided & (~have | nearer);
                    best = (takes & i) | (~takes & best);
                    best_N = L::Select(takes, N, best_N);
                    best_N_error = L::Select(takes, N_error, best_N_error);
                    have |= takes;
                }
            }
            return L::Any(twice & ~undecided);
        };
        if (spheres(std::false_type{}))
            spheres(std::true_type{});
        for (int k = 0; k < W; ++k)
            chosen[lane + k] = undecided[k] ? ExactFilter::kUndecided : static_cast<int>(best[k]);
    }
}

} // namespace

} // namespace cgfs
