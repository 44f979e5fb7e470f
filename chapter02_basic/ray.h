#pragma once

#include "chapter02_basic/vec3.h"

namespace cgfs {

// E4, E5: the point P = O + tD of the ray through O with direction D = V - O.
template <typename T> Vec3<T> PointOnRay(Vec3<T> O, Vec3<T> D, T t) {
    return O + t * D;
}

} // namespace cgfs
