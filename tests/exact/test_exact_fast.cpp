// RenderExactFast against RenderExact, the reference: the same image on every shipped,
// extreme and adversarial scene at several sizes, and on scenes made to defeat the
// footprints; and the footprints themselves against the pixels each sphere truly covers.

#include "chapter02_basic/exact/exact_numbers.h"
#include "chapter02_basic/exact/fast/footprint.h"
#include "chapter02_basic/exact/fast/lanes.h"
#include "chapter02_basic/exact/fast/render_exact_fast.h"

#include "tests/written_scene.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace cgfs;

namespace {

// How many pixels of the fast image differ from the reference's, on Cw x Ch.
long FastAgainstReference(const WrittenScene& s, int Cw, int Ch, int threads = 1) {
    Canvas reference(Cw, Ch), fast(Cw, Ch);
    RenderExact(s, reference, nullptr, {});
    RenderExactFast(s, fast, nullptr, RenderControl{threads, nullptr, nullptr});
    return DifferingPixels(reference, fast);
}

std::string SphereText(double x, double y, double z, double r, int k) {
    std::ostringstream out;
    out.precision(17);
    out << "sphere { center = (" << x << ", " << y << ", " << z << ") radius = " << r
        << " color = (" << k % 256 << ", " << (k / 256) % 256 << ", 90) }\n";
    return out.str();
}

// n random spheres from a fixed seed, overlapping freely, some around and behind the camera.
std::string RandomSpheres(int n, unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> xy(-6, 6), z(-3, 20), r(0.05, 1.5);
    std::string text = "viewport_size = 1 x 1\nprojection_plane_d = 1\n";
    for (int k = 0; k < n; ++k) {
        const double sx = xy(random), sy = xy(random), sz = z(random), sr = r(random);
        text += SphereText(sx, sy, sz, sr, k + 1);
    }
    return text;
}

} // namespace

TEST_CASE("exact fast: the reference image on every shipped and extreme scene") {
    const std::vector<std::filesystem::path> files = ShippedScenes();
    REQUIRE(files.size() == 17);
    for (const auto& file : files) {
        const WrittenScene s = Loaded(file);
        for (auto item : {std::pair{1, 1}, {2, 1}, {1, 3}, {9, 7}, {64, 48}, {101, 75}}) {
            const auto& Cw = std::get<0>(item);
            const auto& Ch = std::get<1>(item);
            CAPTURE(file.filename().string());
            CAPTURE(Cw);
            CAPTURE(Ch);
            CHECK(FastAgainstReference(s, Cw, Ch) == 0);
        }
    }
}

TEST_CASE("exact fast: the reference image on the adversarial scenes, 3 threads") {
    for (const auto& file : ScenesIn(CGFS_TEST_SCENES_DIR)) {
        CAPTURE(file.filename().string());
        CHECK(FastAgainstReference(Loaded(file), 17, 13, 3) == 0);
    }
}

TEST_CASE("exact fast: scenes made to defeat the footprints") {
    const std::string view = "viewport_size = 2 x 2\nprojection_plane_d = 1\n";
    SUBCASE("the camera inside a sphere, and a sphere inside that one") {
        const WrittenScene s =
            Parsed(view + SphereText(0.3, -0.2, 0.5, 4, 1) + SphereText(0.5, 0.5, 2, 0.5, 2));
        CHECK(FastAgainstReference(s, 40, 30) == 0);
    }
    SUBCASE("a sphere behind the camera, one reaching behind it, one touching z = d") {
        const WrittenScene s =
            Parsed(view + SphereText(0, 0, -5, 1, 1) + SphereText(1, 0.5, 0.5, 1.5, 2) +
                   SphereText(-1, -1, 0.5, 0.5, 3));
        CHECK(FastAgainstReference(s, 41, 31) == 0);
    }
    SUBCASE("a sphere crossing the projection plane") {
        const WrittenScene s = Parsed(view + SphereText(0.2, 0.1, 1, 0.75, 1));
        CHECK(FastAgainstReference(s, 40, 40) == 0);
    }
    SUBCASE("rays tangent at the footprint's edges") {
        // x = 3/4 z and y = -3/4 z touch the sphere of center (0, 0, 4), radius 2.4: the
        // pixels x = 3 and y = -3 of an 8 x 8 canvas (D = (x / 4, y / 4, 1)).
        const WrittenScene s =
            Parsed(view + "sphere { center = (0, 0, 4) radius = 2.4 color = (255, 0, 0) }\n");
        Canvas reference(8, 8);
        RenderExact(s, reference, nullptr, {});
        CHECK(reference.At(ScreenX(8, 3), ScreenY(8, 0)) == Color{255, 0, 0});
        CHECK(reference.At(ScreenX(8, 0), ScreenY(8, -3)) == Color{255, 0, 0});
        const ExactNumbers n = NumbersOf(s);
        const Footprint f = FootprintOf(n.spheres[0], n.Vw, n.Vh, n.d, 8, 8);
        CHECK(f.x0 == -3);
        CHECK(f.x1 == 3);
        CHECK(f.y0 == -3);
        CHECK(f.y1 == 3);
        CHECK(FastAgainstReference(s, 8, 8) == 0);
    }
    SUBCASE("the camera on a sphere: a root at exactly t = 1 left of the center") {
        // c = 0, and pixel (-1, 0) meets the sphere at t = 1 exactly: a bound built from
        // signed values instead of magnitudes took f(1) > 0 as certain there.
        const WrittenScene s = Parsed("viewport_size = 1.26 x 1.26\nprojection_plane_d = 0.63\n"
                                      "sphere { center = (-1.08, 0, -0.45) radius = 1.17 "
                                      "color = (255, 0, 0) }\n");
        Canvas fast(2, 2);
        RenderExactFast(s, fast, nullptr, {});
        CHECK(fast.At(ScreenX(2, -1), ScreenY(2, 0)) == Color{255, 0, 0});
        CHECK(FastAgainstReference(s, 2, 2) == 0);
        CHECK(FastAgainstReference(s, 31, 17) == 0);
    }
    SUBCASE("negative radii, which the listings square") {
        WrittenScene s = Loaded(CGFS_SOURCE_DIR "/chapter02_basic/scenes/figure_2_10.scene");
        for (std::size_t i = 0; i < s.scene.spheres.size(); ++i) {
            s.scene.spheres[i].radius = -s.scene.spheres[i].radius;
            s.decimals->spheres[i][3].negative = true;
        }
        s.scene.spheres.push_back({{0, 0, 1}, -0.5, {9, 9, 9}});
        s.decimals->spheres.push_back(
            {*ParseDecimal("0"), *ParseDecimal("0"), *ParseDecimal("1"), *ParseDecimal("-0.5")});
        CHECK(FastAgainstReference(s, 64, 48) == 0);
        Canvas reference(33, 25), fast(33, 25);
        RenderExact(s, reference, nullptr, {});
        RenderExactFast(s, fast, nullptr, {}, FastExactSteps{false, false, 0});
        CHECK(DifferingPixels(reference, fast) == 0);
    }
    SUBCASE("1000 random spheres") {
        CHECK(FastAgainstReference(Parsed(RandomSpheres(1000, 7)), 48, 36, 2) == 0);
    }
}

TEST_CASE("exact fast: a footprint holds every pixel its sphere covers, and inside the canvas "
          "its box is no more than one pixel wider") {
    const std::string root = CGFS_SOURCE_DIR "/chapter02_basic/scenes";
    std::vector<std::pair<std::string, WrittenScene>> scenes;
    for (const std::string name : {"figure_2_10", "telephoto", "wide", "crossing", "behind"})
        scenes.emplace_back(name, Loaded(root + "/" + name + ".scene"));
    // Figure 2-10 seen whole through a 4 x 3 viewport, square pixels on 120 x 90: every
    // footprint inside the canvas, with its corners cut.
    WrittenScene whole = scenes.front().second;
    whole.scene.Vw = 4, whole.scene.Vh = 3;
    whole.decimals->Vw = *ParseDecimal("4"), whole.decimals->Vh = *ParseDecimal("3");
    scenes.emplace_back("figure_2_10 through 4 x 3", whole);
    int inside = 0, cut = 0;
    for (const auto& item : scenes) {
        const auto& name = std::get<0>(item);
        const auto& s = std::get<1>(item);
        const ExactNumbers n = NumbersOf(s);
        const int Cw = 120, Ch = 90;
        for (std::size_t i = 0; i < s.scene.spheres.size(); ++i) {
            CAPTURE(name);
            CAPTURE(i);
            // The sphere alone, so that every pixel it offers a root t >= 1 shows it.
            WrittenScene alone = s;
            alone.scene.spheres = {s.scene.spheres[i]};
            alone.scene.spheres[0].color = {1, 2, 3};
            alone.decimals->spheres = {s.decimals->spheres[i]};
            Canvas image(Cw, Ch);
            RenderExact(alone, image);
            const Footprint f = FootprintOf(n.spheres[i], n.Vw, n.Vh, n.d, Cw, Ch);
            struct {
                int x0, x1, y0, y1;
            } hits{Cw, -Cw, Ch, -Ch}; // the pixels' own bounding box
            long outside = 0;         // pixels covered but outside the octagon
            ForEachCanvasPixel(Cw, Ch, [&](int x, int y) {
                if (image.At(ScreenX(Cw, x), ScreenY(Ch, y)) == Color{1, 2, 3}) {
                    hits.x0 = std::min(hits.x0, x), hits.x1 = std::max(hits.x1, x);
                    hits.y0 = std::min(hits.y0, y), hits.y1 = std::max(hits.y1, y);
                    outside += !f.Meets(x, x, y, y);
                }
            });
            CHECK(outside == 0);
            if (hits.x0 > hits.x1) {
                CHECK(f.Empty());
                continue;
            }
            CHECK(f.x0 <= hits.x0);
            CHECK(f.x1 >= hits.x1);
            CHECK(f.y0 <= hits.y0);
            CHECK(f.y1 >= hits.y1);
            // Cut by the canvas's edge, a box is that of the whole ellipse: looser.
            if (f.x0 == -(Cw / 2) || f.x1 == (Cw - 1) / 2 || f.y0 == -(Ch / 2) ||
                f.y1 == (Ch - 1) / 2)
                continue;
            ++inside;
            // With square pixels the cuts at x + y and x - y take the box's corners off a
            // round footprint.
            if (n.Vw * Ch == n.Vh * Cw) {
                ++cut;
                CHECK_FALSE(f.Meets(f.x1, f.x1, f.y1, f.y1));
                CHECK_FALSE(f.Meets(f.x0, f.x0, f.y0, f.y0));
            }
            CHECK(f.x0 >= hits.x0 - 1);
            CHECK(f.x1 <= hits.x1 + 1);
            CHECK(f.y0 >= hits.y0 - 1);
            CHECK(f.y1 <= hits.y1 + 1);
        }
    }
    CHECK(inside >= 5);
    CHECK(cut >= 3);
}

TEST_CASE("exact fast: tiles no footprint touches are background without a ray") {
    const WrittenScene s = Loaded(CGFS_SOURCE_DIR "/chapter02_basic/scenes/figure_2_10.scene");
    Canvas canvas(600, 600);
    ExactImageStats stats;
    RenderExactFast(s, canvas, &stats, {});
    CHECK(stats.pixels == 600u * 600u);
    CHECK(stats.by_footprint + stats.by_filter + stats.by_sifting + stats.by_double_double +
              stats.pixels_settled_exactly ==
          stats.pixels);
    // The three boxes, in whole tiles, leave 42% of the canvas to the background.
    CHECK(stats.by_footprint > 600u * 600u * 2 / 5);
    // Fewer spheres per pixel leave the later stages no more pixels than the reference's.
    ExactImageStats reference;
    RenderExact(s, canvas, &reference, {});
    CHECK(stats.pixels_settled_exactly <= reference.pixels_settled_exactly);
    CHECK(stats.by_filter + stats.by_footprint >= reference.by_filter);
}

TEST_CASE("exact fast: every step left out, and every lane width, renders the same image") {
    const std::string root = CGFS_SOURCE_DIR "/chapter02_basic/scenes";
    const std::vector<WrittenScene> scenes = {
        Loaded(root + "/figure_2_10.scene"), Loaded(root + "/extreme/tangent_rays.scene"),
        Loaded(root + "/extreme/inside_sphere.scene"), Parsed(RandomSpheres(200, 11))};
    for (const WrittenScene& s : scenes) {
        Canvas reference(57, 43);
        RenderExact(s, reference, nullptr, {});
        for (bool footprints : {false, true})
            for (bool convex_tiles : {false, true})
                for (int lanes : {2, 4, 8}) {
                    CAPTURE(footprints);
                    CAPTURE(convex_tiles);
                    CAPTURE(lanes);
                    Canvas fast(57, 43);
                    RenderExactFast(s, fast, nullptr, {},
                                    FastExactSteps{footprints, convex_tiles, lanes});
                    CHECK(DifferingPixels(reference, fast) == 0);
                }
    }
    // The widths this machine runs, as asked for; 2 runs everywhere.
    CHECK(LaneWidth(2) == 2);
    CHECK(LaneWidth(1) == 2);
    CHECK(LaneWidth(4) <= 4);
    CHECK(LaneWidth(0) == LaneWidth(8));
}
