#pragma once

#include "chapter02_basic/intersect_ray_sphere.h"
#include "chapter02_basic/scene.h"
#include "chapter02_basic/vec3.h"

#include <limits>
#include <utility>

namespace cgfs {

// The formula TraceRay solves Listing 2-5's quadratic with: the book's, as printed.
// arithmetic/intersect_ray_sphere_stable.h has StableQuadratic, with the same member.
struct BookQuadratic {
    template <typename T>
    static std::pair<T, T> IntersectRaySphere(Vec3<T> O, Vec3<T> D, const Sphere& sphere) {
        return cgfs::IntersectRaySphere(O, D, sphere);
    }
};

// Listing 2-4 (Table 2-1): the color of the nearest sphere hit with t in
// [t_min, t_max], or the background. T and Formula: see render.h.
template <typename T = double, typename Formula = BookQuadratic>
Color TraceRay(Vec3<T> O, Vec3<T> D, T t_min, T t_max, const Scene& scene) {
    T closest_t = std::numeric_limits<T>::infinity();
    const Sphere* closest_sphere = nullptr;
    for (const Sphere& sphere : scene.spheres) {
        auto [t1, t2] = Formula::IntersectRaySphere(O, D, sphere);
        if (t_min <= t1 && t1 <= t_max && t1 < closest_t) {
            closest_t = t1;
            closest_sphere = &sphere;
        }
        if (t_min <= t2 && t2 <= t_max && t2 < closest_t) {
            closest_t = t2;
            closest_sphere = &sphere;
        }
    }
    if (closest_sphere == nullptr) {
        return scene.background_color;
    }
    return closest_sphere->color;
}

} // namespace cgfs
