#include "chapter02_basic/exact/rational.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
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

int SignPlusSqrt(const mpq_class& p, int sigma, const mpq_class& A) {
    const int sp = Sign(p);
    if (sigma == 0 || Sign(A) == 0)
        return sp;
    if (sp == 0 || sp == sigma)
        return sigma;
    // Opposite signs: the larger magnitude wins, compared by squaring both.
    return sp * Sign(p * p - A);
}

int SignPlusTwoSqrts(const mpq_class& p, int sigma, const mpq_class& A, int tau,
                     const mpq_class& B) {
    if (sigma == 0 || Sign(A) == 0)
        return SignPlusSqrt(p, tau, B);
    if (tau == 0 || Sign(B) == 0)
        return SignPlusSqrt(p, sigma, A);
    // w = sigma sqrt(A) + tau sqrt(B): its sign, then p + w as in SignPlusSqrt.
    const int sw = sigma == tau ? sigma : sigma * Sign(A - B);
    const int sp = Sign(p);
    if (sp == 0)
        return sw;
    if (sw == 0 || sw == sp)
        return sp;
    // sign(p + w) = sp * sign(p^2 - w^2), w^2 = A + B + 2 sigma tau sqrt(AB).
    return sp * SignPlusSqrt(p * p - A - B, -sigma * tau, 4 * A * B);
}

namespace {

// t = (beta + s sqrt(disc)) / a to about `bits` bits, for any root t > 0: where beta and
// s sqrt(disc) have opposite signs, the conjugate c / (beta - s sqrt(disc)), c = (beta^2 -
// disc) / a, adds two numbers of one sign, so no digit is lost to cancellation.
mpf_class CloseGuess(const ExactRoot& root, mp_bitcnt_t bits) {
    const mpf_class sqrt_disc(sqrt(mpf_class(root.disc, bits)), bits);
    const mpf_class beta(root.beta, bits);
    if (sgn(root.beta) * root.s >= 0)
        return mpf_class((beta + root.s * sqrt_disc) / mpf_class(root.a, bits), bits);
    const mpq_class c = (root.beta * root.beta - root.disc) / root.a;
    return mpf_class(mpf_class(c, bits) / (beta - root.s * sqrt_disc), bits);
}

// The largest n in [lo, hi] with at_least(n), for at_least true at lo and monotone
// (true up to the answer, false above). Gallops from the guess g, then bisects: at most
// about 2 log2(hi - lo) + 2 calls, whatever the guess.
template <typename AtLeast>
mpz_class LargestAtLeast(mpz_class lo, mpz_class hi, mpz_class g, AtLeast&& at_least) {
    g = g < lo ? lo : g > hi ? hi : g;
    mpz_class step = 1;
    if (at_least(g)) {
        lo = g; // then search up: the answer is in [g, hi]
        while (lo < hi) {
            const mpz_class next = lo + step > hi ? hi : mpz_class(lo + step);
            if (!at_least(next)) {
                hi = next - 1;
                break;
            }
            lo = next;
            step *= 2;
        }
    } else {
        hi = g - 1; // search down: the answer is in [lo, g - 1]
        while (lo < hi) {
            const mpz_class next = hi - step < lo ? lo : mpz_class(hi - step);
            if (at_least(next)) {
                lo = next;
                break;
            }
            hi = next - 1;
            step *= 2;
        }
    }
    while (lo < hi) { // at_least(lo), and the answer is at most hi
        const mpz_class mid = (lo + hi + 1) / 2;
        if (at_least(mid))
            lo = mid;
        else
            hi = mid - 1;
    }
    return lo;
}

} // namespace

long double RoundToLongDouble(const ExactRoot& root, int* comparisons) {
    constexpr int P = std::numeric_limits<long double>::digits;
    static_assert(std::numeric_limits<long double>::radix == 2);
    static_assert(P <= std::numeric_limits<unsigned long>::digits);
    int count = 0;
    // sign(t 2^k - n) = sign((beta 2^k - n a) + s sqrt(disc 4^k)), as a > 0: exact.
    auto sign_t2k_minus = [&](long k, const mpz_class& n) {
        ++count;
        return SignPlusSqrt(root.beta * Pow2(k) - n * root.a, root.s, root.disc * Pow2(2 * k));
    };

    // A guess without cancellation (128 bits), then exact comparisons settle every bit of it.
    const mpf_class guess = CloseGuess(root, 128);
    long e = 1;
    if (sgn(guess) > 0)
        mpf_get_d_2exp(&e, guess.get_mpf_t()); // guess in [2^(e-1), 2^e)

    // The exponent: the largest j with t >= 2^(j-1), so that t is in [2^(j-1), 2^j).
    const long span = 1L << 20; // far beyond any exponent a scene's doubles can make
    const long exponent = LargestAtLeast(e - span, e + span, e, [&](const mpz_class& j) {
                              return sign_t2k_minus(1 - j.get_si(), 1) >= 0;
                          }).get_si();

    // m = floor(t 2^k) with exactly P + 2 bits: P kept, one to round, one more.
    const long k = P + 2 - exponent;
    mpf_class scaled = guess;
    if (k >= 0)
        mpf_mul_2exp(scaled.get_mpf_t(), guess.get_mpf_t(), static_cast<mp_bitcnt_t>(k));
    else
        mpf_div_2exp(scaled.get_mpf_t(), guess.get_mpf_t(), static_cast<mp_bitcnt_t>(-k));
    const mpz_class low = mpz_class(1) << (P + 1), high = (mpz_class(1) << (P + 2)) - 1;
    const mpz_class m = LargestAtLeast(low, high, mpz_class(scaled), [&](const mpz_class& n) {
        return sign_t2k_minus(k, n) >= 0;
    });

    const bool exact = sign_t2k_minus(k, m) == 0;
    if (comparisons != nullptr)
        *comparisons = count;
    const bool round_bit = mpz_tstbit(m.get_mpz_t(), 1);
    const bool sticky = mpz_tstbit(m.get_mpz_t(), 0) || !exact;
    mpz_class kept = m >> 2;
    if (round_bit && (sticky || mpz_odd_p(kept.get_mpz_t())))
        ++kept;
    long result_exponent = 2 - k;
    if (mpz_sizeinbase(kept.get_mpz_t(), 2) > static_cast<std::size_t>(P)) {
        kept >>= 1; // rounded up to 2^P, which is even
        ++result_exponent;
    }
    return std::ldexp(static_cast<long double>(kept.get_ui()), static_cast<int>(result_exponent));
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

mpq_class Rational(const Decimal& decimal) {
    if (decimal.significand.empty())
        return 0;
    mpz_class power;
    mpz_ui_pow_ui(power.get_mpz_t(), 10, static_cast<unsigned long>(std::labs(decimal.exponent)));
    const mpz_class significand(decimal.significand, 10);
    mpq_class q =
        decimal.exponent >= 0 ? mpq_class(significand * power) : mpq_class(significand, power);
    q.canonicalize();
    return decimal.negative ? mpq_class(-q) : q;
}

double NearestDouble(const mpq_class& q) {
    const double toward_zero = q.get_d(); // GMP truncates
    if (q == toward_zero)
        return toward_zero;
    const double away =
        std::nextafter(toward_zero, sgn(q) * std::numeric_limits<double>::infinity());
    if (!std::isfinite(away))
        return away;
    const int nearer = sgn(mpq_class(abs(q - toward_zero) - abs(away - q)));
    if (nearer != 0)
        return nearer < 0 ? toward_zero : away;
    // A tie: the even significand, whose last bit is 0.
    int e = 0;
    const double m = std::frexp(toward_zero, &e);
    return std::fmod(std::ldexp(m, 53), 2) == 0 ? toward_zero : away;
}

long double NearestLongDouble(const mpq_class& q) {
    constexpr int P = std::numeric_limits<long double>::digits;
    static_assert(P <= std::numeric_limits<unsigned long>::digits);
    if (sgn(q) == 0)
        return 0;
    const mpz_class n = abs(q.get_num()), d = q.get_den();
    // m = floor(|q| 2^k) with exactly P bits, and what is left over, r / d in [0, 1).
    long k = P - static_cast<long>(mpz_sizeinbase(n.get_mpz_t(), 2)) +
             static_cast<long>(mpz_sizeinbase(d.get_mpz_t(), 2));
    mpz_class m, r;
    for (;;) {
        const mpz_class scaled_n = k >= 0 ? mpz_class(n << k) : n,
                        scaled_d = k >= 0 ? d : mpz_class(d << -k);
        mpz_fdiv_qr(m.get_mpz_t(), r.get_mpz_t(), scaled_n.get_mpz_t(), scaled_d.get_mpz_t());
        if (mpz_sizeinbase(m.get_mpz_t(), 2) > static_cast<std::size_t>(P))
            --k;
        else if (mpz_sizeinbase(m.get_mpz_t(), 2) < static_cast<std::size_t>(P))
            ++k;
        else {
            const int half = cmp(mpz_class(2 * r), scaled_d); // the rest against one half
            if (half > 0 || (half == 0 && mpz_odd_p(m.get_mpz_t())))
                ++m;
            break;
        }
    }
    if (mpz_sizeinbase(m.get_mpz_t(), 2) > static_cast<std::size_t>(P)) // rounded up to 2^P
        m >>= 1, --k;
    const long double magnitude =
        std::ldexp(static_cast<long double>(mpz_get_ui(m.get_mpz_t())), static_cast<int>(-k));
    return sgn(q) < 0 ? -magnitude : magnitude;
}

namespace {

// A decimal too large or too small for any finite nonzero double, or of too many digits to
// hold: none is the decimal of a scene double, so its rational need not be made.
bool BeyondDoubles(const Decimal& decimal) {
    const long digits = static_cast<long>(decimal.significand.size());
    return !decimal.significand.empty() &&
           (digits + decimal.exponent > 330 || digits + decimal.exponent < -345 ||
            digits > (1L << 24));
}

// The written value, after checking that the scene's double is its nearest.
mpq_class Written(const Decimal& decimal, double v, const std::string& what) {
    if (!BeyondDoubles(decimal)) {
        mpq_class q = Rational(decimal);
        if (NearestDouble(q) == v)
            return q;
    }
    char shortest[32];
    const auto end = std::to_chars(shortest, shortest + sizeof shortest, v).ptr;
    throw std::invalid_argument("the scene's decimals are not its numbers: " + what + " " +
                                std::string(shortest, end) + " is not its decimal rounded");
}

} // namespace

ExactNumbers NumbersOf(const WrittenScene& written) {
    const Scene& scene = written.scene;
    const SceneDecimals* decimals = written.decimals ? &*written.decimals : nullptr;
    CheckExactScene(scene);
    if (decimals != nullptr && decimals->spheres.size() != scene.spheres.size())
        throw std::invalid_argument("the scene's decimals are not its numbers: " +
                                    std::to_string(decimals->spheres.size()) + " spheres, not " +
                                    std::to_string(scene.spheres.size()));
    const auto number = [&](double v, const Decimal* written, const std::string& what) {
        return written != nullptr ? Written(*written, v, what) : mpq_class(v);
    };
    ExactNumbers numbers{number(scene.Vw, decimals ? &decimals->Vw : nullptr, "viewport_size Vw"),
                         number(scene.Vh, decimals ? &decimals->Vh : nullptr, "viewport_size Vh"),
                         number(scene.d, decimals ? &decimals->d : nullptr, "projection_plane_d"),
                         {}};
    static const char* const kNames[4] = {" center x", " center y", " center z", " radius"};
    for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
        const Sphere& s = scene.spheres[i];
        const double values[4] = {s.center.x, s.center.y, s.center.z, s.radius};
        std::array<mpq_class, 4> sphere;
        for (std::size_t k = 0; k < 4; ++k)
            sphere[k] = number(values[k], decimals ? &decimals->spheres[i][k] : nullptr,
                               "sphere " + std::to_string(i) + kNames[k]);
        numbers.spheres.push_back(std::move(sphere));
    }
    return numbers;
}

ExactScene::ExactScene(const ExactNumbers& numbers, int Cw, int Ch) {
    if (!(sgn(numbers.d) > 0))
        throw std::invalid_argument("the exact image needs projection_plane_d > 0");
    if (Cw < 1 || Ch < 1)
        throw std::invalid_argument("canvas size must be at least 1 x 1");
    Vw_over_Cw_ = numbers.Vw / Cw;
    Vh_over_Ch_ = numbers.Vh / Ch;
    d_ = numbers.d;
    for (const std::array<mpq_class, 4>& sphere : numbers.spheres) {
        ExactSphere s{sphere[0], sphere[1], sphere[2], 0};
        const mpq_class& r = sphere[3];
        s.c = s.cx * s.cx + s.cy * s.cy + s.cz * s.cz - r * r;
        spheres_.push_back(std::move(s));
    }
}

ExactScene::ExactScene(const Scene& scene, int Cw, int Ch) : ExactScene(NumbersOf(scene), Cw, Ch) {}

ExactScene::Pixel ExactScene::PixelOf(int x, int y) const {
    // E1..E3 exactly; O = 0, so CO = -C and b = -2 <C, D> (beta = <C, D>).
    Pixel p{x * Vw_over_Cw_, y * Vh_over_Ch_, 0};
    p.a = p.Dx * p.Dx + p.Dy * p.Dy + d_ * d_;
    return p;
}

// Listing 2-4's loop body for one sphere: it replaces *chosen when strictly nearer.
void ExactScene::Consider(std::size_t i, const Pixel& p, int* chosen, ExactRoot* best) const {
    const ExactSphere& sphere = spheres_[i];
    const mpq_class beta = sphere.cx * p.Dx + sphere.cy * p.Dy + sphere.cz * d_;
    // f(1) = a - 2 beta + c, the quadratic at t_min: < 0 puts 1 between the roots.
    const int sf1 = Sign(p.a - 2 * beta + sphere.c);
    const int sbeta_a = Sign(beta - p.a); // the vertex beta / a against t_min
    mpq_class disc = beta * beta - p.a * sphere.c;
    // Listing 2-4's t_min <= t in rationals; exact/filter.cpp and exact/double_double_stage.cpp
    // decide it again with error bounds, kept equal by "exact: filtered equals unfiltered ...".
    int s = 0; // which root is this sphere's nearest with t >= 1
    if (sf1 < 0)
        s = +1;
    else if (sf1 == 0)
        s = sbeta_a >= 0 ? -1 : +1; // t = 1 is a root: t2 when beta >= a, else t1
    else if (sbeta_a > 0 && Sign(disc) >= 0)
        s = -1;
    if (s == 0)
        return;
    // TraceRay's strict <: a later sphere wins only when strictly nearer.
    if (*chosen >= 0 && SignPlusTwoSqrts(beta - best->beta, s, disc, -best->s, best->disc) >= 0)
        return;
    *chosen = static_cast<int>(i);
    best->beta = beta;
    best->disc = std::move(disc);
    best->s = s;
}

int ExactScene::Trace(int x, int y, ExactRoot* nearest) const {
    const Pixel p = PixelOf(x, y);
    int chosen = -1;
    ExactRoot best;
    for (std::size_t i = 0; i < spheres_.size(); ++i)
        Consider(i, p, &chosen, &best);
    if (nearest != nullptr && chosen >= 0) {
        best.a = p.a;
        *nearest = std::move(best);
    }
    return chosen;
}

int ExactScene::Trace(int x, int y, const std::vector<Contender>& among) const {
    const Pixel p = PixelOf(x, y);
    int chosen = -1;
    ExactRoot best;
    for (const Contender& c : among)
        Consider(static_cast<std::size_t>(c.sphere), p, &chosen, &best);
    return chosen;
}

} // namespace cgfs
