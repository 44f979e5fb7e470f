#pragma once
// Listing 2-2's loop body (CanvasToViewport, TraceRay, PutPixel) over the
// canvas's columns on several threads; TEST_CASE("parallel render: Render's
// image for every thread count") keeps its image equal to Render's.

#include "canvas.h"
#include "canvas_to_viewport.h"
#include "render_control.h"
#include "trace_ray.h"

#include <functional>
#include <limits>

namespace cgfs {

// Calls task(worker, i) once for every i in [0, count), shared out one at a time among
// control.threads workers (worker is 0..threads-1); on this thread alone when there is one
// and no progress to report. Reports progress and honors cancel between tasks. An exception
// in a worker, or a thread that cannot start (as std::bad_alloc), is rethrown here.
void ForEachIndex(int count, const RenderControl& control,
                  const std::function<void(int worker, int i)>& task);

// ForEachIndex over the x of Listing 2-2's outer loop.
void ForEachColumn(int Cw, const RenderControl& control,
                   const std::function<void(int worker, int x)>& column);

// Listing 2-2's inner loop and body for each column: the same pixels as Render's.
template <typename T = double, auto Intersect = IntersectRaySphere<T>>
void RenderParallel(const Scene& scene, Canvas& canvas, const RenderControl& control) {
    const int Cw = canvas.Cw(), Ch = canvas.Ch();
    const T inf = std::numeric_limits<T>::infinity();

    Vec3<T> O(0, 0, 0);
    ForEachColumn(Cw, control, [&](int, int x) {
        for (int y = -Ch / 2; y < (Ch + 1) / 2; y++) {
            Vec3<T> D = CanvasToViewport<T>(x, y, Cw, Ch, scene);
            Color color = TraceRay<T, Intersect>(O, D, T(1), inf, scene);
            canvas.PutPixel(x, y, color);
        }
    });
}

} // namespace cgfs
