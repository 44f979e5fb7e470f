#pragma once
// Listing 2-2's loop with each pixel's square filled the chosen way (fill.h).

#include "chapter02_basic/exact/written_scene.h"
#include "chapter02_basic/parallel/render_control.h"
#include "chapter02_basic/square/fill.h"
#include "chapter02_basic/variants/variant.h"
#include "common/canvas.h"

#include <optional>
#include <string>

namespace cgfs {

// How many squares the certified fills could not settle before the refinement limit.
struct FillStats {
    long undecided_squares = 0;
};

// Why the fill and the variant do not go together, or nothing: center and NxN trace rays in
// float, double or long double (not exact).
std::optional<std::string> CheckFill(const Fill& fill, const Variant& variant);

// corner is RenderVariant itself; center and NxN trace in the variant's arithmetic; the
// certified fills ignore the variant. The image is the same on every thread count.
void RenderFill(const Fill& fill, const Variant& variant, const WrittenScene& scene, Canvas& canvas,
                const RenderControl& control = {}, FillStats* stats = nullptr);

// --view error with --fill: where the fill's image misses the certified color of the square it
// approximates, in the error view's colors (variants/views.h): for one ray (corner, center),
// a pixel other than the predominant color is magenta; for N x N rays, a pixel more than one
// level off the average in some channel is shaded toward magenta by how many (full at 64); the
// rest is the certified color faded halfway to white. Returns the count of such pixels.
long RenderFillError(const Fill& fill, const Variant& variant, const WrittenScene& scene,
                     Canvas& canvas, const RenderControl& control = {});

} // namespace cgfs
