#include "exact_render.h"

#include "exact_filter.h"
#include "exact_rational.h"

#include <array>
#include <limits>
#include <set>

namespace cgfs {

namespace {

Color ColorOf(const Scene& scene, int sphere) {
    return sphere < 0 ? scene.background_color
                      : scene.spheres[static_cast<std::size_t>(sphere)].color;
}

// A sphere with the center and radius of an earlier one never wins Listing 2-4's
// strict <, yet ties with it on every pixel, and ties go to GMP: leave it out.
Scene WithoutRepeatedSpheres(const Scene& scene) {
    Scene kept = scene;
    kept.spheres.clear();
    std::set<std::array<double, 4>> seen;
    for (const Sphere& s : scene.spheres)
        if (seen.insert({s.center.x, s.center.y, s.center.z, s.radius}).second)
            kept.spheres.push_back(s);
    return kept;
}

} // namespace

// Listing 2-2's loops and PutPixel, as in render.h; the filter first, GMP when it cannot decide.
void RenderExact(const Scene& all_spheres, Canvas& canvas, ExactStats* stats) {
    const Scene scene = WithoutRepeatedSpheres(all_spheres);
    const int Cw = canvas.Cw(), Ch = canvas.Ch();
    const ExactScene exact(scene, Cw, Ch);
    const bool filtered = ExactFilter::Applies(scene, Cw, Ch);
    const ExactFilter filter(scene, Cw, Ch);
    std::uint64_t pixels = 0, settled_exactly = 0;
    for (int x = -Cw / 2; x < (Cw + 1) / 2; x++) {
        for (int y = -Ch / 2; y < (Ch + 1) / 2; y++) {
            int sphere = filtered ? filter.Trace(x, y) : ExactFilter::kUndecided;
            if (sphere == ExactFilter::kUndecided) {
                sphere = exact.Trace(x, y);
                ++settled_exactly;
            }
            ++pixels;
            canvas.PutPixel(x, y, ColorOf(scene, sphere));
        }
    }
    if (stats != nullptr)
        *stats = {pixels, settled_exactly};
}

// Listing 2-2's loops and PutPixel, as in render.h.
void RenderExactUnfiltered(const Scene& scene, Canvas& canvas) {
    const int Cw = canvas.Cw(), Ch = canvas.Ch();
    const ExactScene exact(scene, Cw, Ch);
    for (int x = -Cw / 2; x < (Cw + 1) / 2; x++)
        for (int y = -Ch / 2; y < (Ch + 1) / 2; y++)
            canvas.PutPixel(x, y, ColorOf(scene, exact.Trace(x, y)));
}

ExactTrace TraceRayExact(const Scene& scene, int Cw, int Ch, int x, int y) {
    const ExactScene exact(scene, Cw, Ch);
    ExactRoot root;
    ExactTrace trace;
    trace.sphere = exact.Trace(x, y, &root);
    trace.t =
        trace.sphere < 0 ? std::numeric_limits<long double>::infinity() : RoundToLongDouble(root);
    trace.color = ColorOf(scene, trace.sphere);
    return trace;
}

} // namespace cgfs
