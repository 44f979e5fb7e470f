#include "chapter02_basic/exact/render_exact.h"

#include "chapter02_basic/exact/exact_scene.h"
#include "chapter02_basic/exact/filter.h"
#include "chapter02_basic/exact/rational.h"
#include "chapter02_basic/exact/staged_trace.h"
#include "chapter02_basic/parallel/render_parallel.h"

#include <algorithm>
#include <array>
#include <limits>
#include <vector>

namespace cgfs {

namespace {

Color ColorOf(const Scene& scene, int sphere) {
    return sphere < 0 ? scene.background_color
                      : scene.spheres[static_cast<std::size_t>(sphere)].color;
}

} // namespace

// Listing 2-2's loops and PutPixel, the columns shared among threads, one tracer each;
// the filter first, GMP only for what no stage decides.
void RenderExact(const WrittenScene& written, Canvas& canvas, ExactImageStats* stats,
                 const RenderControl& control) {
    Scene scene;
    const ExactNumbers numbers = NumbersWithoutRepeats(written, scene);
    const int Cw = canvas.Cw(), Ch = canvas.Ch();
    std::vector<ExactStagedTracer> tracers(static_cast<std::size_t>(std::max(1, control.threads)),
                                           ExactStagedTracer(scene, numbers, Cw, Ch));
    ForEachColumn(Cw, control, [&](int worker, int x) {
        ExactStagedTracer& tracer = tracers[static_cast<std::size_t>(worker)];
        for (int y = -Ch / 2; y < (Ch + 1) / 2; y++)
            canvas.PutPixel(x, y, ColorOf(scene, tracer.Trace(x, y)));
    });
    if (stats != nullptr) {
        *stats = {};
        for (const ExactStagedTracer& tracer : tracers) {
            stats->pixels += tracer.Stats().pixels;
            stats->pixels_settled_exactly += tracer.Stats().by_rationals;
            stats->by_filter += tracer.Stats().by_filter;
            stats->by_sifting += tracer.Stats().by_sifting;
            stats->by_double_double += tracer.Stats().by_double_double;
        }
    }
}

// Listing 2-2's loops and PutPixel, every pixel settled in GMP.
void RenderExactUnfiltered(const WrittenScene& written, Canvas& canvas) {
    const int Cw = canvas.Cw(), Ch = canvas.Ch();
    const ExactScene exact(NumbersOf(written), Cw, Ch);
    ForEachCanvasPixel(Cw, Ch, [&](int x, int y) {
        canvas.PutPixel(x, y, ColorOf(written.scene, exact.Trace(x, y)));
    });
}

ExactTrace TraceRayExact(const WrittenScene& written, int Cw, int Ch, int x, int y) {
    const ExactScene exact(NumbersOf(written), Cw, Ch);
    ExactRoot root;
    ExactTrace trace;
    trace.sphere = exact.Trace(x, y, &root);
    trace.t =
        trace.sphere < 0 ? std::numeric_limits<long double>::infinity() : RoundToLongDouble(root);
    trace.color = ColorOf(written.scene, trace.sphere);
    return trace;
}

} // namespace cgfs
