#pragma once
// Renders on several threads: Listing 2-2 over bands of the canvas's columns, and
// the scheduler that the exact image and the views share.

#include "chapter02_basic/parallel/render_control.h"
#include "chapter02_basic/render.h"
#include "common/canvas.h"

#include <functional>
#include <string>

namespace cgfs {

// How many of the threads a render asked for exist, and if fewer, the system's reason.
struct ThreadsStarted {
    int count;
    std::string reason;
};

// Starts the threads that renders of `wanted` threads use, if they are not running yet, and
// says how many run. A render asking for more than can start runs on those that did (on the
// calling thread alone when none did); the program calls this first to say so.
ThreadsStarted StartThreads(int wanted);

// Calls task(worker, i) once for every i in [0, count) on control.threads workers (worker is
// 0..threads-1), each taking the indices of its own contiguous share in order and then helping
// the others from the far end of theirs; on this thread alone, as worker 0, when there is one
// thread or one index, and no progress to report. Reports progress and honors cancel between tasks.
// An exception in a worker is rethrown here.
void ForEachIndex(int count, const RenderControl& control,
                  const std::function<void(int worker, int i)>& task);

// ForEachIndex over bands of `width` adjacent x of Listing 2-2's outer loop, left to right.
void ForEachColumnBand(int Cw, const RenderControl& control,
                       const std::function<void(int worker, Columns band)>& band, int width = 32);

// How many columns a band of Listing 2-2 takes: 32 (two threads seldom write one cache line
// of a row), fewer on a heavy scene, so that a band takes a few tens of milliseconds at most
// and a cancel between bands acts at once.
int BandWidth(const Scene& scene, int Ch);

// ForEachColumnBand, one x at a time; cancel is honored between columns.
void ForEachColumn(int Cw, const RenderControl& control,
                   const std::function<void(int worker, int x)>& column);

// Listing 2-2 itself (render.h) on control's threads: each band of adjacent columns is one
// call of Render that paints only that band, so the image is Render's for every thread count.
template <typename T = double, typename Formula = BookQuadratic>
void RenderParallel(const Scene& scene, Canvas& canvas, const RenderControl& control) {
    ForEachColumnBand(
        canvas.Cw(), control,
        [&scene, &canvas](int, Columns band) { Render<T, Formula>(scene, canvas, band); },
        BandWidth(scene, canvas.Ch()));
}

} // namespace cgfs
