#pragma once
// A pixel's square filled by rays through points inside it, each traced by Listing 2-4 in the
// variant's arithmetic: the ray through the center, or N x N rays through the centers of the
// square's N x N sub-squares, their colors averaged.

#include "chapter02_basic/scene.h"
#include "chapter02_basic/trace_ray.h"
#include "chapter02_basic/vec3.h"
#include "common/color.h"

#include <limits>

namespace cgfs {

// E1..E3 for any point (px, py) of the canvas's plane: Listing 2-3 gives this point for
// integer (x, y), the corner of pixel (x, y)'s square [x, x + 1] x [y, y + 1].
template <typename T>
Vec3<T> CanvasPointToViewport(T px, T py, int Cw, int Ch, const Scene& scene) {
    const T Vw = T(scene.Vw), Vh = T(scene.Vh), d = T(scene.d);
    return Vec3<T>(px * Vw / Cw, py * Vh / Ch, d);
}

// Pixel (x, y)'s square through n x n rays at (x + (2i + 1) / 2n, y + (2j + 1) / 2n); each
// channel the mean of theirs, rounded to nearest (halves up). n = 1 is the center's ray.
template <typename T, typename Formula>
Color SampledColor(int x, int y, int n, int Cw, int Ch, const Scene& scene) {
    const Vec3<T> O(0, 0, 0);
    const T inf = std::numeric_limits<T>::infinity();
    unsigned r = 0, g = 0, b = 0;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            const T px = T(x) + T(2 * i + 1) / T(2 * n), py = T(y) + T(2 * j + 1) / T(2 * n);
            const Color c = TraceRay<T, Formula>(O, CanvasPointToViewport<T>(px, py, Cw, Ch, scene),
                                                 T(1), inf, scene);
            r += c.r, g += c.g, b += c.b;
        }
    const unsigned count = static_cast<unsigned>(n * n), half = count / 2;
    const auto mean = [&](unsigned sum) { return static_cast<std::uint8_t>((sum + half) / count); };
    return Color{mean(r), mean(g), mean(b)};
}

} // namespace cgfs
