#pragma once
// Intervals of doubles that hold the true value of every operation on the values they hold:
// each end computed rounded to nearest, then moved one double outward, which covers the
// half-ulp rounding error of IEEE arithmetic (subnormals included). An end that overflows is
// infinite, and a test against it fails: the caller treats it as undecided.

#include <algorithm>
#include <cmath>
#include <limits>

namespace cgfs {

struct Interval {
    double lo = 0, hi = 0;

    static Interval Exactly(double v) { return {v, v}; }
    // A double that is the nearest double to a number (a decimal as the parser read it): the
    // number lies within half an ulp, so within the neighbours.
    static Interval Around(double v) {
        return {std::nextafter(v, -std::numeric_limits<double>::infinity()),
                std::nextafter(v, std::numeric_limits<double>::infinity())};
    }
    bool Positive() const { return lo > 0; }
    bool Negative() const { return hi < 0; }
};

namespace interval_detail {
// Below (above) every number within half an ulp of v: |v| 2^-52 is at least one ulp of v, and
// the smallest subnormal covers what is smaller; the subtraction's own rounding stays within
// the half ulp to spare. Faster than nextafter, and as safe. An infinite v stays infinite (or
// becomes NaN, which every test treats as undecided).
inline double Down(double v) {
    return v - (std::fabs(v) * 0x1p-52 + 0x1p-1074);
}
inline double Up(double v) {
    return v + (std::fabs(v) * 0x1p-52 + 0x1p-1074);
}
} // namespace interval_detail

inline Interval operator+(Interval a, Interval b) {
    return {interval_detail::Down(a.lo + b.lo), interval_detail::Up(a.hi + b.hi)};
}

inline Interval operator-(Interval a, Interval b) {
    return {interval_detail::Down(a.lo - b.hi), interval_detail::Up(a.hi - b.lo)};
}

inline Interval operator*(Interval a, Interval b) {
    const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
    return {interval_detail::Down(*std::min_element(p, p + 4)),
            interval_detail::Up(*std::max_element(p, p + 4))};
}

// x^2, which is never negative even when x holds 0.
inline Interval Square(Interval a) {
    const double l = a.lo * a.lo, h = a.hi * a.hi;
    if (a.lo <= 0 && a.hi >= 0)
        return {0, interval_detail::Up(std::max(l, h))};
    return {interval_detail::Down(std::min(l, h)), interval_detail::Up(std::max(l, h))};
}

// The square root of the part of a that is not negative (a.hi >= 0).
inline Interval Sqrt(Interval a) {
    return {a.lo > 0 ? interval_detail::Down(std::sqrt(a.lo)) : 0,
            interval_detail::Up(std::sqrt(a.hi))};
}

// a / b for b of one sign (b.lo > 0 or b.hi < 0).
inline Interval operator/(Interval a, Interval b) {
    const double q[4] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
    return {interval_detail::Down(*std::min_element(q, q + 4)),
            interval_detail::Up(*std::max_element(q, q + 4))};
}

// a's positive (negative) part, for a divisor whose sign is known: a.lo > 0 or a.hi < 0 is
// not always kept by rounding when a is a sum of values of that sign, but the true value is.
inline Interval Positive(Interval a) {
    return {std::max(a.lo, std::numeric_limits<double>::denorm_min()), a.hi};
}
inline Interval Negative(Interval a) {
    return {a.lo, std::min(a.hi, -std::numeric_limits<double>::denorm_min())};
}

} // namespace cgfs
