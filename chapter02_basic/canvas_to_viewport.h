#pragma once

#include "chapter02_basic/scene.h"
#include "chapter02_basic/vec3.h"

namespace cgfs {

// Listing 2-3 (E1, E2, E3): canvas pixel (x, y) to its point on the viewport.
// T, the scalar type: see render.h.
template <typename T = double>
Vec3<T> CanvasToViewport(int x, int y, int Cw, int Ch, const Scene& scene) {
    const T Vw = T(scene.Vw), Vh = T(scene.Vh), d = T(scene.d);
    return Vec3<T>(x * Vw / Cw, y * Vh / Ch, d);
}

} // namespace cgfs
