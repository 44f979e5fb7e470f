#include "exact_rational.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace cgfs {

namespace {

int Sign(const mpq_class& q) {
    return sgn(q);
}

// 2^k as a rational, k of either sign.
mpq_class Pow2(long k) {
    mpq_class q(1);
    if (k >= 0)
        mpq_mul_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(k));
    else
        mpq_div_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(-k));
    return q;
}

} // namespace

int SignPlusSqrt(const mpq_class& p, int u, const mpq_class& A) {
    const int sp = Sign(p);
    if (u == 0 || Sign(A) == 0)
        return sp;
    if (sp == 0 || sp == u)
        return u;
    // Opposite signs: the larger magnitude wins, compared by squaring both.
    return sp * Sign(p * p - A);
}

int SignPlusTwoSqrts(const mpq_class& p, int u, const mpq_class& A, int v, const mpq_class& B) {
    if (u == 0 || Sign(A) == 0)
        return SignPlusSqrt(p, v, B);
    if (v == 0 || Sign(B) == 0)
        return SignPlusSqrt(p, u, A);
    // w = u sqrt(A) + v sqrt(B): its sign, then p + w as in SignPlusSqrt.
    const int sw = u == v ? u : u * Sign(A - B);
    const int sp = Sign(p);
    if (sp == 0)
        return sw;
    if (sw == 0 || sw == sp)
        return sp;
    // sign(p + w) = sp * sign(p^2 - w^2), w^2 = A + B + 2uv sqrt(AB).
    return sp * SignPlusSqrt(p * p - A - B, -u * v, 4 * A * B);
}

long double RoundToLongDouble(const ExactRoot& root) {
    constexpr int P = std::numeric_limits<long double>::digits;
    static_assert(std::numeric_limits<long double>::radix == 2);
    static_assert(P <= std::numeric_limits<unsigned long>::digits);
    const mp_bitcnt_t precision = 2 * P + 64;

    // A close guess from GMP's floats; the exact comparisons below make it exact.
    mpf_class t =
        (mpf_class(root.beta, precision) + root.s * sqrt(mpf_class(root.disc, precision))) /
        mpf_class(root.a, precision);
    long e = 0;
    mpf_get_d_2exp(&e, t.get_mpf_t()); // t in [2^(e-1), 2^e)

    // m = floor(t 2^k) with exactly P + 2 bits: P kept, one to round, one more.
    long k = P + 2 - e;
    mpz_class m;
    auto sign_of_t2k_minus = [&](const mpz_class& n) { // sign(t 2^k - n), a > 0
        return SignPlusSqrt(root.beta * Pow2(k) - n * root.a, root.s, root.disc * Pow2(2 * k));
    };
    for (;;) {
        mpf_class y = t;
        if (k >= 0)
            mpf_mul_2exp(y.get_mpf_t(), t.get_mpf_t(), static_cast<mp_bitcnt_t>(k));
        else
            mpf_div_2exp(y.get_mpf_t(), t.get_mpf_t(), static_cast<mp_bitcnt_t>(-k));
        m = mpz_class(y);
        while (sign_of_t2k_minus(m) < 0)
            --m;
        while (sign_of_t2k_minus(m + 1) >= 0)
            ++m;
        const std::size_t bits = mpz_sizeinbase(m.get_mpz_t(), 2);
        if (bits == static_cast<std::size_t>(P + 2))
            break;
        k += bits < static_cast<std::size_t>(P + 2) ? 1 : -1;
    }
    const bool exact = sign_of_t2k_minus(m) == 0;
    const bool round_bit = mpz_tstbit(m.get_mpz_t(), 1);
    const bool sticky = mpz_tstbit(m.get_mpz_t(), 0) || !exact;
    mpz_class kept = m >> 2;
    if (round_bit && (sticky || mpz_odd_p(kept.get_mpz_t())))
        ++kept;
    long exponent = 2 - k;
    if (mpz_sizeinbase(kept.get_mpz_t(), 2) > static_cast<std::size_t>(P)) {
        kept >>= 1; // rounded up to 2^P, which is even
        ++exponent;
    }
    return std::ldexp(static_cast<long double>(kept.get_ui()), static_cast<int>(exponent));
}

void CheckExactScene(const Scene& scene) {
    auto finite = [](double v, const char* what) {
        if (!std::isfinite(v))
            throw std::invalid_argument(std::string("the exact image needs finite numbers; ") +
                                        what + " is " + std::to_string(v));
    };
    finite(scene.Vw, "the viewport width");
    finite(scene.Vh, "the viewport height");
    finite(scene.d, "projection_plane_d");
    for (const Sphere& sphere : scene.spheres) {
        finite(sphere.center.x, "a sphere's center x");
        finite(sphere.center.y, "a sphere's center y");
        finite(sphere.center.z, "a sphere's center z");
        finite(sphere.radius, "a sphere's radius");
    }
    if (!(scene.d > 0))
        throw std::invalid_argument("the exact image needs projection_plane_d > 0");
}

ExactScene::ExactScene(const Scene& scene, int Cw, int Ch) {
    CheckExactScene(scene);
    if (Cw < 1 || Ch < 1)
        throw std::invalid_argument("canvas size must be at least 1 x 1");
    Vw_over_Cw_ = mpq_class(scene.Vw) / Cw;
    Vh_over_Ch_ = mpq_class(scene.Vh) / Ch;
    d_ = scene.d;
    for (const Sphere& sphere : scene.spheres) {
        ExactSphere s{sphere.center.x, sphere.center.y, sphere.center.z, 0};
        const mpq_class r(sphere.radius);
        s.c = s.cx * s.cx + s.cy * s.cy + s.cz * s.cz - r * r;
        spheres_.push_back(std::move(s));
    }
}

int ExactScene::Trace(int x, int y, ExactRoot* nearest) const {
    // E1..E3 exactly; O = 0, so CO = -C and b = -2 <C, D> (beta = <C, D>).
    const mpq_class Dx = x * Vw_over_Cw_, Dy = y * Vh_over_Ch_;
    const mpq_class a = Dx * Dx + Dy * Dy + d_ * d_;

    int chosen = -1;
    ExactRoot best;
    mpq_class beta, f1, disc;
    for (std::size_t i = 0; i < spheres_.size(); ++i) {
        const ExactSphere& sphere = spheres_[i];
        beta = sphere.cx * Dx + sphere.cy * Dy + sphere.cz * d_;
        // f(1) = a - 2 beta + c, the quadratic at t_min: < 0 puts 1 between the roots.
        f1 = a - 2 * beta + sphere.c;
        const int sf1 = Sign(f1);
        const int sbeta_a = Sign(beta - a); // the vertex beta / a against t_min
        disc = beta * beta - a * sphere.c;
        int s = 0; // which root is this sphere's nearest with t >= 1
        if (sf1 < 0)
            s = +1;
        else if (sf1 == 0)
            s = sbeta_a >= 0 ? -1 : +1; // t = 1 is a root: t2 when beta >= a, else t1
        else if (sbeta_a > 0 && Sign(disc) >= 0)
            s = -1;
        if (s == 0)
            continue;
        // TraceRay's strict <: a later sphere wins only when strictly nearer.
        if (chosen >= 0 && SignPlusTwoSqrts(beta - best.beta, s, disc, -best.s, best.disc) >= 0)
            continue;
        chosen = static_cast<int>(i);
        best.beta = beta;
        best.disc = disc;
        best.s = s;
    }
    if (nearest != nullptr && chosen >= 0) {
        best.a = a;
        *nearest = std::move(best);
    }
    return chosen;
}

} // namespace cgfs
