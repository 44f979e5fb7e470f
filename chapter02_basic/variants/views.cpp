#include "chapter02_basic/variants/views.h"

#include "chapter02_basic/arithmetic/intersect_ray_sphere_stable.h"
#include "chapter02_basic/arithmetic/quadratic_coefficients.h"
#include "chapter02_basic/canvas_to_viewport.h"
#include "chapter02_basic/exact/depth.h"
#include "chapter02_basic/exact/fast/render_exact_fast.h"
#include "chapter02_basic/exact/filter.h"
#include "chapter02_basic/exact/rational.h"
#include "chapter02_basic/intersect_ray_sphere.h"
#include "chapter02_basic/parallel/render_parallel.h"
#include "chapter02_basic/trace_ray.h"
#include "chapter02_basic/variants/probe.h"

#include <gmpxx.h>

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

enum class Region { none, behind, before_plane, in_scene };

Region RegionOf(long double t) {
    if (!(t < std::numeric_limits<long double>::infinity()))
        return Region::none;
    return t < 0 ? Region::behind : t < 1 ? Region::before_plane : Region::in_scene;
}

Color RegionColor(Region region, const Scene& scene) {
    switch (region) {
    case Region::behind:
        return kBehind;
    case Region::before_plane:
        return kBeforePlane;
    case Region::in_scene:
        return kInScene;
    case Region::none:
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

// Every pixel, Listing 2-2's order within a column, the columns on control's threads
// (ForEachColumn honors its cancel); f(worker, x, y) may only write pixel (x, y).
template <typename F> void ForEachPixel(int Cw, int Ch, const RenderControl& control, F&& f) {
    ForEachColumn(Cw, control, [&](int worker, int x) {
        for (int y = -Ch / 2; y < (Ch + 1) / 2; y++)
            f(worker, x, y);
    });
}

// Where a pixel's closest_t lies: low == high when it is known (both inf: nothing is hit).
struct DepthBounds {
    double low, high;
};

// The depth view's two passes: the range of closest_t, then the grey of each pixel. bounds(x, y)
// places each pixel's t; t(x, y) gives it, for the few pixels whose bounds do not settle the
// range or the grey (docs/views.md, "Under --precision exact, fast").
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
    ForEachPixel(Cw, Ch, control, [&](int w, int x, int y) {
        if (const DepthBounds b = bounds(x, y); b.low < inf) {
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
        ForEachPixel(Cw, Ch, control, [&](int w, int x, int y) {
            const DepthBounds b = bounds(x, y);
            if (!(b.low < inf) || (b.low > near.high && b.high < far.low))
                return;
            const double v = b.low == b.high ? b.low : t(x, y);
            DepthBounds& e = ends[static_cast<std::size_t>(w)];
            e = {std::min(e.low, v), std::max(e.high, v)};
        });
        t_near = merged(ends, min).low, t_far = merged(ends, max).high;
    }
    ForEachPixel(Cw, Ch, control, [&](int, int x, int y) {
        const DepthBounds b = bounds(x, y);
        Color grey = scene.background_color;
        if (b.low < inf) {
            // Two neighbouring doubles that paint one grey paint t's, whichever it is.
            const Color low = DepthColor(b.low, t_near, t_far);
            const bool settled = b.low == b.high || (std::nextafter(b.low, inf) == b.high &&
                                                     DepthColor(b.high, t_near, t_far) == low);
            grey = settled ? low : DepthColor(t(x, y), t_near, t_far);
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
        const auto closest_t = [&](int x, int y) {
            return static_cast<double>(ProbePixel<T, Formula>(scene, Cw, Ch, x, y).closest_t);
        };
        PaintDepth(
            scene, canvas, stats, control,
            [&](int x, int y) {
                const double t = closest_t(x, y);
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

// E11 in rationals, for the ray D of one pixel: a t^2 - 2 beta t + c = 0 with
// CO = -C, so beta = <C, D>; disc = beta^2 - a c has the sign of E13's.
struct ExactQuadratic {
    mpq_class a, beta, disc, Dx, Dy;
};

// Table 2-1's region of the smaller root t1 = (beta - sqrt(disc)) / a of a sphere with
// disc >= 0, from the exact sign of c and the filter's signs: t1 < 0 when c < 0 or beta < 0,
// t1 < 1 when beta - a < 0 or f(1) < 0 (docs/views.md, "regions"); empty when a sign it needs
// is open.
std::optional<Region> FilteredRegion(int c, const ExactFilter::Signs& f) {
    if (c < 0)
        return Region::behind;
    if (f.beta == 0)
        return std::nullopt;
    if (f.beta < 0)
        return Region::behind;
    if (f.beta_minus_a < 0)
        return Region::before_plane;
    if (f.beta_minus_a == 0 || f.f1 == 0)
        return std::nullopt;
    return f.f1 < 0 ? Region::before_plane : Region::in_scene;
}

// `filtered`: the filter decides what it can, as RenderView does; otherwise every decision
// is made in rationals.
void RenderExactView(View view, const WrittenScene& written, Canvas& canvas, ViewStats* stats,
                     const RenderControl& control, bool filtered) {
    const Scene& scene = written.scene;
    const ExactNumbers numbers = NumbersOf(written);
    const int Cw = canvas.Cw(), Ch = canvas.Ch();
    if (view == View::depth) {
        const ExactScene exact(numbers, Cw, Ch);
        // The filter's sphere and the long double root where they are certain; rationals
        // for the rest.
        const ExactFilter filter(scene, numbers, Cw, Ch);
        const ExactDepth depth(numbers, Cw, Ch);
        filtered = filtered && filter.Applies() && depth.Applies();
        const auto rational = [&](int x, int y) {
            ExactRoot root;
            if (exact.Trace(x, y, &root) < 0)
                return std::numeric_limits<double>::infinity();
            return static_cast<double>(RoundToLongDouble(root));
        };
        PaintDepth(
            scene, canvas, stats, control,
            [&](int x, int y) {
                if (filtered) {
                    int side = 0;
                    const int sphere = filter.Trace(x, y, &side);
                    if (sphere == -1)
                        return DepthBounds{std::numeric_limits<double>::infinity(),
                                           std::numeric_limits<double>::infinity()};
                    if (sphere >= 0)
                        if (const std::optional<DepthInterval<double>> b =
                                depth.Depth(x, y, sphere, side))
                            return DepthBounds{b->low, b->high};
                }
                const double t = rational(x, y);
                return DepthBounds{t, t};
            },
            rational);
        return;
    }
    if (view == View::viewport) {
        // V_x / V_w = C_x / C_w exactly, so the ramp's rounding is done in integers.
        const auto ramp = [](long c, long C) {
            return static_cast<std::uint8_t>((255 * (2 * c + C) + C) / (2 * C));
        };
        ForEachPixel(Cw, Ch, control, [&](int, int x, int y) {
            canvas.PutPixel(x, y, {ramp(x, Cw), ramp(y, Ch), 128});
        });
        return;
    }
    struct ExactSphere {
        mpq_class cx, cy, cz, c, r2;
    };
    std::vector<ExactSphere> spheres;
    for (const auto& [cx, cy, cz, r] : numbers.spheres)
        spheres.push_back({cx, cy, cz, cx * cx + cy * cy + cz * cz - r * r, r * r});
    const mpq_class Vw_over_Cw = numbers.Vw / Cw, Vh_over_Ch = numbers.Vh / Ch, d(numbers.d);
    // The filter's signs where they are certain (docs/views.md, "discriminant" and
    // "regions"); rationals for the rest.
    const ExactFilter filter(scene, numbers, Cw, Ch);
    filtered = filtered && filter.Applies();
    const std::size_t workers = static_cast<std::size_t>(std::max(1, control.threads));
    std::vector<std::vector<ExactFilter::Signs>> signs(workers);
    std::vector<std::vector<std::pair<int, int>>> tangents(workers);
    ForEachPixel(Cw, Ch, control, [&](int w, int x, int y) {
        std::vector<ExactFilter::Signs>& certain = signs[static_cast<std::size_t>(w)];
        if (filtered)
            filter.SignsOf(x, y, certain);
        // The pixel's exact ray, made at the first sign the filter leaves open, and sphere
        // i's beta and disc on it, made once.
        std::optional<ExactQuadratic> ray;
        std::size_t ray_sphere = spheres.size();
        const auto exact = [&](std::size_t i) -> const ExactQuadratic& {
            if (!ray) {
                const mpq_class Dx = x * Vw_over_Cw, Dy = y * Vh_over_Ch;
                ray = ExactQuadratic{Dx * Dx + Dy * Dy + d * d, 0, 0, Dx, Dy};
            }
            if (ray_sphere != i) {
                const ExactSphere& s = spheres[i];
                ray->beta = s.cx * ray->Dx + s.cy * ray->Dy + s.cz * d;
                ray->disc = ray->beta * ray->beta - ray->a * s.c;
                ray_sphere = i;
            }
            return *ray;
        };
        bool tangent = false;
        int chosen = -1; // the discriminant view's sphere: the smallest |beta|, as in T
        mpq_class chosen_beta;
        Region smallest = Region::none;
        for (std::size_t i = 0; i < spheres.size(); ++i) {
            const ExactSphere& s = spheres[i];
            const ExactFilter::Signs* f = filtered ? &certain[i] : nullptr;
            const int sign = f != nullptr && f->disc != 0 ? f->disc : sgn(exact(i).disc);
            tangent = tangent || sign == 0;
            if (sign < 0)
                continue;
            if (view == View::discriminant) {
                if (chosen < 0 || abs(exact(i).beta) < chosen_beta) {
                    chosen = static_cast<int>(i);
                    chosen_beta = abs(exact(i).beta);
                }
                continue;
            }
            std::optional<Region> region =
                f != nullptr ? FilteredRegion(sgn(s.c), *f) : std::nullopt;
            if (!region) {
                const ExactQuadratic& q = exact(i);
                region = SignPlusSqrt(q.beta, -1, q.disc) < 0         ? Region::behind
                         : SignPlusSqrt(q.beta - q.a, -1, q.disc) < 0 ? Region::before_plane
                                                                      : Region::in_scene;
            }
            smallest = smallest == Region::none ? *region : std::min(smallest, *region);
        }
        if (view == View::regions) {
            canvas.PutPixel(x, y, RegionColor(smallest, scene));
            return;
        }
        int level = 0; // floor(256 disc / (a r^2)), at most 255, in integers
        if (chosen >= 0 && !tangent) {
            const ExactQuadratic& q = exact(static_cast<std::size_t>(chosen));
            const mpq_class v = 256 * q.disc / (q.a * spheres[static_cast<std::size_t>(chosen)].r2);
            const mpz_class floor = v.get_num() / v.get_den(); // v > 0: truncation is floor
            level = floor < 255 ? static_cast<int>(floor.get_si()) : 255;
        }
        if (tangent)
            tangents[static_cast<std::size_t>(w)].push_back({x, y});
        canvas.PutPixel(x, y, DiscriminantPixel(tangent, chosen, level));
    });
    if (view == View::discriminant)
        RingTangents(canvas, tangents);
}

void RenderErrorView(const Variant& variant, const WrittenScene& scene, Canvas& canvas,
                     ViewStats* stats, const RenderControl& control) {
    Canvas exact(canvas.Cw(), canvas.Ch());
    RenderExactFast(scene, exact, nullptr, control);
    std::atomic<long> differing{0};
    if (variant.precision == Precision::exact) {
        canvas = exact;
    } else {
        RenderVariant(variant, scene, canvas, control);
    }
    ForEachPixel(canvas.Cw(), canvas.Ch(), control, [&](int, int x, int y) {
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
