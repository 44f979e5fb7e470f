#include "live.h"

#include <cstdio>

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

std::string WindowTitle(const Variant& variant, double render_ms, const std::string& under_mouse) {
    char ms[32];
    std::snprintf(ms, sizeof ms, "%.1f", render_ms);
    std::string title = std::string(kWindowTitle) + " | " + Name(variant) + " " + ms + " ms";
    if (!under_mouse.empty())
        title += " | " + under_mouse;
    return title;
}

} // namespace cgfs
