#pragma once
// The exact arithmetic under the exact image (docs/exact.md): signs of sums of square roots,
// roots rounded to a long double, a decimal's rational, a rational's nearest double.

#include "chapter02_basic/exact/decimal.h"

#include <gmpxx.h>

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

// t rounded to the nearest T (ties to even), for a root t > 0 (a > 0) and T float, double or
// long double of any width (its significand read from numeric_limits). Exact comparisons fix
// every bit of a guess made without cancellation; galloping and bisection bound them (about
// five, never more than about 180), counted in *comparisons if given.
template <typename T> T RoundRoot(const ExactRoot& root, int* comparisons = nullptr);
extern template float RoundRoot<float>(const ExactRoot&, int*);
extern template double RoundRoot<double>(const ExactRoot&, int*);
extern template long double RoundRoot<long double>(const ExactRoot&, int*);

// The view's and the probe's rounding: RoundRoot in long double.
inline long double RoundToLongDouble(const ExactRoot& root, int* comparisons = nullptr) {
    return RoundRoot<long double>(root, comparisons);
}

// A decimal's value: its significand times or over a power of ten, exactly.
mpq_class Rational(const Decimal& decimal);

// The double nearest to q, ties to even: what the scene parser (strtod) reads a decimal as.
double NearestDouble(const mpq_class& q);
// The T nearest to q, ties to even, for T double or long double of any width (for a q whose
// magnitude a normal T can hold).
template <typename T> T NearestOf(const mpq_class& q);
extern template double NearestOf<double>(const mpq_class&);
extern template long double NearestOf<long double>(const mpq_class&);
inline long double NearestLongDouble(const mpq_class& q) {
    return NearestOf<long double>(q);
}

} // namespace cgfs
