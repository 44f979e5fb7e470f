#include "chapter02_basic/exact/fast/render_exact_fast.h"
#include "chapter02_basic/exact/fast/footprint.h"
#include "chapter02_basic/exact/fast/lanes.h"
#include "chapter02_basic/exact/staged_trace.h"
#include "chapter02_basic/parallel/cache_aligned.h"
#include "chapter02_basic/parallel/render_parallel.h"

#include <algorithm>
#include <optional>
#include <vector>

namespace cgfs {

namespace {

constexpr int kTile = kLanes; // a tile is 8 x 8 pixels: eight rows of eight lanes

// Each on cache lines of its own: the counters change on every row.
struct alignas(64) Worker {
    CacheAlignedVector<int> band, tile;      // the spheres whose footprints meet the band, the tile
    std::optional<ExactStagedTracer> stages; // built at the first pixel the lanes leave open
    std::uint64_t by_footprint = 0, by_lanes = 0;
};

} // namespace

void RenderExactFast(const WrittenScene& written, Canvas& canvas, ExactImageStats* stats,
                     const RenderControl& control, const FastExactSteps& steps) {
    Scene scene;
    const ExactNumbers numbers = NumbersWithoutRepeats(written, scene);
    const int Cw = canvas.Cw(), Ch = canvas.Ch();
    const ExactFilter filter(scene, numbers, Cw, Ch);
    const FilterArrays arrays(filter.Spheres(), numbers);

    // The footprints, in GMP: on the render's threads too, 64 spheres at a time.
    const Footprint everywhere{-(Cw / 2),          (Cw - 1) / 2, -(Ch / 2),  (Ch - 1) / 2,
                               -(Cw / 2 + Ch / 2), Cw + Ch,      -(Cw + Ch), Cw + Ch};
    CacheAlignedVector<Footprint> footprints(numbers.spheres.size(), everywhere);
    if (steps.footprints) {
        constexpr int kGroup = 64;
        const int n = static_cast<int>(footprints.size());
        ForEachIndex((n + kGroup - 1) / kGroup, RenderControl{control.threads, {}, control.cancel},
                     [&](int, int group) {
                         for (int i = group * kGroup; i < std::min(n, (group + 1) * kGroup); ++i)
                             footprints[static_cast<std::size_t>(i)] =
                                 FootprintOf(numbers.spheres[static_cast<std::size_t>(i)],
                                             numbers.Vw, numbers.Vh, numbers.d, Cw, Ch);
                     });
    }
    const int width = LaneWidth(steps.lanes);
    CacheAlignedVector<Color> palette{scene.background_color}; // sphere i's color at i + 1
    for (const Sphere& sphere : scene.spheres)
        palette.push_back(sphere.color);

    // E1..E3 as ExactFilter computes them, once per column and once per row (screen order;
    // the columns padded to whole tiles).
    CacheAlignedVector<double> column_Dx((Cw + kTile - 1) / kTile * kTile, 0.0), row_Dy;
    for (int Sx = 0; Sx < Cw; ++Sx)
        column_Dx[static_cast<std::size_t>(Sx)] = CanvasX(Cw, Sx) * scene.Vw / Cw;
    for (int Sy = 0; Sy < Ch; ++Sy)
        row_Dy.push_back(CanvasY(Ch, Sy) * scene.Vh / Ch);

    const CacheAlignedVector<Color> background(static_cast<std::size_t>(Cw),
                                               scene.background_color);
    std::vector<Worker> workers(static_cast<std::size_t>(std::max(1, control.threads)));
    const int bands = (Ch + kTile - 1) / kTile;
    ForEachIndex(bands, control, [&](int w, int band) {
        Worker& worker = workers[static_cast<std::size_t>(w)];
        const int Sy_first = band * kTile, Sy_end = std::min(Ch, Sy_first + kTile);
        // The band's rows, and each tile's columns below, in canvas coordinates.
        const int y_top = CanvasY(Ch, Sy_first), y_bottom = CanvasY(Ch, Sy_end - 1);
        const int x_left = CanvasX(Cw, 0), x_right = CanvasX(Cw, Cw - 1);
        worker.band.clear();
        for (int i = 0; i < static_cast<int>(footprints.size()); ++i)
            if (footprints[static_cast<std::size_t>(i)].Meets(x_left, x_right, y_bottom, y_top))
                worker.band.push_back(i);
        // A run of tiles no sphere can cover is background, with no ray: copied from a
        // background row, each pixel written once.
        int background_from = 0;
        const auto background_until = [&](int Sx_end) {
            for (int Sy = Sy_first; Sy < Sy_end; ++Sy)
                std::copy_n(background.begin() + background_from, Sx_end - background_from,
                            canvas.Row(Sy) + background_from);
            worker.by_footprint +=
                static_cast<std::uint64_t>(Sx_end - background_from) * (Sy_end - Sy_first);
        };
        for (int Sx_first = 0; Sx_first < Cw; Sx_first += kTile) {
            const int lanes = std::min(Cw - Sx_first, kTile);
            worker.tile.clear();
            const int x0 = CanvasX(Cw, Sx_first), x1 = x0 + lanes - 1;
            for (int i : worker.band)
                if (footprints[static_cast<std::size_t>(i)].Meets(x0, x1, y_bottom, y_top))
                    worker.tile.push_back(i);
            if (worker.tile.empty())
                continue;
            background_until(Sx_first);
            background_from = Sx_first + lanes;
            double Dx[kLanes], Dy[kLanes];
            std::copy_n(column_Dx.begin() + Sx_first, kLanes, Dx);
            const auto DyOf = [&](int Sy) { return row_Dy[static_cast<std::size_t>(Sy)]; };
            int chosen[kLanes];
            if (steps.convex_tiles && filter.Applies() && worker.tile.size() == 1 &&
                lanes == kTile && Sy_end - Sy_first == kTile) {
                // One sphere, and the pixels it offers a root form a convex set (docs/
                // performance.md): when it holds the tile's four corners it holds the tile.
                const double corners_x[kLanes] = {Dx[0], Dx[kTile - 1], Dx[0], Dx[kTile - 1],
                                                  Dx[0], Dx[0],         Dx[0], Dx[0]};
                const double top = DyOf(Sy_first), bottom = DyOf(Sy_end - 1);
                const double corners_y[kLanes] = {top, top, bottom, bottom, top, top, top, top};
                TraceLanes(width, arrays, worker.tile.data(), 1, corners_x, corners_y, scene.d,
                           chosen);
                if (std::count(chosen, chosen + kLanes, worker.tile[0]) == kLanes) {
                    for (int Sy = Sy_first; Sy < Sy_end; ++Sy)
                        std::fill_n(canvas.Row(Sy) + Sx_first, kTile, palette[worker.tile[0] + 1]);
                    worker.by_lanes += kTile * kTile;
                    continue;
                }
            }
            for (int Sy = Sy_first; Sy < Sy_end; ++Sy) {
                std::fill_n(chosen, kLanes, ExactFilter::kUndecided);
                if (filter.Applies()) {
                    std::fill_n(Dy, kLanes, DyOf(Sy));
                    TraceLanes(width, arrays, worker.tile.data(),
                               static_cast<int>(worker.tile.size()), Dx, Dy, scene.d, chosen);
                }
                Color* row = canvas.Row(Sy) + Sx_first;
                worker.by_lanes += lanes;
                for (int k = 0; k < lanes; ++k)
                    if (chosen[k] == ExactFilter::kUndecided) {
                        if (!worker.stages)
                            worker.stages.emplace(scene, numbers, Cw, Ch);
                        chosen[k] =
                            worker.stages->Trace(CanvasX(Cw, Sx_first + k), CanvasY(Ch, Sy));
                        --worker.by_lanes;
                    }
                for (int k = 0; k < lanes; ++k)
                    row[k] = palette[chosen[k] + 1];
            }
        }
        background_until(Cw);
    });
    if (stats != nullptr) {
        *stats = {};
        for (const Worker& worker : workers) {
            stats->by_footprint += worker.by_footprint;
            stats->by_filter += worker.by_lanes;
            stats->pixels += worker.by_footprint + worker.by_lanes;
            if (worker.stages) {
                const ExactTracerStats& s = worker.stages->Stats();
                stats->pixels += s.pixels;
                stats->pixels_settled_exactly += s.by_rationals;
                stats->by_filter += s.by_filter;
                stats->by_sifting += s.by_sifting;
                stats->by_double_double += s.by_double_double;
            }
        }
    }
}

} // namespace cgfs
