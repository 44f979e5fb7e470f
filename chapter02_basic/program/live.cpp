#include "chapter02_basic/program/live.h"

#include "chapter02_basic/square/render_fill.h"

#include <algorithm>
#include <cstdio>
#include <limits>

namespace cgfs {

Variant NextPrecision(const Variant& variant, const Scene& scene) {
    const Precision order[] = {Precision::float_, Precision::double_, Precision::long_double,
                               Precision::exact};
    int i = 0;
    while (order[i] != variant.precision)
        ++i;
    Variant next = variant;
    for (int step = 1; step <= 4; ++step) {
        next.precision = order[(i + step) % 4];
        // Where long double is double itself, P does not show double twice.
        if (next.precision == Precision::long_double &&
            std::numeric_limits<long double>::digits == std::numeric_limits<double>::digits)
            continue;
        if (!CheckRange(next, scene))
            return next;
    }
    return variant;
}

Variant NextQuadratic(const Variant& variant) {
    if (variant.precision == Precision::exact)
        return variant; // the exact image has no formula
    Variant next = variant;
    next.quadratic = variant.quadratic == Quadratic::book ? Quadratic::stable : Quadratic::book;
    return next;
}

namespace {

std::string Fixed(double v, int digits) {
    char s[64];
    std::snprintf(s, sizeof s, "%.*f", digits, v);
    return s;
}

// "image", or "image, fill average".
std::string ViewAndFill(View view, const Fill& fill) {
    if ((view != View::image && view != View::error) || fill == Fill{})
        return Name(view);
    return Name(view) + ", fill " + Name(fill);
}

// The view's legend; the error view's under a fill measures the fill (square/render_fill.h).
std::string ViewLegend(const StripState& s) {
    if (s.view != View::error || s.fill == Fill{})
        return Legend(s.view, s.stats);
    const bool blends = s.fill.kind == FillKind::grid || s.fill.kind == FillKind::average;
    return "error: " + std::to_string(s.stats.differing_pixels) +
           (blends ? " pixels more than one level off the certified average (magenta, by how many)"
                   : " pixels not the certified predominant color (magenta)") +
           "; the rest faded";
}

} // namespace

Fill NextFill(const Fill& fill, const Variant& variant, int grid_side) {
    const Fill order[] = {{FillKind::corner},
                          {FillKind::center},
                          {FillKind::grid, grid_side},
                          {FillKind::predominant},
                          {FillKind::average}};
    int i = 0;
    while (order[i].kind != fill.kind)
        ++i;
    for (int step = 1; step <= 5; ++step) {
        const Fill& next = order[(i + step) % 5];
        if (!CheckFill(next, variant))
            return next;
    }
    return fill;
}

std::string WindowTitle(const Variant& variant, View view, const std::string& scene_name,
                        std::optional<double> render_ms, const Fill& fill) {
    std::string title = "Chapter 2: Basic Raytracing | " + Name(variant) + " | " +
                        ViewAndFill(view, fill) + " | " + scene_name;
    if (render_ms)
        title.append(" | ").append(Fixed(*render_ms, 1)).append(" ms");
    return title;
}

std::vector<std::string> StripLines(const StripState& s) {
    const double mrays = s.render_ms > 0 ? s.rays / (s.render_ms * 1000) : 0;
    // The first line and the legend describe the picture shown, not the render in flight.
    std::vector<std::string> lines =
        s.shown ? std::vector<std::string>{s.scene_name + " | " + Name(s.variant) + " | view " +
                                               ViewAndFill(s.view, s.fill) +
                                               (s.diagram.empty() ? "" : ", under the diagram") +
                                               (s.times ? " | " + Fixed(s.render_ms, 1) + " ms, " +
                                                              Fixed(mrays, 1) + " Mrays/s"
                                                        : ""),
                                           s.diagram.empty() ? ViewLegend(s) : s.diagram}
                : std::vector<std::string>{s.scene_name + " | nothing shown yet"};
    if (!s.notice.empty())
        lines.push_back(s.notice);
    if (!s.error.empty())
        lines.push_back(s.error);
    lines.insert(lines.end(), s.probe.begin(), s.probe.end());
    lines.push_back("keys: V view  P precision  F formula  G diagram  R reload  S save  Q quit");
    return lines;
}

// A value the strip can show on a line or two: a long one (a rational of a scene with
// many digits) keeps its ends and says how long it is; --probe prints it whole.
std::string Shortened(const std::string& value) {
    constexpr std::size_t kMost = 40;
    if (value.size() <= kMost)
        return value;
    std::string s = value.substr(0, 16);
    s.append("...(").append(std::to_string(value.size())).append(" characters)...");
    return s.append(value.substr(value.size() - 8));
}

std::vector<std::string> StripProbe(const ProbeReport& r) {
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + string.
    std::string where = "C = (";
    where.append(std::to_string(r.Cx)).append(", ").append(std::to_string(r.Cy));
    where.append(")  V = (")
        .append(Shortened(r.Vx))
        .append(", ")
        .append(Shortened(r.Vy))
        .append(", ")
        .append(Shortened(r.Vz));
    where.append(")  FOV ").append(Fixed(r.fov_x, 2)).append(" x ").append(Fixed(r.fov_y, 2));
    where.append(" degrees");
    std::string color = "(";
    color.append(std::to_string(r.color.r)).append(", ").append(std::to_string(r.color.g));
    color.append(", ").append(std::to_string(r.color.b)).append(")");
    std::vector<std::string> lines = {where};
    if (r.closest_sphere < 0 || r.closest_sphere >= static_cast<int>(r.spheres.size())) {
        lines.push_back("TraceRay: background, no root in [t_min, t_max]; color " + color);
        return lines;
    }
    const SphereReport& s = r.spheres[static_cast<std::size_t>(r.closest_sphere)];
    std::string sphere = "sphere ";
    sphere.append(std::to_string(r.closest_sphere)).append(": a = ").append(Shortened(s.a));
    sphere.append("  b = ").append(Shortened(s.b)).append("  c = ").append(Shortened(s.c));
    sphere.append("  discriminant = ").append(Shortened(s.discriminant));
    lines.push_back(sphere);
    // A chosen sphere has both roots (a hit has a discriminant >= 0).
    std::string roots = "t1 = ";
    roots.append(Shortened(s.roots.at(0).value))
        .append("  t2 = ")
        .append(Shortened(s.roots.at(1).value));
    roots.append("  color ").append(color);
    lines.push_back(roots);
    return lines;
}

} // namespace cgfs
