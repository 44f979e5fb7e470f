// The exact variant's discriminant, regions and depth views, whose filter decides what it can
// in floating point, against the same views with every decision made in rationals
// (docs/views.md): the same pixels and the same t_near and t_far on every scene.

#include "chapter02_basic/exact/depth.h"
#include "chapter02_basic/exact/exact_scene.h"
#include "chapter02_basic/exact/filter.h"
#include "chapter02_basic/exact/rational.h"
#include "chapter02_basic/variants/views.h"

#include "tests/written_scene.h"

#include "tests/exact_value.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace cgfs;

namespace {

const Variant kExact{Precision::exact, Quadratic::book};
const View kViews[] = {View::discriminant, View::regions, View::depth};

// The view as RenderView paints it on `threads`, checked against the rationals' view.
Canvas Checked(View view, const WrittenScene& s, int Cw, int Ch, int threads = 1) {
    CAPTURE(Name(view));
    CAPTURE(Cw);
    CAPTURE(Ch);
    Canvas fast(Cw, Ch), reference(Cw, Ch);
    ViewStats fast_stats, reference_stats;
    RenderView(view, kExact, s, fast, &fast_stats, RenderControl{threads, nullptr, nullptr});
    RenderExactViewUnfiltered(view, s, reference, &reference_stats);
    CHECK(DifferingPixels(fast, reference) == 0);
    CHECK(fast_stats.t_near == reference_stats.t_near);
    CHECK(fast_stats.t_far == reference_stats.t_far);
    return fast;
}

// How many of the pixels a sphere covers have a depth enclosure that misses the exact root,
// or doubles that miss the view's t; every such pixel also checks the filter's sphere and side.
// The enclosures are in W: long double in the view, double where long double is double.
template <typename W> long EnclosuresMissed(const WrittenScene& s, int Cw, int Ch, long* enclosed) {
    const ExactNumbers numbers = NumbersOf(s);
    const ExactFilter filter(s.scene, numbers, Cw, Ch);
    const ExactDepthIn<W> depth(numbers, Cw, Ch);
    const ExactScene exact(numbers, Cw, Ch);
    REQUIRE(filter.Applies());
    REQUIRE(depth.Applies());
    long missed = 0;
    ForEachCanvasPixel(Cw, Ch, [&](int x, int y) {
        int side = 0;
        const int sphere = filter.Trace(x, y, &side);
        if (sphere < 0)
            return;
        ExactRoot root;
        CHECK(exact.Trace(x, y, &root) == sphere);
        CHECK(root.s == side);
        const auto bounds = depth.Enclosure(x, y, sphere, side);
        if (!bounds)
            return;
        ++*enclosed;
        // low <= (beta + s sqrt(disc)) / a <= high, a > 0, decided exactly.
        const bool holds =
            SignPlusSqrt(root.beta - ExactValue(bounds->low) * root.a, root.s, root.disc) >= 0 &&
            SignPlusSqrt(root.beta - ExactValue(bounds->high) * root.a, root.s, root.disc) <= 0;
        const double t = static_cast<double>(RoundToLongDouble(root));
        const auto doubles = depth.Depth(x, y, sphere, side);
        missed += !holds || !(doubles->low <= t && t <= doubles->high);
    });
    return missed;
}

// n random spheres from a fixed seed, some around the camera, through a narrow viewport.
std::string RandomScene(unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> xy(-3, 3), z(-2, 30), r(0.05, 3), view(0.01, 2);
    std::ostringstream text;
    text.precision(17);
    const double v = view(random);
    text << "viewport_size = " << v << " x " << v << "\nprojection_plane_d = 1\n";
    for (int k = 0; k < 6; ++k)
        text << "sphere { center = (" << xy(random) * v << ", " << xy(random) * v << ", "
             << z(random) << ") radius = " << r(random) << " color = (" << k << ", 0, 0) }\n";
    return text.str();
}

} // namespace

TEST_CASE("exact views: depth's long double bounds hold every root the filter names") {
    long enclosed = 0, missed = 0;
    for (const auto& file : ShippedScenes()) {
        CAPTURE(file.filename().string());
        missed += EnclosuresMissed<long double>(Loaded(file), 48, 36, &enclosed);
    }
    for (unsigned seed = 1; seed <= 40; ++seed) {
        CAPTURE(seed);
        missed += EnclosuresMissed<long double>(Parsed(RandomScene(seed)), 24, 18, &enclosed);
    }
    CHECK(missed == 0);
    CHECK(enclosed > 20000); // most covered pixels are enclosed
}

TEST_CASE("exact views: depth's bounds in double, as where long double is double, hold too") {
    long enclosed = 0, missed = 0, pinned = 0, covered = 0;
    for (const auto& file : ShippedScenes()) {
        CAPTURE(file.filename().string());
        missed += EnclosuresMissed<double>(Loaded(file), 48, 36, &enclosed);
    }
    for (unsigned seed = 1; seed <= 40; ++seed) {
        CAPTURE(seed);
        missed += EnclosuresMissed<double>(Parsed(RandomScene(seed)), 24, 18, &enclosed);
    }
    CHECK(missed == 0);
    CHECK(enclosed > 20000);
    // In double, the bounds widened by 4u either side never meet in one double: each depth
    // goes on to the chosen sphere's rational root. In x87's or quad's long double most meet.
    const WrittenScene figure = Loaded(CGFS_SOURCE_DIR "/chapter02_basic/scenes/figure_2_10.scene");
    const ExactNumbers numbers = NumbersOf(figure);
    const ExactFilter filter(figure.scene, numbers, 60, 60);
    const ExactDepthIn<double> narrow(numbers, 60, 60);
    const ExactDepthIn<long double> wide(numbers, 60, 60);
    long pinned_wide = 0;
    ForEachCanvasPixel(60, 60, [&](int x, int y) {
        int side = 0;
        const int sphere = filter.Trace(x, y, &side);
        if (sphere < 0)
            return;
        ++covered;
        const auto a = narrow.Depth(x, y, sphere, side), b = wide.Depth(x, y, sphere, side);
        pinned += a && a->low == a->high;
        pinned_wide += b && b->low == b->high;
    });
    CHECK(pinned == 0);
    if (std::numeric_limits<long double>::digits > std::numeric_limits<double>::digits)
        CHECK(pinned_wide > covered * 8 / 10); // 1,576 of 1,813 in x87
    else
        CHECK(pinned_wide == 0);
}

TEST_CASE("exact views: the rationals' pixels on every shipped and extreme scene") {
    const std::vector<std::filesystem::path> files = ShippedScenes();
    REQUIRE(files.size() == 17);
    for (const auto& file : files) {
        CAPTURE(file.filename().string());
        const WrittenScene s = Loaded(file);
        for (View view : kViews)
            for (auto [Cw, Ch] : {std::pair{1, 1}, {9, 7}, {48, 36}})
                Checked(view, s, Cw, Ch);
    }
}

TEST_CASE("exact views: the unfiltered views' pixels on the adversarial scenes") {
    for (const auto& file : ScenesIn(CGFS_TEST_SCENES_DIR)) {
        CAPTURE(file.filename().string());
        const WrittenScene s = Loaded(file);
        for (View view : kViews)
            Checked(view, s, 2, 2); // up to 10,000 spheres, each in rationals for the check
    }
}

TEST_CASE("exact views: the signs the filter cannot call, settled in rationals") {
    SUBCASE("tangent rays: disc = 0 exactly") {
        // x = 3/4 z touches the sphere of center (0, 0, 4), radius 2.4: pixel (3, 0) of 8 x 8.
        const WrittenScene s =
            Parsed("viewport_size = 2 x 2\nprojection_plane_d = 1\n"
                   "sphere { center = (0, 0, 4) radius = 2.4 color = (255, 0, 0) }\n");
        const Canvas c = Checked(View::discriminant, s, 8, 8);
        CHECK(c.At(ScreenX(8, 3), ScreenY(8, 0)) == view_colors::kTangent);
        CHECK(c.At(ScreenX(8, 0), ScreenY(8, 0)) == DiscriminantColor(255)); // through the center
        Checked(View::regions, s, 8, 8);
        Checked(View::depth, s, 8, 8);
    }
    SUBCASE("the camera on a sphere, beta = 0: a double root at t = 0") {
        // Center (1, 0, 0), radius 1: c = 0, and the rays of column x = 0 have beta = 0.
        const WrittenScene s =
            Parsed("viewport_size = 1 x 1\nprojection_plane_d = 1\n"
                   "sphere { center = (1, 0, 0) radius = 1 color = (255, 0, 0) }\n");
        const Canvas c = Checked(View::regions, s, 9, 9);
        // Roots 0 and 2 beta / a: the smaller is 2 beta / a < 0 left of x = 0, 0 from there on.
        CHECK(c.At(ScreenX(9, -2), ScreenY(9, 0)) == view_colors::kBehind);
        CHECK(c.At(ScreenX(9, 0), ScreenY(9, 0)) == view_colors::kBeforePlane);
        CHECK(c.At(ScreenX(9, 2), ScreenY(9, 0)) == view_colors::kBeforePlane);
        Checked(View::discriminant, s, 9, 9);
        Checked(View::depth, s, 9, 9);
    }
    SUBCASE("the smaller root at exactly t = 1: f(1) = 0") {
        // Center (0, 0, 3), radius 2: the middle ray (0, 0, 1) enters at t = 1, leaves at 5.
        const WrittenScene s =
            Parsed("viewport_size = 1 x 1\nprojection_plane_d = 1\n"
                   "sphere { center = (0, 0, 3) radius = 2 color = (255, 0, 0) }\n");
        const Canvas c = Checked(View::regions, s, 9, 9);
        CHECK(c.At(ScreenX(9, 0), ScreenY(9, 0)) == view_colors::kInScene);
        ViewStats stats;
        Canvas depth(9, 9);
        RenderView(View::depth, kExact, s, depth, &stats, {});
        CHECK(stats.t_near == 1.0);
        Checked(View::depth, s, 9, 9);
    }
    SUBCASE("the smaller root a hair below t = 1: f(1) < 0, too close for double") {
        // The radius as written is 2 + 10^-19 (its double is 2): f(1) = 4 - r^2 < 0, so the
        // middle ray enters just before the plane.
        const WrittenScene s = Parsed("viewport_size = 1 x 1\nprojection_plane_d = 1\n"
                                      "sphere { center = (0, 0, 3) radius = 2.0000000000000000001 "
                                      "color = (255, 0, 0) }\n");
        const Canvas c = Checked(View::regions, s, 9, 9);
        CHECK(c.At(ScreenX(9, 0), ScreenY(9, 0)) == view_colors::kBeforePlane);
        CHECK(c.At(ScreenX(9, 1), ScreenY(9, 0)) == view_colors::kInScene);
    }
    SUBCASE("the camera on a sphere, a root at t = 1 beyond the one at t = 0") {
        const WrittenScene s = Parsed("viewport_size = 1.26 x 1.26\nprojection_plane_d = 0.63\n"
                                      "sphere { center = (-1.08, 0, -0.45) radius = 1.17 "
                                      "color = (255, 0, 0) }\n");
        const Canvas c = Checked(View::regions, s, 2, 2);
        CHECK(c.At(ScreenX(2, -1), ScreenY(2, 0)) == view_colors::kBeforePlane);
        Checked(View::regions, s, 31, 17);
        Checked(View::depth, s, 31, 17);
    }
    SUBCASE("the camera inside spheres, and spheres behind it") {
        const WrittenScene s =
            Parsed("viewport_size = 2 x 2\nprojection_plane_d = 1\n"
                   "sphere { center = (0.3, -0.2, 0.5) radius = 4 color = (1, 1, 1) }\n"
                   "sphere { center = (0.5, 0.5, 2) radius = 0.5 color = (2, 2, 2) }\n"
                   "sphere { center = (0, 0, -5) radius = 1 color = (3, 3, 3) }\n");
        for (View view : kViews)
            Checked(view, s, 21, 15, 3);
    }
}
