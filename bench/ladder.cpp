#include "bench/ladder.h"

#include "chapter02_basic/exact/fast/lanes.h"
#include "chapter02_basic/exact/fast/render_exact_fast.h"
#include "chapter02_basic/variants/variant.h"

#include <stdexcept>

namespace cgfs {

namespace {

const Variant kBook{Precision::double_, Quadratic::book};

template <int threads> void Book(const Scene& scene, Canvas& canvas, const SceneDecimals*) {
    RenderVariant(kBook, scene, canvas, RenderControl{threads, nullptr, nullptr});
}

void Reference(const Scene& scene, Canvas& canvas, const SceneDecimals* decimals) {
    RenderExact(scene, canvas, nullptr, {}, decimals);
}

template <bool footprints, bool convex_tiles, int lanes, int threads>
void Fast(const Scene& scene, Canvas& canvas, const SceneDecimals* decimals) {
    RenderExactFast(scene, canvas, nullptr, RenderControl{threads, nullptr, nullptr}, decimals,
                    FastExactSteps{footprints, convex_tiles, lanes});
}

} // namespace

const std::vector<LadderStep>& Ladder() {
    static const std::vector<LadderStep> ladder = {
        {"double/book", "Listing 2-2 as printed, in double, one thread", false, Book<1>},
        {"double/book, 2 threads", "Listing 2-2 over bands of columns on two threads", false,
         Book<2>},
        {"exact: reference",
         "RenderExact: the filter pixel by pixel over every sphere, GMP "
         "for what it cannot decide",
         true, Reference},
        {"exact: 2 lanes", "the filter on a row of 8 pixels, 2 lanes at a time, every sphere", true,
         Fast<false, false, 2, 1>},
        {"exact: + footprints", "each 8 x 8 tile tests only the spheres whose footprint meets it",
         true, Fast<true, false, 2, 1>},
        {"exact: + convex tiles", "a tile one sphere holds at its four corners is that sphere's",
         true, Fast<true, true, 2, 1>},
        {"exact: 4 lanes", "AVX2's 256-bit vectors (where the machine has them)", true,
         Fast<true, true, 4, 1>},
        {"exact: widest lanes", "the widest vectors the machine runs: 8 lanes with AVX-512", true,
         Fast<true, true, 0, 1>},
        {"exact: 2 threads", "the bands of tiles on two threads", true, Fast<true, true, 0, 2>},
    };
    return ladder;
}

const LadderStep& LadderStepNamed(const std::string& name) {
    for (const LadderStep& step : Ladder())
        if (step.name == name)
            return step;
    throw std::invalid_argument("no ladder step is named '" + name + "'");
}

void RenderReference(const LadderStep& step, const Scene& scene, Canvas& canvas,
                     const SceneDecimals* decimals) {
    if (step.exact)
        RenderExact(scene, canvas, nullptr, {}, decimals);
    else
        RenderVariant(kBook, scene, canvas);
}

} // namespace cgfs
