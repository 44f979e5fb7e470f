#pragma once
// The window's live controls, apart from SDL so that tests can check them:
// which variant a key switches to, the title and the strip's lines.

#include "chapter02_basic/scene.h"
#include "chapter02_basic/square/fill.h"
#include "chapter02_basic/variants/probe.h"
#include "chapter02_basic/variants/variant.h"
#include "chapter02_basic/variants/views.h"

#include <optional>
#include <string>
#include <vector>

namespace cgfs {

// P: the next precision (float, double, long-double, exact, around) whose
// range holds the scene; F: the other formula for the roots.
Variant NextPrecision(const Variant& variant, const Scene& scene);
Variant NextQuadratic(const Variant& variant);
// A: the next fill of the pixel's square (corner, center, N x N, predominant, average,
// around), skipping center and N x N under exact, which traces no rays; N x N is 4 x 4 unless
// the command line chose another N.
Fill NextFill(const Fill& fill, const Variant& variant, int grid_side = 4);

// "Chapter 2: Basic Raytracing | double/book | image | Figure 2-10 | 5.4 ms": the variant
// first, so that a window manager that cuts the title short keeps it.
// Without a time (none rendered yet, or --no-times) the title ends at the scene.
// A fill other than the book's corner ray follows the image view: "image, fill average".
std::string WindowTitle(const Variant& variant, View view, const std::string& scene_name,
                        std::optional<double> render_ms, const Fill& fill = {});

// What the strip shows; each entry is one line before wrapping.
struct StripState {
    std::string scene_name; // the file's name, or "Figure 2-10"
    Variant variant;
    View view = View::image;
    Fill fill; // the image view's fill
    ViewStats stats;
    double render_ms = 0;
    bool times = true;              // false: no time or rays per second (--no-times)
    long rays = 0;                  // Cw * Ch
    std::vector<std::string> probe; // StripProbe's lines for the pixel under the mouse
    std::string error;              // the last reload's error, if it failed
    bool shown = true;              // false until the first render is on the screen
    std::string notice;             // what the last key did, or why it did nothing
    std::string diagram;            // G: the diagram's legend, in place of the view's
};
std::vector<std::string> StripLines(const StripState& state);

// The pixel's values that the strip shows, from the report --probe prints (so both
// always agree): C, V, the field of view, and for the sphere TraceRay chose a, b, c,
// the discriminant, t1, t2 and the color, or the background.
std::vector<std::string> StripProbe(const ProbeReport& report);

} // namespace cgfs
