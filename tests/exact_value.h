#pragma once
// A float, double or long double as a GMP rational, exactly, whatever the width of long
// double's significand: 53 bits (macOS, Windows), 64 (x87) or 113 (a quad, arm64 Linux).

#include <gmpxx.h>

#include <cmath>
#include <limits>

// The significand is read 32 bits at a time, so that no integer type need be as wide as it.
template <typename T> mpq_class ExactValue(T v) {
    static_assert(std::numeric_limits<T>::radix == 2);
    if (v == 0)
        return 0;
    int e = 0;
    long double m = std::frexp(std::fabs(static_cast<long double>(v)), &e); // [1/2, 1)
    mpz_class significand = 0;
    int bits = 0;
    while (m != 0) { // each step moves 32 bits, exactly, from m to the integer
        m = std::ldexp(m, 32);
        const long double chunk = std::floor(m);
        significand = (significand << 32) + static_cast<unsigned long>(chunk);
        m -= chunk;
        bits += 32;
    }
    mpq_class q(significand);
    if (e - bits >= 0)
        mpq_mul_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(e - bits));
    else
        mpq_div_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(bits - e));
    return v < 0 ? mpq_class(-q) : q;
}

// Whether the last bit of a normal number's significand is 0 (a tie rounds to such a one).
template <typename T> bool SignificandEven(T v) {
    int e = 0;
    const T whole = std::ldexp(std::frexp(std::fabs(v), &e), std::numeric_limits<T>::digits);
    return std::fmod(whole, T(2)) == 0;
}
