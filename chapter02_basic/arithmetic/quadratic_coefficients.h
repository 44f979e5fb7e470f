#pragma once

#include "chapter02_basic/scene.h"
#include "chapter02_basic/vec3.h"

namespace cgfs {

// E9, E11: CO = O - C and the coefficients of a t^2 + b t + c = 0, for the probe and the variants.
template <typename T> struct RaySphereQuadratic {
    Vec3<T> CO;
    T a, b, c;
};

// Listing 2-5's r, CO, a, b, c, copied: "book in double: Listing 2-5 bit for bit" checks them.
template <typename T>
RaySphereQuadratic<T> QuadraticCoefficients(Vec3<T> O, Vec3<T> D, const Sphere& sphere) {
    const T r = T(sphere.radius);
    const Vec3<T> CO = O - Vec3<T>(sphere.center);
    return {CO, dot(D, D), 2 * dot(CO, D), dot(CO, CO) - r * r};
}

} // namespace cgfs
