#pragma once

#include "chapter02_basic/scene.h"
#include "chapter02_basic/vec3.h"

#include <cmath>
#include <limits>
#include <utility>

namespace cgfs {

// Listing 2-5 (E9..E13): the two t where O + tD meets the sphere, or inf, inf.
// T, the scalar type: see render.h.
template <typename T = double>
std::pair<T, T> IntersectRaySphere(Vec3<T> O, Vec3<T> D, const Sphere& sphere) {
    const T inf = std::numeric_limits<T>::infinity();

    T r = T(sphere.radius);
    Vec3<T> CO = O - Vec3<T>(sphere.center);

    T a = dot(D, D);
    T b = 2 * dot(CO, D);
    T c = dot(CO, CO) - r * r;

    T discriminant = b * b - 4 * a * c;
    if (discriminant < 0) {
        return {inf, inf};
    }

    T t1 = (-b + std::sqrt(discriminant)) / (2 * a);
    T t2 = (-b - std::sqrt(discriminant)) / (2 * a);
    return {t1, t2};
}

} // namespace cgfs
