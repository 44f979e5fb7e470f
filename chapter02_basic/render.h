#pragma once

#include "chapter02_basic/canvas_to_viewport.h"
#include "chapter02_basic/trace_ray.h"
#include "common/canvas.h"

#include <limits>

namespace cgfs {

// Listing 2-2: one ray from the camera through every canvas pixel. The loops run over
// [-floor(C/2), ceil(C/2)), so odd sizes paint every pixel once. Every render of the
// program runs these lines; on several threads, each thread paints its band of `columns`.
// T is the scalar type, Formula the quadratic's formula (docs/chapter02.md, "Departures
// from the printed text").
template <typename T = double, typename Formula = BookQuadratic>
void Render(const Scene& scene, Canvas& canvas, Columns columns = {}) {
    const int Cw = canvas.Cw(), Ch = canvas.Ch();
    const T inf = std::numeric_limits<T>::infinity();

    Vec3<T> O(0, 0, 0);
    for (int x = -Cw / 2; x < (Cw + 1) / 2; x++) {
        if (!columns.Hold(x))
            continue;
        for (int y = -Ch / 2; y < (Ch + 1) / 2; y++) {
            Vec3<T> D = CanvasToViewport<T>(x, y, Cw, Ch, scene);
            Color color = TraceRay<T, Formula>(O, D, T(1), inf, scene);
            canvas.PutPixel(x, y, color);
        }
    }
}

} // namespace cgfs
