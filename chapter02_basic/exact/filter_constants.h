#pragma once
// The constants of the exact image's double filter (docs/exact.md, "The filter"), shared by
// its one-pixel form (exact/filter.cpp) and its eight-pixel form (exact/fast/lanes.cpp).

namespace cgfs::filter_bounds {

constexpr double u = 0x1p-53; // unit roundoff of double, round to nearest

// eps(k) = (k + 1) u bounds gamma_k = k u / (1 - k u) with room for rounding the bound.
constexpr double eps(int k) {
    return (k + 1) * u;
}

// The error budget K of comparing two bounded values (docs/exact.md, "Comparing roots").
constexpr double K = 1 + 0x1p-40;

// The depths k of the lemma (docs/exact.md, "The quantities"): each input is a leaf of
// depth 1, its double within u of its decimal; E1's D_x, D_y of depth 3.
constexpr int kBeta = 7, kF1 = 11, kBetaMinusA = 10, kDisc = 16; // and a: 9

} // namespace cgfs::filter_bounds
