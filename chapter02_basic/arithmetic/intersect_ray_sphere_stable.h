#pragma once
// --quadratic stable: Listing 2-5's roots without cancellation (docs/precision.md).

#include "chapter02_basic/arithmetic/quadratic_coefficients.h"
#include "chapter02_basic/scene.h"
#include "chapter02_basic/vec3.h"

#include <cmath>
#include <limits>
#include <utility>

namespace cgfs {

// E13's b^2 - 4ac in the geometric form of Haines et al. (Ray Tracing Gems, ch. 7):
// 4a (r^2 - |l|^2), l from the sphere's center to the ray's closest point, so that
// nothing of size b^2 is ever subtracted.
template <typename T>
T StableDiscriminant(const RaySphereQuadratic<T>& abc, Vec3<T> D, const Sphere& sphere) {
    const T r = T(sphere.radius);
    const T t_closest = -abc.b / (2 * abc.a); // the ray's point nearest the center
    const Vec3<T> l = abc.CO + t_closest * D; // O + t_closest D - C
    return 4 * abc.a * (r * r - dot(l, l));
}

// E13's roots as q/a and c/q, q = -(b + sign(b) sqrt(disc)) / 2: both add numbers of
// one sign. Returned as Listing 2-5 returns them, t1 the larger.
template <typename T> std::pair<T, T> StableRoots(T a, T b, T c, T discriminant) {
    const T q = -(b + std::copysign(std::sqrt(discriminant), b)) / 2;
    if (q == 0) {
        return {0, 0}; // b = 0 and disc = 0: c = 0 too, the double root t = 0
    }
    if (std::signbit(b)) {
        return {q / a, c / q};
    }
    return {c / q, q / a};
}

// Listing 2-5's contract (inf, inf on a miss) with the stable discriminant and roots.
template <typename T = double>
std::pair<T, T> IntersectRaySphereStable(Vec3<T> O, Vec3<T> D, const Sphere& sphere) {
    const T inf = std::numeric_limits<T>::infinity();

    const RaySphereQuadratic<T> abc = QuadraticCoefficients(O, D, sphere);
    const T discriminant = StableDiscriminant(abc, D, sphere);
    if (discriminant < 0) {
        return {inf, inf};
    }
    return StableRoots(abc.a, abc.b, abc.c, discriminant);
}

// --quadratic stable as TraceRay calls it: Formula::IntersectRaySphere (trace_ray.h).
struct StableQuadratic {
    template <typename T>
    static std::pair<T, T> IntersectRaySphere(Vec3<T> O, Vec3<T> D, const Sphere& sphere) {
        return IntersectRaySphereStable(O, D, sphere);
    }
};

} // namespace cgfs
