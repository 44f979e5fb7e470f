#pragma once
// The filter's quantities with their proven error bounds (docs/exact.md, "The filter"), in any
// binary floating-point type T rounded to nearest: double for the image's filter, long double
// for the depth view's (exact/depth.cpp). Sphere and Ray hold T.

#include "chapter02_basic/exact/filter_constants.h"

#include <cmath>
#include <limits>

namespace cgfs::filter_terms {

// T's unit roundoff, round to nearest, and the lemma's eps(k) = (k + 1) u in T.
template <typename T> constexpr T Unit() {
    return std::numeric_limits<T>::epsilon() / 2;
}
template <typename T> constexpr T Eps(int k) {
    return (k + 1) * Unit<T>();
}

template <typename T> struct Bounded {
    T value, error; // |value - exact| <= error
};

// A value and M, the same tree on the leaves' absolute values: eps(k) M bounds its error
// (the lemma).
template <typename T> struct Term { T value, M; };

// The sign of v when |v - exact| <= error is certain to give the exact sign, else 0.
template <typename T> int CertainSign(T v, T error) {
    if (v > error)
        return 1;
    if (v < -error)
        return -1;
    return 0;
}

// beta = <C, D>, k = 7.
template <typename Sphere, typename Ray> auto BetaOf(const Sphere& f, const Ray& ray) {
    using T = decltype(ray.a);
    return Term<T>{(f.cx * ray.Dx + f.cy * ray.Dy) + f.cz * ray.Dz,
                   (f.abs_cx * ray.abs_Dx + f.abs_cy * ray.abs_Dy) + f.abs_cz * ray.abs_Dz};
}

// beta's sign, k = 7.
template <typename T> int SignBeta(const Term<T>& beta) {
    return CertainSign(beta.value, Eps<T>(filter_bounds::kBeta) * beta.M);
}

// f(1) = a - 2 beta + c, k = 11 (c is a leaf of depth 2).
template <typename Sphere, typename Ray, typename T>
int SignF1(const Sphere& f, const Ray& ray, const Term<T>& beta) {
    return CertainSign((ray.a - 2 * beta.value) + f.c,
                       Eps<T>(filter_bounds::kF1) * ((ray.a + 2 * beta.M) + f.abs_c));
}

// beta - a, k = 10: the vertex beta / a against t = 1.
template <typename Ray, typename T> int SignBetaMinusA(const Ray& ray, const Term<T>& beta) {
    return CertainSign(beta.value - ray.a, Eps<T>(filter_bounds::kBetaMinusA) * (beta.M + ray.a));
}

// disc = beta^2 - a c = a r^2 - |C x D|^2 (Lagrange's identity), k = 16.
template <typename Sphere, typename Ray> auto LagrangeDisc(const Sphere& f, const Ray& ray) {
    using T = decltype(ray.a);
    const T X = f.cy * ray.Dz - f.cz * ray.Dy,
            abs_X = f.abs_cy * ray.abs_Dz + f.abs_cz * ray.abs_Dy;
    const T Y = f.cz * ray.Dx - f.cx * ray.Dz,
            abs_Y = f.abs_cz * ray.abs_Dx + f.abs_cx * ray.abs_Dz;
    const T Z = f.cx * ray.Dy - f.cy * ray.Dx,
            abs_Z = f.abs_cx * ray.abs_Dy + f.abs_cy * ray.abs_Dx;
    const T ar2 = ray.a * f.r2;
    const T cross2 = (X * X + Y * Y) + Z * Z;
    const T abs_cross2 = (abs_X * abs_X + abs_Y * abs_Y) + abs_Z * abs_Z;
    return Bounded<T>{ar2 - cross2, Eps<T>(filter_bounds::kDisc) * (ar2 + abs_cross2)};
}

// disc = beta^2 - a c first (k = 16, cheap); Lagrange's form when that is too close.
template <typename Sphere, typename Ray, typename T>
int SignDisc(const Sphere& f, const Ray& ray, const Term<T>& beta) {
    const int sdisc =
        CertainSign(beta.value * beta.value - ray.a * f.c,
                    Eps<T>(filter_bounds::kDisc) * (beta.M * beta.M + ray.a * f.abs_c));
    if (sdisc != 0)
        return sdisc;
    const Bounded<T> disc = LagrangeDisc(f, ray);
    return CertainSign(disc.value, disc.error);
}

// N = beta + s sqrt(disc) and a bound on its error (docs/exact.md, "Comparing roots").
template <typename Sphere, typename Ray, typename T>
Bounded<T> NumeratorOf(const Sphere& f, const Ray& ray, const Term<T>& beta, int s) {
    const Bounded<T> disc = LagrangeDisc(f, ray);
    const T q = std::sqrt(std::fmax(disc.value, T(0)));
    // |sqrt(disc~) - sqrt(disc)| <= min(error / sqrt(disc~), sqrt(error)).
    const T sqrt_error = disc.value > disc.error ? disc.error / q : std::sqrt(disc.error);
    return {beta.value + s * q, (Eps<T>(filter_bounds::kBeta) * beta.M + sqrt_error) +
                                    3 * Unit<T>() * (std::fabs(beta.value) + q)};
}

} // namespace cgfs::filter_terms
