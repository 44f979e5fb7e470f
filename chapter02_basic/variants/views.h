#pragma once
// --view: one picture per quantity of the chapter, computed by the listings in
// the variant's arithmetic (docs/views.md has each legend and picture).

#include "chapter02_basic/scene.h"
#include "chapter02_basic/variants/variant.h"
#include "common/canvas.h"

#include <optional>
#include <string>
#include <vector>

namespace cgfs {

enum class View { image, viewport, discriminant, depth, regions, error };

// "image", "viewport", ...; the order V cycles in the window.
std::string Name(View view);
std::optional<View> ParseView(const std::string& text);
const std::vector<View>& AllViews();
View NextView(View view);

// What a view measured beside its pixels, for its legend.
struct ViewStats {
    long differing_pixels = -1;   // error: pixels unlike the exact image's
    double t_near = 0, t_far = 0; // depth: the smallest and largest closest_t kept
};

// The colors the views paint; the legends name them.
namespace view_colors {
inline constexpr Color kWrong{255, 0, 255};          // error: differs from the exact image
inline constexpr Color kTangent{255, 140, 0};        // discriminant exactly 0
inline constexpr Color kMeets[4] = {{245, 245, 245}, // discriminant > 0 for 0, 1, 2, 3+ spheres
                                    {150, 190, 235},
                                    {60, 110, 200},
                                    {20, 30, 110}};
inline constexpr Color kBehind{170, 70, 190};      // regions: t < 0
inline constexpr Color kBeforePlane{240, 170, 40}; // regions: 0 <= t < 1
inline constexpr Color kInScene{60, 160, 90};      // regions: t >= 1
} // namespace view_colors

// viewport: V_x over [-Vw/2, Vw/2] as red 0..255, V_y over [-Vh/2, Vh/2] as green, blue 128.
Color ViewportColor(double Vx, double Vy, const Scene& scene);
// depth: grey from 230 (t_near) to 30 (t_far) on a logarithmic scale.
Color DepthColor(double t, double t_near, double t_far);
// error: a pixel the variant gets right, the exact image's color halfway to white.
Color Faded(Color exact);

// Renders the view of the scene in the variant's arithmetic. Throws what
// RenderVariant and RenderExact throw.
// On control's threads, with its progress and cancel; the pixels are the same
// for every thread count. The exact image, and the exact variant's views, take the
// scene as `decimals` write it, as RenderVariant does.
void RenderView(View view, const Variant& variant, const Scene& scene, Canvas& canvas,
                ViewStats* stats = nullptr, const RenderControl& control = {},
                const SceneDecimals* decimals = nullptr);

// The exact variant's discriminant, depth and regions views with every decision made in GMP
// rationals, no filter (for the cross-check): RenderView's pixels and stats.
void RenderExactViewUnfiltered(View view, const Scene& scene, Canvas& canvas,
                               ViewStats* stats = nullptr, const SceneDecimals* decimals = nullptr);

// One line that says what the colors mean, for the window's strip.
std::string Legend(View view, const ViewStats& stats);

} // namespace cgfs
