#pragma once
// The exact image (docs/exact.md): Listing 2-2 and 2-4 with every decision
// mathematically true for the scene as written and the exact rays of E1..E3.

#include "chapter02_basic/exact/written_scene.h"
#include "chapter02_basic/parallel/render_control.h"
#include "common/canvas.h"

#include <cstdint>

namespace cgfs {

// A whole image's counts: how often the floating-point filter could not decide a pixel, and which
// stage (docs/exact.md, "The staged decision") settled each of the others.
struct ExactImageStats {
    std::uint64_t pixels = 0, pixels_settled_exactly = 0;
    std::uint64_t by_filter = 0, by_sifting = 0, by_double_double = 0;
    std::uint64_t by_footprint = 0; // RenderExactFast: background with no sphere to test
};

// The exact image: every decision true for the scene's numbers as written (WrittenScene: as
// the scene file has them; without a file, the scene's doubles) and the exact rays
// D = (C_x Vw / Cw, C_y Vh / Ch, d) as rationals, O = 0, t in [1, inf). A filter
// with a proven error bound decides most pixels; GMP rationals settle the rest.
// Throws std::invalid_argument for a scene with a non-finite value or d <= 0, or with
// decimals that are not its own (NumbersOf).
void RenderExact(const WrittenScene& scene, Canvas& canvas, ExactImageStats* stats = nullptr,
                 const RenderControl& control = {});

// The same decisions, every one made in GMP rationals, no filter (for the cross-check).
void RenderExactUnfiltered(const WrittenScene& scene, Canvas& canvas);

// One pixel: the index of the sphere TraceRay would truly choose (-1: background),
// its t rounded to the nearest long double (inf when none), and the color.
// Throws std::invalid_argument as RenderExact does, and for Cw or Ch below 1.
struct ExactTrace {
    int sphere = -1;
    long double t = 0;
    Color color;
};
ExactTrace TraceRayExact(const WrittenScene& scene, int Cw, int Ch, int x, int y);

} // namespace cgfs
