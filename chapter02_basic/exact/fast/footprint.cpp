#include "chapter02_basic/exact/fast/footprint.h"

#include <algorithm>
#include <cmath>

namespace cgfs {

namespace {

// The canvas coordinates i of one axis whose ray has D_i = i V / C, inclusive.
struct Span {
    int lo, hi;
};

int Clamped(const mpz_class& i, const Span& canvas) {
    if (cmp(i, canvas.lo) < 0)
        return canvas.lo - 1;
    if (cmp(i, canvas.hi) > 0)
        return canvas.hi + 1;
    return static_cast<int>(i.get_si());
}

// The slab bound: a hit P = t D with t >= 1 has P_z = t d in [cz - r, cz + r], so t lies in
// [t_lo, t_hi], and D_i = P_i / t with P_i in [ci - r, ci + r]; the extremes of that ratio.
Span SlabSpan(const mpq_class& ci, const mpq_class& r, const mpq_class& t_lo, const mpq_class& t_hi,
              const mpq_class& V, int C, const Span& canvas) {
    const mpq_class top = ci + r, bottom = ci - r;
    const mpq_class D_max = sgn(top) >= 0 ? top / t_lo : top / t_hi;
    const mpq_class D_min = sgn(bottom) <= 0 ? bottom / t_lo : bottom / t_hi;
    // i V / C <= D_max  <=>  i <= D_max C / V, for V > 0.
    const mpq_class hi = D_max * C / V, lo = D_min * C / V;
    mpz_class hi_i, lo_i;
    mpz_fdiv_q(hi_i.get_mpz_t(), hi.get_num_mpz_t(), hi.get_den_mpz_t());
    mpz_cdiv_q(lo_i.get_mpz_t(), lo.get_num_mpz_t(), lo.get_den_mpz_t());
    return {std::max(Clamped(lo_i, canvas), canvas.lo), std::min(Clamped(hi_i, canvas), canvas.hi)};
}

// The tangent bound, for cz^2 > r^2: a hit P at t > 0 lies in the plane w . (x, y) = k z
// with k = w . (D_x, D_y) / d, for w = (1, 0), (0, 1), (1, 1) or (1, -1), and that plane meets
// the ball only if q(k) = (w . c - k cz)^2 - r^2 (|w|^2 + k^2) <= 0. q opens upward, so
// q(k) > 0 at a k beyond the vertex holds for every k farther out.
class TangentBound {
  public:
    // wc = w . (cx, cy), w2 = |w|^2; pixel i has k(i) = i step.
    TangentBound(const mpq_class& wc, const mpq_class& cz, const mpq_class& r, int w2,
                 const mpq_class& step) {
        const mpq_class A = cz * cz - r * r, B = wc * cz, E = wc * wc - w2 * r * r;
        // In integers over one positive denominator L, and k = i p / q with q > 0: the signs
        // below times L q or L q^2, with no rational's gcd to pay.
        mpz_class L;
        mpz_lcm(L.get_mpz_t(), A.get_den_mpz_t(), B.get_den_mpz_t());
        mpz_lcm(L.get_mpz_t(), L.get_mpz_t(), E.get_den_mpz_t());
        a_ = A.get_num() * (L / A.get_den());
        b_ = B.get_num() * (L / B.get_den());
        e_ = E.get_num() * (L / E.get_den());
        p_ = step.get_num();
        q_ = step.get_den();
    }

    // Is every k(i) with i >= j (side +1) or i <= j (side -1) outside the ball?
    bool Excludes(int j, int side) const {
        const mpz_class jp = j * p_;
        // (A k - B) L q and q(k) L q^2 = (A k^2 - 2 B k + E) L q^2.
        const mpz_class from_vertex = a_ * jp - b_ * q_;
        return sgn(from_vertex) == side && sgn((a_ * jp - 2 * b_ * q_) * jp + e_ * q_ * q_) > 0;
    }

  private:
    mpz_class a_, b_, e_, p_, q_;
};

// Narrows the span to the tangent bound where exact checks prove it, starting from the
// double estimate of the tangents; the span stays as it is where they do not.
Span Narrowed(Span span, const mpq_class& wc, int w2, const mpq_class& cz, const mpq_class& r,
              const mpq_class& step) {
    if (!(cz * cz > r * r) || span.lo > span.hi)
        return span;
    const TangentBound bound(wc, cz, r, w2, step);
    // k = (B +- r sqrt((w . c)^2 + |w|^2 (cz^2 - r^2))) / A, in steps i = k / step.
    const double wcd = wc.get_d(), czd = cz.get_d(), rd = r.get_d();
    const double A = czd * czd - rd * rd;
    const double root = rd * std::sqrt(wcd * wcd + w2 * A);
    const double scale = 1 / (step.get_d() * A);
    const double estimates[2] = {(wcd * czd - root) * scale, (wcd * czd + root) * scale};
    for (int side : {-1, +1}) {
        const double e = estimates[side > 0 ? 1 : 0];
        if (!std::isfinite(e))
            continue;
        const double clamped = std::clamp(e, span.lo - 2.0, span.hi + 2.0);
        int edge = static_cast<int>(side > 0 ? std::floor(clamped) : std::ceil(clamped));
        // Two tries: the estimate, then one step out, for an estimate rounded the wrong way.
        for (int attempt = 0; attempt < 2; ++attempt, edge += side) {
            if (side > 0 ? edge >= span.hi : edge <= span.lo)
                break; // no narrower than it is
            if (bound.Excludes(edge + side, side)) {
                (side > 0 ? span.hi : span.lo) = edge;
                break;
            }
        }
    }
    return span;
}

} // namespace

Footprint FootprintOf(const std::array<mpq_class, 4>& sphere, const mpq_class& Vw,
                      const mpq_class& Vh, const mpq_class& d, int Cw, int Ch) {
    const Span columns{-(Cw / 2), (Cw + 1) / 2 - 1}, rows{-(Ch / 2), (Ch + 1) / 2 - 1};
    const mpq_class& cz = sphere[2];
    const mpq_class r = abs(sphere[3]); // the listings use r * r only
    // Every point at t >= 1 has z >= d: a sphere below z = d is never hit.
    const mpq_class t_hi = (cz + r) / d;
    const mpq_class lowest = (cz - r) / d;
    const mpq_class t_lo = lowest > 1 ? lowest : mpq_class(1);
    if (t_lo > t_hi)
        return {};
    Span x = columns, y = rows;
    if (sgn(Vw) > 0)
        x = Narrowed(SlabSpan(sphere[0], r, t_lo, t_hi, Vw, Cw, columns), sphere[0], 1, cz, r,
                     Vw / (Cw * d));
    if (sgn(Vh) > 0)
        y = Narrowed(SlabSpan(sphere[1], r, t_lo, t_hi, Vh, Ch, rows), sphere[1], 1, cz, r,
                     Vh / (Ch * d));
    Footprint f{x.lo, x.hi, y.lo, y.hi, x.lo + y.lo, x.hi + y.hi, x.lo - y.hi, x.hi - y.lo};
    // Square pixels (Vw / Cw = Vh / Ch): D_x + D_y = (x + y) Vw / Cw, and likewise x - y.
    if (sgn(Vw) > 0 && Vw * Ch == Vh * Cw && !f.Empty()) {
        const mpq_class step = Vw / (Cw * d);
        const Span sum = Narrowed({f.sum0, f.sum1}, sphere[0] + sphere[1], 2, cz, r, step);
        const Span difference =
            Narrowed({f.difference0, f.difference1}, sphere[0] - sphere[1], 2, cz, r, step);
        f.sum0 = sum.lo, f.sum1 = sum.hi;
        f.difference0 = difference.lo, f.difference1 = difference.hi;
    }
    return f;
}

} // namespace cgfs
