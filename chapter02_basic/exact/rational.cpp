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

namespace {

// A whole number below 2^digits of T as a T, exactly, read 32 bits at a time (unsigned long
// may be narrower than the significand: 32 bits on Windows, 64 against a quad's 113): each
// partial value is a prefix of the number, so none rounds.
template <typename T> T WholeValue(const mpz_class& n) {
    T value = 0;
    const long bits = static_cast<long>(mpz_sizeinbase(n.get_mpz_t(), 2));
    for (long bit = (bits + 31) / 32 * 32 - 32; bit >= 0; bit -= 32) {
        const mpz_class chunk = (n >> static_cast<mp_bitcnt_t>(bit)) & 0xffffffffUL;
        value = value * T(4294967296.0) + static_cast<T>(chunk.get_ui());
    }
    return value;
}

} // namespace

template <typename T> T RoundRoot(const ExactRoot& root, int* comparisons) {
    constexpr int P = std::numeric_limits<T>::digits;
    static_assert(std::numeric_limits<T>::radix == 2);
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
    return std::ldexp(WholeValue<T>(kept), static_cast<int>(result_exponent));
}

template float RoundRoot<float>(const ExactRoot&, int*);
template double RoundRoot<double>(const ExactRoot&, int*);
template long double RoundRoot<long double>(const ExactRoot&, int*);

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

template <typename T> T NearestOf(const mpq_class& q) {
    constexpr int P = std::numeric_limits<T>::digits;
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
    const T magnitude = std::ldexp(WholeValue<T>(m), static_cast<int>(-k));
    return sgn(q) < 0 ? -magnitude : magnitude;
}

template double NearestOf<double>(const mpq_class&);
template long double NearestOf<long double>(const mpq_class&);

} // namespace cgfs
