#include "bench/performance/ladder.h"

#include "chapter02_basic/canvas_to_viewport.h"
#include "chapter02_basic/exact/exact_numbers.h"
#include "chapter02_basic/exact/fast/footprint.h"
#include "chapter02_basic/exact/fast/lanes.h"
#include "chapter02_basic/exact/fast/render_exact_fast.h"
#include "chapter02_basic/trace_ray.h"
#include "chapter02_basic/variants/variant.h"

#include <algorithm>
#include <limits>

#include <stdexcept>

namespace cgfs {

namespace {

const Variant kBook{Precision::double_, Quadratic::book};

template <int threads> void Book(const WrittenScene& scene, Canvas& canvas) {
    RenderVariant(kBook, scene, canvas, RenderControl{threads, nullptr, nullptr});
}

void BookTiles(const WrittenScene& scene, Canvas& canvas) {
    RenderBookTiles(scene, canvas);
}

void Reference(const WrittenScene& scene, Canvas& canvas) {
    RenderExact(scene, canvas);
}

template <bool footprints, bool convex_tiles, int lanes, int threads>
void Fast(const WrittenScene& scene, Canvas& canvas) {
    RenderExactFast(scene, canvas, nullptr, RenderControl{threads, nullptr, nullptr},
                    FastExactSteps{footprints, convex_tiles, lanes});
}

} // namespace

const std::vector<LadderStep>& Ladder() {
    static const std::vector<LadderStep> ladder = {
        {"double/book", "Listing 2-2 as printed, in double, one thread", false, Book<1>, ""},
        {"double/book, 2 threads", "Listing 2-2 over bands of columns on two threads", false,
         Book<2>, "double/book", 2},
        {"double/book: tiles and footprints",
         "TraceRay in double on 8 x 8 tiles, each testing only the spheres whose footprint meets "
         "it",
         false, BookTiles, "double/book"},
        {"exact: reference",
         "RenderExact: the filter pixel by pixel over every sphere, GMP "
         "for what it cannot decide",
         true, Reference, "double/book"},
        {"exact: 2 lanes", "the filter on a row of 8 pixels, 2 lanes at a time, every sphere", true,
         Fast<false, false, 2, 1>, "exact: reference"},
        {"exact: + footprints", "each 8 x 8 tile tests only the spheres whose footprint meets it",
         true, Fast<true, false, 2, 1>, "exact: 2 lanes"},
        {"exact: + convex tiles", "a tile one sphere holds at its four corners is that sphere's",
         true, Fast<true, true, 2, 1>, "exact: + footprints"},
        {"exact: 4 lanes", "AVX2's 256-bit vectors (where the machine has them)", true,
         Fast<true, true, 4, 1>, "exact: + convex tiles"},
        {"exact: widest lanes", "the widest vectors the machine runs: 8 lanes with AVX-512", true,
         Fast<true, true, 0, 1>, "exact: 4 lanes"},
        {"exact: 2 threads", "the bands of tiles on two threads", true, Fast<true, true, 0, 2>,
         "exact: widest lanes", 2},
    };
    return ladder;
}

const LadderStep& LadderStepNamed(const std::string& name) {
    for (const LadderStep& step : Ladder())
        if (step.name == name)
            return step;
    throw std::invalid_argument("no ladder step is named '" + name + "'");
}

void RenderBookTiles(const WrittenScene& written, Canvas& canvas) {
    const Scene& scene = written.scene;
    constexpr int kTile = 8;
    const int Cw = canvas.Cw(), Ch = canvas.Ch();
    const ExactNumbers numbers = NumbersOf(written);
    std::vector<Footprint> footprints;
    for (const auto& sphere : numbers.spheres)
        footprints.push_back(FootprintOf(sphere, numbers.Vw, numbers.Vh, numbers.d, Cw, Ch));
    const Vec3<double> O(0, 0, 0);
    const double inf = std::numeric_limits<double>::infinity();
    Scene tile = scene; // the tile's spheres, in the scene's order
    for (int x0 = -Cw / 2; x0 < (Cw + 1) / 2; x0 += kTile)
        for (int y0 = -Ch / 2; y0 < (Ch + 1) / 2; y0 += kTile) {
            const int x1 = std::min(x0 + kTile, (Cw + 1) / 2),
                      y1 = std::min(y0 + kTile, (Ch + 1) / 2);
            tile.spheres.clear();
            for (std::size_t i = 0; i < footprints.size(); ++i)
                if (footprints[i].Meets(x0, x1 - 1, y0, y1 - 1))
                    tile.spheres.push_back(scene.spheres[i]);
            for (int x = x0; x < x1; x++)
                for (int y = y0; y < y1; y++) {
                    const Vec3<double> D = CanvasToViewport<double>(x, y, Cw, Ch, tile);
                    canvas.PutPixel(x, y, TraceRay<double, BookQuadratic>(O, D, 1, inf, tile));
                }
        }
}

void RenderReference(const LadderStep& step, const WrittenScene& scene, Canvas& canvas) {
    if (step.exact)
        RenderExact(scene, canvas);
    else
        RenderVariant(kBook, scene, canvas);
}

} // namespace cgfs
