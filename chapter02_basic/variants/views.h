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
inline constexpr Color kWrong{255, 0, 255};        // error: differs from the exact image
inline constexpr Color kTangent{255, 140, 0};      // discriminant exactly 0, ringed
inline constexpr Color kMisses{245, 245, 245};     // discriminant < 0 for every sphere
inline constexpr Color kRampLow{250, 225, 120};    // discriminant ramp: level 0, the silhouette
inline constexpr Color kRampHigh{15, 35, 125};     // level 255, the line through the center
inline constexpr int kTangentRing = 4;             // the ring's radius around a tangent, pixels
inline constexpr Color kBehind{170, 70, 190};      // regions: t < 0
inline constexpr Color kBeforePlane{240, 170, 40}; // regions: 0 <= t < 1
inline constexpr Color kInScene{60, 160, 90};      // regions: t >= 1
} // namespace view_colors

// viewport: V_x over [-Vw/2, Vw/2] as red 0..255, V_y over [-Vh/2, Vh/2] as green, blue 128.
Color ViewportColor(double Vx, double Vy, const Scene& scene);
// discriminant: disc / (4 a r^2) = 1 - (h / r)^2 of the sphere the line meets, h the line's
// distance from its center: 0 on the silhouette, 1 through the center; level floor(256 v),
// at most 255, from kRampLow to kRampHigh.
int DiscriminantLevel(long double v);
Color DiscriminantColor(int level);
// depth: grey from 230 (t_near) to 30 (t_far) on a logarithmic scale.
Color DepthColor(double t, double t_near, double t_far);
// error: a pixel the variant gets right, the exact image's color halfway to white.
Color Faded(Color exact);

// Renders the view of the scene in the variant's arithmetic. Throws what
// RenderVariant and RenderExact throw.
// On control's threads, with its progress and cancel; the pixels are the same
// for every thread count. The exact image, and the exact variant's views, take the
// scene as written, as RenderVariant does.
void RenderView(View view, const Variant& variant, const WrittenScene& scene, Canvas& canvas,
                ViewStats* stats = nullptr, const RenderControl& control = {});

// The exact variant's discriminant, depth and regions views with every decision made in GMP
// rationals, no filter (for the cross-check): RenderView's pixels and stats.
void RenderExactViewUnfiltered(View view, const WrittenScene& scene, Canvas& canvas,
                               ViewStats* stats = nullptr);

// One line that says what the colors mean, for the window's strip.
std::string Legend(View view, const ViewStats& stats);

} // namespace cgfs
