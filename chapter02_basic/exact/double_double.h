#pragma once
// Double-double numbers hi + lo: about 106 bits from pairs of doubles, for the exact
// image's second stage (docs/exact.md, "The staged decision"). Each operation below is
// proven in that section to stay within u_o = 2^-102 of the exact result of its operands
// (relative for products, relative to |x| + |y| for sums), while nothing overflows or
// underflows; the stage's range check makes sure of that.

#include <cfloat>
#include <limits>

static_assert(std::numeric_limits<double>::is_iec559);
static_assert(FLT_EVAL_METHOD == 0, "double expressions must be evaluated in double");
#if defined(__FAST_MATH__)
#error "double-double arithmetic needs IEEE arithmetic: build without -ffast-math"
#endif

namespace cgfs {

// hi + lo with hi = fl(hi + lo), so |lo| <= 2^-53 |hi| ("normalized").
struct DoubleDouble {
    double hi = 0, lo = 0;
};

// a + b = s.hi + s.lo exactly (Knuth's TwoSum), for any a and b.
inline DoubleDouble TwoSum(double a, double b) {
    const double s = a + b;
    const double bb = s - a;
    const double e = (a - (s - bb)) + (b - bb);
    return {s, e};
}

// a + b = s.hi + s.lo exactly (Dekker's Fast2Sum), when |a| >= |b|.
inline DoubleDouble FastTwoSum(double a, double b) {
    const double s = a + b;
    return {s, b - (s - a)};
}

// a * b = p.hi + p.lo exactly (Dekker's product with Veltkamp's split, no fused multiply-add),
// when |a|, |b| < 2^995 and the product's low part does not underflow.
inline DoubleDouble TwoProd(double a, double b) {
    constexpr double split = 134217729.0; // 2^27 + 1
    const double ca = split * a, cb = split * b;
    const double ah = ca - (ca - a), al = a - ah;
    const double bh = cb - (cb - b), bl = b - bh;
    const double p = a * b;
    const double e = (((ah * bh - p) + ah * bl) + al * bh) + al * bl;
    return {p, e};
}

// x + y within 3.001 u^2 (|x| + |y|), u = 2^-53.
inline DoubleDouble Add(DoubleDouble x, DoubleDouble y) {
    const DoubleDouble s = TwoSum(x.hi, y.hi);
    const double w = s.lo + (x.lo + y.lo);
    return TwoSum(s.hi, w);
}

inline DoubleDouble Neg(DoubleDouble x) {
    return {-x.hi, -x.lo};
}

inline DoubleDouble Sub(DoubleDouble x, DoubleDouble y) {
    return Add(x, Neg(y));
}

// x * b within 3.001 u^2 |x b|.
inline DoubleDouble Mul(DoubleDouble x, double b) {
    const DoubleDouble p = TwoProd(x.hi, b);
    return FastTwoSum(p.hi, p.lo + x.lo * b);
}

// x * y within 8.01 u^2 |x y| (x.lo * y.lo, below u^2 |x y|, is left out).
inline DoubleDouble Mul(DoubleDouble x, DoubleDouble y) {
    const DoubleDouble p = TwoProd(x.hi, y.hi);
    return FastTwoSum(p.hi, p.lo + (x.hi * y.lo + x.lo * y.hi));
}

// x < y, exactly: a normalized pair compares as its hi, then its lo (rounding is monotone).
inline bool Less(DoubleDouble x, DoubleDouble y) {
    return x.hi < y.hi || (x.hi == y.hi && x.lo < y.lo);
}

} // namespace cgfs
