#pragma once
// The magnitudes a floating-point type handles in the ray math without overflow or harmful
// underflow, for any canvas up to 16384 x 16384 (docs/precision.md, "Ranges").

#include <algorithm>
#include <cmath>
#include <limits>

namespace cgfs {

// Radii, Vw, Vh and d have |v| in [min, max]; a center coordinate is at most max in
// magnitude, since below min it is too small to matter against the other terms of every sum
// it enters.
struct MagnitudeRange {
    double min, max;
    bool Holds(double v) const { return v == 0 || (min <= std::abs(v) && std::abs(v) <= max); }
    bool HoldsCenter(double v) const { return std::abs(v) <= max; }
};

// The bounds that follow from T's limits: scale(b*b) >= min^4 / 2^26 must be normal and
// 32 max^4 <= T's largest: 24 max^4 bounds b*b, 4ac and both discriminants, and 32 leaves
// room for rounding up.
template <typename T> MagnitudeRange DerivedRange() {
    const long double lambda = std::numeric_limits<T>::min();
    const long double omega = std::numeric_limits<T>::max();
    return {double(std::sqrt(std::sqrt(lambda * 0x1p26L))),
            double(std::min<long double>(std::sqrt(std::sqrt(omega / 32)),
                                         std::numeric_limits<double>::max()))};
}

} // namespace cgfs
