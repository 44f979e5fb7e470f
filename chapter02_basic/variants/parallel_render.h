#pragma once
// Listing 2-2's loop body (CanvasToViewport, TraceRay, PutPixel) over bands of
// the canvas's rows on several threads; TEST_CASE("parallel render: Render's
// image for every thread count") keeps its image equal to Render's.

#include "canvas.h"
#include "canvas_to_viewport.h"
#include "render_control.h"
#include "trace_ray.h"

#include <functional>
#include <limits>

namespace cgfs {

// Calls task(worker, i) once for every i in [0, count) on control.threads workers (worker is
// 0..threads-1), each taking the indices of its own contiguous share in order and then helping
// the others from the far end of theirs; on this thread alone, as worker 0, when there is one
// thread or one index, and no progress to report. Reports progress and honors cancel between tasks.
// An exception in a worker, or a thread that cannot start (as std::bad_alloc), is rethrown here.
void ForEachIndex(int count, const RenderControl& control,
                  const std::function<void(int worker, int i)>& task);

// ForEachIndex over the x of Listing 2-2's outer loop, in bands of adjacent columns.
void ForEachColumn(int Cw, const RenderControl& control,
                   const std::function<void(int worker, int x)>& column);

// ForEachIndex over the y of Listing 2-2's inner loop, in bands of adjacent rows.
void ForEachRow(int Ch, const RenderControl& control,
                const std::function<void(int worker, int y)>& row);

// Listing 2-2's loop body for row y of the canvas, x from left to right: the same pixels
// in the order the canvas stores them. Its constants are its own locals (through a closure,
// each store of a pixel's bytes would make the compiler load them again).
template <typename T, auto Intersect> void RenderRow(const Scene& scene, Canvas& canvas, int y) {
    const int Cw = canvas.Cw(), Ch = canvas.Ch();
    const T inf = std::numeric_limits<T>::infinity();

    Vec3<T> O(0, 0, 0);
    for (int x = -Cw / 2; x < (Cw + 1) / 2; x++) {
        Vec3<T> D = CanvasToViewport<T>(x, y, Cw, Ch, scene);
        Color color = TraceRay<T, Intersect>(O, D, T(1), inf, scene);
        canvas.PutPixel(x, y, color);
    }
}

// Listing 2-2's loops over bands of rows on several threads: the same pixels as Render's.
template <typename T = double, auto Intersect = IntersectRaySphere<T>>
void RenderParallel(const Scene& scene, Canvas& canvas, const RenderControl& control) {
    ForEachRow(canvas.Ch(), control,
               [&scene, &canvas](int, int y) { RenderRow<T, Intersect>(scene, canvas, y); });
}

} // namespace cgfs
