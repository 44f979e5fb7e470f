#pragma once
// The exact image, fast (docs/fast_exact.md): the same pixels as RenderExact's.

#include "chapter02_basic/exact/render_exact.h"

namespace cgfs {

// RenderExact's image, fast (docs/performance.md): each 8 x 8 tile tests only the spheres
// whose footprint (exact/fast/footprint.h) touches it, is background with no ray when none does,
// and runs the filter on eight pixels at once (exact/fast/lanes.h); what the filter leaves
// undecided goes through RenderExact's stages. Throws as RenderExact does. Its steps can be left
// out one by one, for the ladder of docs/performance.md; the image is the same whichever run.
struct FastExactSteps {
    bool footprints = true;   // off: every tile tests every sphere, and none is background
    bool convex_tiles = true; // off: no tile is settled by its four corners
    int lanes =
        0; // the filter's vector width, 2, 4 or 8 (as far as the machine runs it), 0: widest
};
void RenderExactFast(const WrittenScene& scene, Canvas& canvas, ExactImageStats* stats = nullptr,
                     const RenderControl& control = {}, const FastExactSteps& steps = {});

} // namespace cgfs
