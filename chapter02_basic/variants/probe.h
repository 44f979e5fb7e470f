#pragma once
// --probe X,Y: every value the chapter computes for one canvas pixel, and the
// few the window's title shows for the pixel under the mouse.

#include "chapter02_basic/arithmetic/quadratic_coefficients.h"
#include "chapter02_basic/canvas_to_viewport.h"
#include "chapter02_basic/exact/probe_report.h"
#include "chapter02_basic/exact/written_scene.h"
#include "chapter02_basic/scene.h"
#include "chapter02_basic/variants/variant.h"
#include "common/canvas.h"

#include <iosfwd>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace cgfs {

// Listing 2-5's values for one sphere, for the ray through the probed pixel.
template <typename T> struct SphereProbe {
    RaySphereQuadratic<T> quadratic; // CO, a, b, c (E9, E11)
    T discriminant;                  // the formula's own, b^2 - 4ac for the book's
    T t1, t2;                        // what the formula returns (E13)
    bool t1_in_range, t2_in_range;   // Listing 2-4's t in [t_min, t_max]
    bool t1_closer, t2_closer;       // ...and t < closest_t as it stood: t became closest_t
};

// Listing 2-2 to 2-5 for canvas pixel (Cx, Cy), every intermediate kept.
template <typename T> struct PixelProbe {
    int Cx, Cy, Sx, Sy;
    Vec3<T> O, V, D;
    T t_min, t_max;
    std::vector<SphereProbe<T>> spheres;
    int closest_sphere; // index into scene.spheres; -1 for NULL, the background
    T closest_t;
    Color color;
};

// Listing 2-5's b*b - 4*a*c, copied: TEST_CASE("probe: on every shipped scene...") checks it.
// StableDiscriminant's signature, so that either fills ProbePixel.
template <typename T> T BookDiscriminant(const RaySphereQuadratic<T>& q, Vec3<T>, const Sphere&) {
    return q.b * q.b - 4 * q.a * q.c;
}

// The discriminant that Formula's IntersectRaySphere computes, on its own.
template <typename Formula, typename T>
T DiscriminantOf(const RaySphereQuadratic<T>& q, Vec3<T> D, const Sphere& sphere) {
    if constexpr (std::is_same_v<Formula, StableQuadratic>)
        return StableDiscriminant(q, D, sphere);
    else
        return BookDiscriminant(q, D, sphere);
}

// The chapter's field of view along a side of the viewport, in degrees: the angle
// 2 atan(side / 2d) that the viewport's edges make at the camera (53.13 for 1 and d = 1).
double FieldOfViewDegrees(double side, double d);

// A probed pixel that is not on the canvas; what() names the canvas's ranges.
struct PixelOffCanvas : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

// Throws PixelOffCanvas (exit 2 on the command line) unless OnCanvas(Cw, Ch, x, y).
void CheckProbeCoordinates(int Cw, int Ch, int x, int y);

// Listing 2-2's body for one pixel with one formula's IntersectRaySphere and discriminant,
// Listing 2-4's choice copied to keep each root's test, which TraceRay does not return.
template <typename T, typename Formula>
PixelProbe<T> ProbePixel(const Scene& scene, int Cw, int Ch, int x, int y) {
    CheckProbeCoordinates(Cw, Ch, x, y);
    PixelProbe<T> p{};
    std::tie(p.Cx, p.Cy, p.Sx, p.Sy) = std::tuple(x, y, ScreenX(Cw, x), ScreenY(Ch, y));
    p.O = Vec3<T>(0, 0, 0);
    p.V = CanvasToViewport<T>(x, y, Cw, Ch, scene);
    p.D = p.V - p.O;
    p.t_min = T(1);
    p.t_max = std::numeric_limits<T>::infinity();
    p.closest_sphere = -1;
    p.closest_t = std::numeric_limits<T>::infinity();
    for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
        const Sphere& sphere = scene.spheres[i];
        SphereProbe<T> s{};
        s.quadratic = QuadraticCoefficients(p.O, p.D, sphere);
        s.discriminant = DiscriminantOf<Formula>(s.quadratic, p.D, sphere);
        std::tie(s.t1, s.t2) = Formula::IntersectRaySphere(p.O, p.D, sphere);
        // Listing 2-4's tests, copied: "probe: the chosen sphere is TraceRay's" keeps them equal.
        s.t1_in_range = p.t_min <= s.t1 && s.t1 <= p.t_max;
        s.t2_in_range = p.t_min <= s.t2 && s.t2 <= p.t_max;
        s.t1_closer = s.t1_in_range && s.t1 < p.closest_t;
        if (s.t1_closer) {
            p.closest_t = s.t1;
            p.closest_sphere = static_cast<int>(i);
        }
        s.t2_closer = s.t2_in_range && s.t2 < p.closest_t;
        if (s.t2_closer) {
            p.closest_t = s.t2;
            p.closest_sphere = static_cast<int>(i);
        }
        p.spheres.push_back(s);
    }
    p.color = p.closest_sphere < 0
                  ? scene.background_color
                  : scene.spheres[static_cast<std::size_t>(p.closest_sphere)].color;
    return p;
}

// What the window's title shows for the pixel under the mouse: one ray, no text.
struct ProbeResult {
    int Cx = 0, Cy = 0;
    int sphere = -1; // index into scene.spheres; -1 for the background
    // The variant's closest_t widened to long double, which rounds nothing; for --precision
    // exact the true root rounded to the nearest long double; inf for the background.
    long double t = std::numeric_limits<long double>::infinity();
    Color color;
};

// The variant's choice for canvas pixel (x, y); throws PixelOffCanvas off the canvas. exact
// takes the scene as written, as RenderVariant does.
ProbeResult Probe(const WrittenScene& scene, int Cw, int Ch, int x, int y, const Variant& variant);

// "C = (0, -150): sphere 0, t = 2.1176470588235294" or "C = (0, 299): background",
// t with the digits that round-trip in the variant's precision.
std::string ProbeSummary(const ProbeResult& result, const Variant& variant);

// The report of canvas pixel (x, y) of a Cw x Ch canvas, in the variant's arithmetic;
// throws PixelOffCanvas off the canvas. exact takes the scene as written.
ProbeReport Report(const WrittenScene& scene, int Cw, int Ch, int x, int y, const Variant& variant);

// The report as --probe prints it: one named value a line, the values in one column.
void PrintProbe(std::ostream& out, const ProbeReport& report);

// Prints the probe of canvas pixel (x, y) (the book's centered coordinates)
// of a Cw x Ch canvas, computed with the variant's arithmetic; one named value
// a line. Throws PixelOffCanvas, before printing anything, when (x, y) is off the canvas.
// exact takes the scene as written, as RenderVariant does.
void PrintProbe(std::ostream& out, const WrittenScene& scene, int Cw, int Ch, int x, int y,
                const Variant& variant);

} // namespace cgfs
