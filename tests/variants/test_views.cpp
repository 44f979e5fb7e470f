// --view: each view's pixels against values computed apart, at known pixels.

#include "chapter02_basic/arithmetic/intersect_ray_sphere_stable.h"
#include "chapter02_basic/intersect_ray_sphere.h"
#include "chapter02_basic/program/scene_file.h"
#include "chapter02_basic/variants/probe.h"
#include "chapter02_basic/variants/views.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <limits>

using namespace cgfs;
using namespace cgfs::view_colors;

namespace {

const Variant kDoubleBook{Precision::double_, Quadratic::book};
const Variant kExact{Precision::exact, Quadratic::book};

Scene Shipped(const std::string& name) {
    return LoadSceneFile(CGFS_SOURCE_DIR "/chapter02_basic/scenes/" + name + ".scene");
}

Canvas View_(View view, const Variant& variant, const Scene& scene, int Cw, int Ch,
             ViewStats* stats = nullptr) {
    Canvas canvas(Cw, Ch);
    RenderView(view, variant, scene, canvas, stats);
    return canvas;
}

Color At(const Canvas& c, int x, int y) {
    return c.At(ScreenX(c.Cw(), x), ScreenY(c.Ch(), y));
}

std::vector<Variant> EveryVariant() {
    return AllVariants();
}

} // namespace

TEST_CASE("views: names, the order V cycles, and every view on every variant and size") {
    CHECK(Name(View::regions) == "regions");
    CHECK(ParseView("discriminant") == View::discriminant);
    CHECK_FALSE(ParseView("Depth"));
    View v = View::image;
    std::vector<std::string> cycle;
    for (int i = 0; i < 6; ++i)
        cycle.push_back(Name(v = NextView(v)));
    CHECK(cycle == std::vector<std::string>{"viewport", "discriminant", "depth", "regions", "error",
                                            "image"});
    const Scene scene = Figure2_10Scene();
    for (View view : AllViews())
        for (const Variant& variant : EveryVariant())
            for (auto [Cw, Ch] : {std::pair{1, 1}, {3, 2}, {17, 5}}) {
                CAPTURE(Name(view));
                CAPTURE(Name(variant));
                const Canvas c = View_(view, variant, scene, Cw, Ch);
                CHECK(c.Pixels().size() == static_cast<std::size_t>(Cw * Ch));
            }
}

TEST_CASE("views: image is Listing 2-2's picture") {
    const Scene scene = Shipped("crossing");
    for (const Variant& variant : EveryVariant()) {
        Canvas image(31, 23);
        RenderVariant(variant, scene, image);
        CHECK(View_(View::image, variant, scene, 31, 23).Pixels() == image.Pixels());
    }
}

TEST_CASE("views: viewport is E1..E3's V as a ramp") {
    const Scene scene = Figure2_10Scene();
    for (const Variant& variant : EveryVariant()) {
        CAPTURE(Name(variant));
        const Canvas c = View_(View::viewport, variant, scene, 600, 600);
        // V = (0, -0.25, 1): red 255 (0 + 1/2) = 127.5 rounds up, green 255 (1/4) = 63.75.
        CHECK(At(c, 0, -150) == Color{128, 64, 128});
        // V = (-0.5, 299/600): red 0, green 255 (299/600 + 1/2) = 254.575.
        CHECK(At(c, -300, 299) == Color{0, 255, 128});
        CHECK(At(c, 299, -300) == Color{255, 0, 128});
    }
    // A wider viewport: the ramp spans [-Vw/2, Vw/2], whatever Vw is.
    Scene wide = scene;
    wide.Vw = 3.5;
    CHECK(At(View_(View::viewport, kDoubleBook, wide, 8, 8), 2, 0) ==
          Color{191, 128, 128}); // V_x = 0.875, 255 (0.875 / 3.5 + 1/2) = 191.25
}

TEST_CASE("views: discriminant counts the spheres each line meets, and marks tangents") {
    const Scene scene = Figure2_10Scene();
    for (const Variant& variant : EveryVariant()) {
        CAPTURE(Name(variant));
        const Canvas c = View_(View::discriminant, variant, scene, 600, 600);
        CHECK(At(c, 0, -150) == kMeets[1]);   // the probe: red 4, blue and green -16.75
        CHECK(At(c, -300, 299) == kMeets[0]); // a corner: every discriminant < 0
    }
    // The ray (0, 0, 1) grazes a sphere of center (1, 0, 2) and radius 1: b^2 - 4ac =
    // 16 - 16 = 0 exactly in every arithmetic. A second sphere on the axis is met.
    Scene tangent;
    tangent.spheres = {{{1, 0, 2}, 1, {1, 2, 3}}, {{0, 0, 9}, 1, {4, 5, 6}}};
    for (const Variant& variant : EveryVariant()) {
        CAPTURE(Name(variant));
        const Canvas c = View_(View::discriminant, variant, tangent, 9, 9);
        CHECK(At(c, 0, 0) == kTangent);
        CHECK(At(c, -4, 4) == kMeets[0]);
    }
    // The discriminant the view counts is Listing 2-5's: negative exactly where the
    // listing returns (inf, inf), and its roots come from it, on every pixel of each scene.
    for (const char* name : {"figure_2_10", "behind", "crossing", "wide", "telephoto"}) {
        CAPTURE(name);
        const Scene s = Shipped(name);
        const Canvas c = View_(View::discriminant, kDoubleBook, s, 40, 30);
        long mismatches = 0;
        ForEachCanvasPixel(40, 30, [&](int x, int y) {
            const auto p = ProbePixel<double, BookQuadratic>(s, 40, 30, x, y);
            int meets = 0;
            bool tangent_here = false;
            for (std::size_t i = 0; i < p.spheres.size(); ++i) {
                const auto& sp = p.spheres[i];
                const auto [t1, t2] = IntersectRaySphere(p.O, p.D, s.spheres[i]);
                mismatches +=
                    (sp.discriminant < 0) != (t1 == std::numeric_limits<double>::infinity() &&
                                              t2 == std::numeric_limits<double>::infinity());
                meets += sp.discriminant > 0;
                tangent_here = tangent_here || sp.discriminant == 0;
            }
            mismatches += !(At(c, x, y) == (tangent_here ? kTangent : kMeets[std::min(meets, 3)]));
        });
        CHECK(mismatches == 0);
    }
}

TEST_CASE("views: depth is closest_t through the documented scale") {
    const Scene scene = Figure2_10Scene();
    for (const Variant& variant : EveryVariant()) {
        CAPTURE(Name(variant));
        ViewStats stats;
        const Canvas c = View_(View::depth, variant, scene, 120, 120, &stats);
        // The range, from the probe of every pixel.
        double t_near = std::numeric_limits<double>::infinity(), t_far = 0;
        ForEachCanvasPixel(120, 120, [&](int x, int y) {
            const ProbeResult r = Probe(scene, 120, 120, x, y, variant);
            if (r.sphere >= 0) {
                t_near = std::min(t_near, double(r.t));
                t_far = std::max(t_far, double(r.t));
            }
        });
        CHECK(stats.t_near == t_near);
        CHECK(stats.t_far == t_far);
        // The probe's pixel, (0, -30) at 120 x 120: t = 36/17.
        const ProbeResult r = Probe(scene, 120, 120, 0, -30, variant);
        CHECK(double(r.t) == doctest::Approx(36.0 / 17).epsilon(1e-6));
        CHECK(At(c, 0, -30) == DepthColor(double(r.t), t_near, t_far));
        CHECK(At(c, -60, 59) == scene.background_color);
    }
    // The scale: light at t_near, dark at t_far, the geometric mean halfway.
    CHECK(DepthColor(2, 2, 8) == Color{230, 230, 230});
    CHECK(DepthColor(8, 2, 8) == Color{30, 30, 30});
    CHECK(DepthColor(4, 2, 8) == Color{130, 130, 130});
}

TEST_CASE("views: regions is Table 2-1's region of the smallest root") {
    // behind: every line meets the red sphere behind the camera, so the smallest root
    // is negative everywhere; no pixel is in the scene's region, though the image is green.
    const Scene behind = Shipped("behind");
    for (const Variant& variant : EveryVariant()) {
        CAPTURE(Name(variant));
        const Canvas c = View_(View::regions, variant, behind, 50, 50);
        CHECK(std::count(c.Pixels().begin(), c.Pixels().end(), kBehind) == 2500);
    }
    // crossing: each region from the probe's own roots, on every pixel.
    const Scene crossing = Shipped("crossing");
    const Canvas c = View_(View::regions, kDoubleBook, crossing, 60, 60);
    long mismatches = 0, before_plane = 0;
    ForEachCanvasPixel(60, 60, [&](int x, int y) {
        const auto p = ProbePixel<double, BookQuadratic>(crossing, 60, 60, x, y);
        double smallest = std::numeric_limits<double>::infinity();
        for (const auto& s : p.spheres)
            smallest = std::min({smallest, s.t1, s.t2});
        const Color want = smallest == std::numeric_limits<double>::infinity()
                               ? crossing.background_color
                           : smallest < 0 ? kBehind
                           : smallest < 1 ? kBeforePlane
                                          : kInScene;
        mismatches += !(At(c, x, y) == want);
        before_plane += want == kBeforePlane;
    });
    CHECK(mismatches == 0);
    CHECK(before_plane > 100); // the blue sphere and the part of the gray one before the plane
    // The exact regions agree on this scene, where no root is near 0 or 1.
    CHECK(View_(View::regions, kExact, crossing, 60, 60).Pixels() == c.Pixels());
    // t = 1 belongs to the scene (t_min is inclusive): a sphere whose nearest point is V.
    Scene touching;
    touching.spheres = {{{0, 0, 2}, 1, {1, 2, 3}}};
    for (const Variant& variant : EveryVariant())
        CHECK(At(View_(View::regions, variant, touching, 5, 5), 0, 0) == kInScene);
}

TEST_CASE("views: error paints exactly the pixels unlike the exact image") {
    for (const char* name : {"figure_2_10", "extreme/telephoto_1e8"}) {
        CAPTURE(name);
        const Scene scene = Shipped(name);
        Canvas exact(200, 200), book(200, 200);
        RenderVariant(kExact, scene, exact);
        RenderVariant(kDoubleBook, scene, book);
        ViewStats stats;
        const Canvas c = View_(View::error, kDoubleBook, scene, 200, 200, &stats);
        const long magenta = std::count(c.Pixels().begin(), c.Pixels().end(), kWrong);
        CHECK(magenta == DifferingPixels(book, exact));
        CHECK(stats.differing_pixels == magenta);
        for (std::size_t i = 0; i < c.Pixels().size(); ++i)
            if (!(c.Pixels()[i] == kWrong))
                CHECK(c.Pixels()[i] == Faded(exact.Pixels()[i]));
        // The exact variant: the exact image faded, no magenta.
        ViewStats none;
        const Canvas e = View_(View::error, kExact, scene, 200, 200, &none);
        CHECK(none.differing_pixels == 0);
        CHECK(std::count(e.Pixels().begin(), e.Pixels().end(), kWrong) == 0);
    }
    // telephoto_1e8 is where the book's formula fails: the test would see a difference.
    Canvas exact(200, 200), book(200, 200);
    RenderVariant(kExact, Shipped("extreme/telephoto_1e8"), exact);
    RenderVariant(kDoubleBook, Shipped("extreme/telephoto_1e8"), book);
    CHECK(DifferingPixels(book, exact) > 0);
    CHECK(Faded({255, 0, 10}) == Color{255, 127, 132});
}
