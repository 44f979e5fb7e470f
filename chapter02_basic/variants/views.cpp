#include "chapter02_basic/variants/views.h"

#include "chapter02_basic/arithmetic/intersect_ray_sphere_stable.h"
#include "chapter02_basic/arithmetic/quadratic_coefficients.h"
#include "chapter02_basic/canvas_to_viewport.h"
#include "chapter02_basic/exact/exact_views.h"
#include "chapter02_basic/exact/fast/render_exact_fast.h"
#include "chapter02_basic/intersect_ray_sphere.h"
#include "chapter02_basic/parallel/render_parallel.h"
#include "chapter02_basic/trace_ray.h"
#include "chapter02_basic/variants/probe.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <vector>

namespace cgfs {

namespace {

using namespace view_colors;

RootRegion RegionOf(long double t) {
    if (!(t < std::numeric_limits<long double>::infinity()))
        return RootRegion::none;
    return t < 0 ? RootRegion::behind : t < 1 ? RootRegion::before_plane : RootRegion::in_scene;
}

Color RegionColor(RootRegion region, const Scene& scene) {
    switch (region) {
    case RootRegion::behind:
        return kBehind;
    case RootRegion::before_plane:
        return kBeforePlane;
    case RootRegion::in_scene:
        return kInScene;
    case RootRegion::none:
        break;
    }
    return scene.background_color;
}

// The discriminant view's pixel: orange where some sphere's discriminant is exactly 0, else
// the ramp of the chosen sphere (-1: the line meets none).
Color DiscriminantPixel(bool tangent, int chosen, int level) {
    return tangent ? kTangent : chosen < 0 ? kMisses : DiscriminantColor(level);
}

// The tangent pixels, single pixels of the picture, ringed so that they can be seen.
void RingTangents(Canvas& canvas, const std::vector<std::vector<std::pair<int, int>>>& tangents) {
    constexpr int R = kTangentRing;
    for (const auto& worker : tangents)
        for (const auto& [x, y] : worker)
            for (int dy = -R - 1; dy <= R + 1; ++dy)
                for (int dx = -R - 1; dx <= R + 1; ++dx) {
                    const int r2 = dx * dx + dy * dy; // (R - 1/2)^2 <= r2 <= (R + 1/2)^2
                    if (4 * r2 >= (2 * R - 1) * (2 * R - 1) &&
                        4 * r2 <= (2 * R + 1) * (2 * R + 1) &&
                        OnCanvas(canvas.Cw(), canvas.Ch(), x + dx, y + dy))
                        canvas.PutPixel(x + dx, y + dy, kTangent);
                }
}

// Every pixel, Listing 2-2's order within a column, the columns on control's threads; cancel
// is honored between pixels (a column of an exact view of 10,000 spheres can take a second);
// f(worker, x, y) may only write pixel (x, y).
template <typename F> void ForEachPixel(int Cw, int Ch, const RenderControl& control, F&& f) {
    ForEachColumn(Cw, control, [&](int worker, int x) {
        for (int y = -Ch / 2; y < (Ch + 1) / 2; y++) {
            if (control.cancel != nullptr && control.cancel->load(std::memory_order_relaxed))
                throw RenderCancelled();
            f(worker, x, y);
        }
    });
}

// Where a pixel's closest_t lies: low == high when it is known (both inf: nothing is hit).
struct DepthBounds {
    double low, high;
};

// The depth view's two passes: the range of closest_t, then the grey of each pixel. bounds(w, x,
// y) places each pixel's t; t(w, x, y) gives it (w the worker asking), for the few pixels whose
// bounds do not settle the range or the grey (docs/views.md, "Under --precision exact, fast").
template <typename Bounds, typename T>
void PaintDepth(const Scene& scene, Canvas& canvas, ViewStats* stats, const RenderControl& control,
                Bounds bounds, T t) {
    const int Cw = canvas.Cw(), Ch = canvas.Ch();
    const double inf = std::numeric_limits<double>::infinity();
    // Each worker's own range, merged after: t_near lies in [near.low, near.high], t_far in
    // [far.low, far.high].
    const std::size_t workers = static_cast<std::size_t>(std::max(1, control.threads));
    std::vector<DepthBounds> nears(workers, {inf, inf}), fars(workers, {-inf, -inf});
    const auto merged = [](const std::vector<DepthBounds>& v, auto pick) {
        DepthBounds m = v.front();
        for (const DepthBounds& b : v)
            m = {pick(m.low, b.low), pick(m.high, b.high)};
        return m;
    };
    const auto min = [](double a, double b) { return std::min(a, b); };
    const auto max = [](double a, double b) { return std::max(a, b); };
    ForEachPixel(Cw, Ch, control.Pass(0, 3), [&](int w, int x, int y) {
        if (const DepthBounds b = bounds(w, x, y); b.low < inf) {
            DepthBounds &near = nears[static_cast<std::size_t>(w)],
                        &far = fars[static_cast<std::size_t>(w)];
            near = {std::min(near.low, b.low), std::min(near.high, b.high)};
            far = {std::max(far.low, b.low), std::max(far.high, b.high)};
        }
    });
    const DepthBounds near = merged(nears, min), far = merged(fars, max);
    double t_near = near.high, t_far = far.low;
    // Only a pixel whose bounds reach past the other end's can hold t_near (or t_far).
    if (near.low < near.high || far.low < far.high) {
        std::vector<DepthBounds> ends(workers, {inf, -inf}); // (smallest t, largest t)
        ForEachPixel(Cw, Ch, control.Pass(1, 3), [&](int w, int x, int y) {
            const DepthBounds b = bounds(w, x, y);
            if (!(b.low < inf) || (b.low > near.high && b.high < far.low))
                return;
            const double v = b.low == b.high ? b.low : t(w, x, y);
            DepthBounds& e = ends[static_cast<std::size_t>(w)];
            e = {std::min(e.low, v), std::max(e.high, v)};
        });
        t_near = merged(ends, min).low, t_far = merged(ends, max).high;
    }
    ForEachPixel(Cw, Ch, control.Pass(2, 3), [&](int w, int x, int y) {
        const DepthBounds b = bounds(w, x, y);
        Color grey = scene.background_color;
        if (b.low < inf) {
            // Two neighbouring doubles that paint one grey paint t's, whichever it is.
            const Color low = DepthColor(b.low, t_near, t_far);
            const bool settled = b.low == b.high || (std::nextafter(b.low, inf) == b.high &&
                                                     DepthColor(b.high, t_near, t_far) == low);
            grey = settled ? low : DepthColor(t(w, x, y), t_near, t_far);
        }
        canvas.PutPixel(x, y, grey);
    });
    if (stats != nullptr) {
        stats->t_near = t_near < inf ? t_near : 0;
        stats->t_far = t_near < inf ? t_far : 0;
    }
}

// Listings 2-3 to 2-5 in T with one formula (its IntersectRaySphere and discriminant).
template <typename T, typename Formula>
void RenderRoundedView(View view, const Scene& scene, Canvas& canvas, ViewStats* stats,
                       const RenderControl& control) {
    const int Cw = canvas.Cw(), Ch = canvas.Ch();
    const T inf = std::numeric_limits<T>::infinity();
    const Vec3<T> O(0, 0, 0);
    if (view == View::depth) {
        // The probe's closest_t: Listing 2-4's choice, kept with the root it chose.
        const auto closest_t = [&](int, int x, int y) {
            return static_cast<double>(ProbePixel<T, Formula>(scene, Cw, Ch, x, y).closest_t);
        };
        PaintDepth(
            scene, canvas, stats, control,
            [&](int w, int x, int y) {
                const double t = closest_t(w, x, y);
                return DepthBounds{t, t};
            },
            closest_t);
        return;
    }
    std::vector<std::vector<std::pair<int, int>>> tangents(
        static_cast<std::size_t>(std::max(1, control.threads)));
    ForEachPixel(Cw, Ch, control, [&](int w, int x, int y) {
        const Vec3<T> D = CanvasToViewport<T>(x, y, Cw, Ch, scene);
        if (view == View::viewport) {
            canvas.PutPixel(x, y, ViewportColor(double(D.x), double(D.y), scene));
            return;
        }
        if (view == View::discriminant) {
            // Of the spheres the line meets, the one whose center is nearest the camera
            // along it: the smallest |b| = 2 |<C, D>| (the first in scene order on a tie).
            bool tangent = false;
            int chosen = -1;
            T chosen_b = inf;
            long double v = 0;
            for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
                const Sphere& sphere = scene.spheres[i];
                const RaySphereQuadratic<T> q = QuadraticCoefficients(O, D, sphere);
                const T disc = DiscriminantOf<Formula>(q, D, sphere);
                if (!(disc >= 0))
                    continue;
                tangent = tangent || disc == 0;
                if (chosen < 0 || std::abs(q.b) < chosen_b) {
                    chosen = static_cast<int>(i);
                    chosen_b = std::abs(q.b);
                    const long double r = sphere.radius;
                    v = static_cast<long double>(disc) /
                        (4 * static_cast<long double>(q.a) * r * r);
                }
            }
            if (tangent)
                tangents[static_cast<std::size_t>(w)].push_back({x, y});
            canvas.PutPixel(x, y, DiscriminantPixel(tangent, chosen, DiscriminantLevel(v)));
            return;
        }
        long double smallest = std::numeric_limits<long double>::infinity();
        for (const Sphere& sphere : scene.spheres) {
            const auto [t1, t2] = Formula::IntersectRaySphere(O, D, sphere);
            smallest =
                std::min({smallest, static_cast<long double>(t1), static_cast<long double>(t2)});
        }
        canvas.PutPixel(x, y, RegionColor(RegionOf(smallest), scene));
    });
    RingTangents(canvas, tangents);
}

// `filtered`: the filter decides what it can, as RenderView does; otherwise every decision
// is made in rationals.
void RenderExactView(View view, const WrittenScene& written, Canvas& canvas, ViewStats* stats,
                     const RenderControl& control, bool filtered) {
    const Scene& scene = written.scene;
    const int Cw = canvas.Cw(), Ch = canvas.Ch();
    if (view == View::viewport) {
        CheckExactScene(written);
        // V_x / V_w = C_x / C_w exactly, so the ramp's rounding is done in integers.
        const auto ramp = [](long c, long C) {
            return static_cast<std::uint8_t>((255 * (2 * c + C) + C) / (2 * C));
        };
        ForEachPixel(Cw, Ch, control, [&](int, int x, int y) {
            canvas.PutPixel(x, y, {ramp(x, Cw), ramp(y, Ch), 128});
        });
        return;
    }
    const int workers = std::max(1, control.threads);
    const ExactViewDecisions decide(written, Cw, Ch,
                                    view == View::depth     ? ExactViewKind::depth
                                    : view == View::regions ? ExactViewKind::regions
                                                            : ExactViewKind::discriminant,
                                    filtered, workers);
    if (view == View::depth) {
        PaintDepth(
            scene, canvas, stats, control,
            [&](int w, int x, int y) {
                const auto [low, high] = decide.DepthBounds(w, x, y);
                return DepthBounds{low, high};
            },
            [&](int w, int x, int y) { return decide.Depth(w, x, y); });
        return;
    }
    std::vector<std::vector<std::pair<int, int>>> tangents(static_cast<std::size_t>(workers));
    ForEachPixel(Cw, Ch, control, [&](int w, int x, int y) {
        if (view == View::regions) {
            canvas.PutPixel(x, y, RegionColor(decide.SmallestRoot(w, x, y), scene));
            return;
        }
        const DiscriminantFacts f = decide.Discriminant(w, x, y);
        if (f.tangent)
            tangents[static_cast<std::size_t>(w)].push_back({x, y});
        canvas.PutPixel(x, y, DiscriminantPixel(f.tangent, f.chosen, f.level));
    });
    if (view == View::discriminant)
        RingTangents(canvas, tangents);
}

void RenderErrorView(const Variant& variant, const WrittenScene& scene, Canvas& canvas,
                     ViewStats* stats, const RenderControl& control) {
    Canvas exact(canvas.Cw(), canvas.Ch());
    RenderExactFast(scene, exact, nullptr, control.Pass(0, 3));
    std::atomic<long> differing{0};
    if (variant.precision == Precision::exact) {
        canvas = exact;
    } else {
        RenderVariant(variant, scene, canvas, control.Pass(1, 3));
    }
    ForEachPixel(canvas.Cw(), canvas.Ch(), control.Pass(2, 3), [&](int, int x, int y) {
        const int Sx = ScreenX(canvas.Cw(), x), Sy = ScreenY(canvas.Ch(), y);
        const bool wrong = !(canvas.At(Sx, Sy) == exact.At(Sx, Sy));
        differing += wrong;
        canvas.PutPixel(x, y, wrong ? kWrong : Faded(exact.At(Sx, Sy)));
    });
    if (stats != nullptr)
        stats->differing_pixels = differing;
}

std::string Format(const char* format, double v) {
    char s[64];
    std::snprintf(s, sizeof s, format, v);
    return s;
}

} // namespace

void RenderExactViewUnfiltered(View view, const WrittenScene& scene, Canvas& canvas,
                               ViewStats* stats) {
    RenderExactView(view, scene, canvas, stats, {}, false);
}

std::string Name(View view) {
    switch (view) {
    case View::image:
        return "image";
    case View::viewport:
        return "viewport";
    case View::discriminant:
        return "discriminant";
    case View::depth:
        return "depth";
    case View::regions:
        return "regions";
    case View::error:
        return "error";
    }
    return "";
}

const std::vector<View>& AllViews() {
    static const std::vector<View> views = {View::image, View::viewport, View::discriminant,
                                            View::depth, View::regions,  View::error};
    return views;
}

std::optional<View> ParseView(const std::string& text) {
    for (View view : AllViews())
        if (Name(view) == text)
            return view;
    return std::nullopt;
}

View NextView(View view) {
    const std::vector<View>& views = AllViews();
    const auto at = std::find(views.begin(), views.end(), view);
    return at + 1 == views.end() ? views.front() : *(at + 1);
}

Color ViewportColor(double Vx, double Vy, const Scene& scene) {
    const auto ramp = [](double v, double extent) {
        const double level = std::round(255 * (v / extent + 0.5));
        return static_cast<std::uint8_t>(std::clamp(level, 0.0, 255.0));
    };
    return {ramp(Vx, scene.Vw), ramp(Vy, scene.Vh), 128};
}

int DiscriminantLevel(long double v) {
    if (!(v > 0))
        return 0;
    return v >= 1 ? 255 : std::min(255, static_cast<int>(256 * v));
}

Color DiscriminantColor(int level) {
    const auto mix = [level](std::uint8_t low, std::uint8_t high) {
        return static_cast<std::uint8_t>((low * (255 - level) + high * level + 127) / 255);
    };
    return {mix(kRampLow.r, kRampHigh.r), mix(kRampLow.g, kRampHigh.g),
            mix(kRampLow.b, kRampHigh.b)};
}

Color DepthColor(double t, double t_near, double t_far) {
    const double span = std::log(t_far) - std::log(t_near);
    const double s = span > 0 ? (std::log(t) - std::log(t_near)) / span : 0;
    const auto grey = static_cast<std::uint8_t>(std::lround(230 - 200 * std::clamp(s, 0.0, 1.0)));
    return {grey, grey, grey};
}

Color Faded(Color exact) {
    const auto fade = [](std::uint8_t c) { return static_cast<std::uint8_t>((c + 255) / 2); };
    return {fade(exact.r), fade(exact.g), fade(exact.b)};
}

void RenderView(View view, const Variant& variant, const WrittenScene& scene, Canvas& canvas,
                ViewStats* stats, const RenderControl& control) {
    if (view == View::image)
        return RenderVariant(variant, scene, canvas, control);
    if (view == View::error)
        return RenderErrorView(variant, scene, canvas, stats, control);
    if (variant.precision == Precision::exact)
        return RenderExactView(view, scene, canvas, stats, control, true);
    WithFormula(variant, [&]<typename T, typename Formula>() {
        RenderRoundedView<T, Formula>(view, scene.scene, canvas, stats, control);
    });
}

std::string Legend(View view, const ViewStats& stats) {
    switch (view) {
    case View::image:
        return "image: Listing 2-2's picture, TraceRay's color for every pixel";
    case View::viewport:
        return "viewport: V of each pixel (E1..E3); red = V_x from -Vw/2 to Vw/2, green = V_y "
               "from -Vh/2 to Vh/2";
    case View::discriminant:
        return "discriminant (E13) of the sphere the line meets nearest, as disc / (4 a r^2) = "
               "1 - (h/r)^2: pale yellow 0 (its silhouette) to dark blue 1 (through its center); "
               "near-white: meets none; orange, ringed: exactly 0 (tangent)";
    case View::depth:
        return "depth: closest_t, light (t = " + Format("%.4g", stats.t_near) +
               ") to dark (t = " + Format("%.4g", stats.t_far) +
               "), logarithmic; background: no hit";
    case View::regions:
        return "regions (Table 2-1) of the smallest root: purple t < 0, orange 0 <= t < 1, green "
               "t = 1 and t > 1 (Listing 2-4's t_min keeps t = 1)";
    case View::error:
        return std::to_string(stats.differing_pixels) +
               " pixels differ from the exact image (magenta); the rest faded";
    }
    return "";
}

} // namespace cgfs
