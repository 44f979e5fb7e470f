#pragma once
// The steps of docs/performance.md's ladder, from Listing 2-2 in double to the fastest exact
// image, each a render of its own; the benchmark times them and tests/docs/test_performance_doc.cpp
// re-renders the page's image claims with the same steps.

#include "chapter02_basic/exact/written_scene.h"
#include "common/canvas.h"

#include <string>
#include <vector>

namespace cgfs {

struct LadderStep {
    std::string name;    // as the page names it, e.g. "exact: + footprints"
    std::string summary; // what the step adds, in a line
    bool exact;          // an exact image (else double/book's), which its image must equal
    void (*render)(const WrittenScene&, Canvas&);
    std::string against; // the step its speed-up is measured against (empty: none)
    int threads = 1;
};

// In the page's order.
const std::vector<LadderStep>& Ladder();

// The step named so; throws std::invalid_argument for any other name.
const LadderStep& LadderStepNamed(const std::string& name);

// Listing 2-4's TraceRay in double on 8 x 8 tiles, each pixel testing only the spheres whose
// exact footprint (exact/fast/footprint.h) meets its tile: the fast exact image's algorithm
// without its exactness. A sphere the footprint leaves out has no exact root at t >= 1 there,
// but may have a rounded one, so a pixel can differ from Listing 2-2's.
void RenderBookTiles(const WrittenScene& scene, Canvas& canvas);

// The reference each step's image is compared with: Listing 2-2 in double/book on one
// thread, or RenderExact.
void RenderReference(const LadderStep& step, const WrittenScene& scene, Canvas& canvas);

} // namespace cgfs
