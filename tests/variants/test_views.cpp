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

TEST_CASE("views: discriminant is 1 - (h/r)^2 of the nearest sphere met, tangents ringed") {
    // The ramp's ends and its middle.
    CHECK(DiscriminantColor(0) == kRampLow);
    CHECK(DiscriminantColor(255) == kRampHigh);
    CHECK(DiscriminantColor(128) == Color{132, 130, 123}); // red (250 127 + 15 128 + 127) / 255
    CHECK(DiscriminantLevel(0.5L) == 128);
    CHECK(DiscriminantLevel(1) == 255);
    CHECK(DiscriminantLevel(-1e-30L) == 0);
    const Scene scene = Figure2_10Scene();
    for (const Variant& variant : EveryVariant()) {
        CAPTURE(Name(variant));
        const Canvas c = View_(View::discriminant, variant, scene, 600, 600);
        // The probe's ray D = (0, -1/4, 1) passes the red sphere's center (0, -1, 3) at
        // h^2 = |C x D|^2 / |D|^2 = (1/16) / (17/16) = 1/17 of r^2 = 1: v = 16/17, level
        // floor(256 * 16/17) = 240.
        CHECK(At(c, 0, -150) == DiscriminantColor(240));
        // Through the center, V = (0, -1/3, 1): v = 1 but for V_y's rounding.
        CHECK(At(c, 0, -200) == DiscriminantColor(255));
        CHECK(At(c, -300, 299) == kMisses); // a corner: every discriminant < 0
    }
    // The ray (0, 0, 1) grazes a sphere of center (1, 0, 2) and radius 1: b^2 - 4ac =
    // 16 - 16 = 0 exactly in every arithmetic. Orange, and ringed at radius 4.
    Scene tangent;
    tangent.spheres = {{{1, 0, 2}, 1, {1, 2, 3}}};
    for (const Variant& variant : EveryVariant()) {
        CAPTURE(Name(variant));
        const Canvas c = View_(View::discriminant, variant, tangent, 17, 17);
        CHECK(At(c, 0, 0) == kTangent);
        CHECK(At(c, 0, 4) == kTangent);
        CHECK(At(c, -4, 0) == kTangent);
        CHECK(At(c, 3, 3) == kTangent); // 18: within (3.5^2, 4.5^2)
        CHECK_FALSE(At(c, 0, 2) == kTangent);
        CHECK_FALSE(At(c, -8, 8) == kTangent);
    }
    // Two spheres on the axis: the line meets both; the view shows the nearer center's.
    Scene two;
    two.spheres = {{{0, 0, 9}, 3, {4, 5, 6}}, {{0, 0, 4}, 1, {1, 2, 3}}};
    for (const Variant& variant : EveryVariant()) {
        CAPTURE(Name(variant));
        // Pixel (2, 0) of 9 x 9: D = (2/9, 0, 1), |D|^2 = 85/81. Sphere 1 (z = 4): h^2 =
        // 16 (4/81) / (85/81) = 64/85, v = 21/85, level 63; sphere 0 (z = 9) would give 1 - 36/85.
        const Canvas c = View_(View::discriminant, variant, two, 9, 9);
        CHECK(At(c, 2, 0) == DiscriminantColor(63));
    }
    // The view is Listing 2-5's discriminant: no pixel where the listing returns (inf, inf)
    // for every sphere has a ramp color, none where it returns a root is near-white, and
    // the orange pixels are the tangents (the probe's discriminant exactly 0) and their rings.
    for (const std::string name : {"figure_2_10", "behind", "crossing", "wide", "telephoto"}) {
        CAPTURE(name);
        const Scene s = Shipped(name);
        const Canvas c = View_(View::discriminant, kDoubleBook, s, 40, 30);
        std::vector<std::pair<int, int>> tangents;
        long mismatches = 0;
        ForEachCanvasPixel(40, 30, [&](int x, int y) {
            const auto p = ProbePixel<double, BookQuadratic>(s, 40, 30, x, y);
            bool misses = true;
            for (std::size_t i = 0; i < p.spheres.size(); ++i) {
                const auto [t1, t2] = IntersectRaySphere(p.O, p.D, s.spheres[i]);
                misses = misses && t1 == std::numeric_limits<double>::infinity() &&
                         t2 == std::numeric_limits<double>::infinity();
                if (p.spheres[i].discriminant == 0)
                    tangents.push_back({x, y});
            }
            const Color at = At(c, x, y);
            if (!(at == kTangent))
                mismatches += misses != (at == kMisses);
        });
        CHECK(mismatches == 0);
        long stray = 0;
        ForEachCanvasPixel(40, 30, [&](int x, int y) {
            const bool near = std::any_of(tangents.begin(), tangents.end(), [&](auto t) {
                const int dx = x - t.first, dy = y - t.second;
                return dx * dx + dy * dy <= 20; // within the ring, radius 4.5
            });
            stray += At(c, x, y) == kTangent && !near;
        });
        CHECK(stray == 0);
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

TEST_CASE("views: the progress of a view of several passes counts up once, to the end") {
    const Scene scene = Figure2_10Scene();
    for (const View view : {View::depth, View::error})
        for (const Variant& variant : {kDoubleBook, kExact}) {
            CAPTURE(Name(view));
            CAPTURE(Name(variant));
            std::vector<double> seen;
            RenderControl control;
            control.progress = [&](double f) { seen.push_back(f); };
            Canvas canvas(64, 48);
            RenderView(view, variant, scene, canvas, nullptr, control);
            // Each pass reports at least its end; the first pass's is a third of the whole.
            REQUIRE(seen.size() >= 2);
            CHECK(std::is_sorted(seen.begin(), seen.end()));
            CHECK(seen.front() >= 0);
            CHECK(seen.front() < 0.5);
            CHECK(seen.back() == 1);
        }
}
