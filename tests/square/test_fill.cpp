// The fills: names, the sampled fills against Listing 2-4, one image on every thread count.

#include "chapter02_basic/render.h"
#include "chapter02_basic/square/fill.h"
#include "chapter02_basic/square/render_fill.h"
#include "chapter02_basic/square/sampled_fill.h"
#include "chapter02_basic/variants/variant.h"

#include <doctest/doctest.h>

#include <string>

using namespace cgfs;

TEST_CASE("fill: every name parses back, and nothing else parses") {
    for (const char* name : {"corner", "center", "1x1", "4x4", "64x64", "predominant", "average"})
        CHECK(Name(ParseFill(name).value()) == name);
    CHECK(ParseFill("4x4")->n == 4);
    CHECK(ParseFill("16x16")->kind == FillKind::grid);
    for (const char* bad : {"", "x", "4x", "x4", "4x5", "04x04", "0x0", "65x65", "100x100", "4X4",
                            "-4x-4", "+4x+4", " 4x4", "Center", "centre", "average "})
        CHECK_FALSE(ParseFill(bad).has_value());
}

TEST_CASE("fill: corner is the book's render, center is a ray through the square's center") {
    const Scene scene = Figure2_10Scene();
    const int Cw = 61, Ch = 47;
    Canvas book(Cw, Ch), corner(Cw, Ch), center(Cw, Ch);
    Render(scene, book);
    RenderFill({FillKind::corner}, {}, scene, corner);
    CHECK(DifferingPixels(book, corner) == 0);
    RenderFill({FillKind::center}, {}, scene, center);
    int differ = 0;
    for (int x = -Cw / 2; x < (Cw + 1) / 2; x++)
        for (int y = -Ch / 2; y < (Ch + 1) / 2; y++) {
            // E1..E3 at (x + 1/2, y + 1/2), traced by Listing 2-4 itself.
            const Vec3<double> D((x + 0.5) * scene.Vw / Cw, (y + 0.5) * scene.Vh / Ch, scene.d);
            const Color want = TraceRay({0, 0, 0}, D, 1.0, 1e300, scene);
            CHECK(center.At(ScreenX(Cw, x), ScreenY(Ch, y)) == want);
            differ += !(book.At(ScreenX(Cw, x), ScreenY(Ch, y)) == want);
        }
    CHECK(differ > 0); // the half-pixel shift shows at the silhouettes
    // One ray per square on a 1 x 1 grid is the center's.
    Canvas grid(Cw, Ch);
    RenderFill({FillKind::grid, 1}, {}, scene, grid);
    CHECK(DifferingPixels(grid, center) == 0);
}

TEST_CASE("fill: N x N rays average their colors, each channel rounded to nearest") {
    Scene scene;
    scene.background_color = {255, 255, 255};
    // A sphere whose silhouette's edge is the line u = 0 nearly: the left half of a huge disc.
    scene.spheres = {{{-1e6, 0, 1e6}, 1e6 * 0.9999999, {0, 0, 0}}};
    // Pixel squares far inside the disc and far outside it: one color in every fill.
    for (int n : {1, 2, 3, 8}) {
        CHECK(SampledColor<double, BookQuadratic>(-20, 0, n, 64, 64, scene) == Color{0, 0, 0});
        CHECK(SampledColor<double, BookQuadratic>(20, 0, n, 64, 64, scene) == Color{255, 255, 255});
    }
    // 3 of 4 rays black, one white: 255 / 4 = 63.75 -> 64.
    Scene quarter;
    quarter.spheres = {{{0, 0, 10}, 1, {0, 0, 0}}};
    int mixed = 0;
    for (int x = -16; x < 16; x++)
        for (int y = -16; y < 16; y++) {
            const Color c = SampledColor<double, BookQuadratic>(x, y, 2, 32, 32, quarter);
            CHECK((c.r == 0 || c.r == 64 || c.r == 128 || c.r == 191 || c.r == 255));
            mixed += c.r != 0 && c.r != 255;
        }
    CHECK(mixed > 0);
}

TEST_CASE("fill: every fill paints the same image on 1, 2 and 3 threads") {
    const Scene scene = Figure2_10Scene();
    for (const char* name : {"center", "3x3", "predominant", "average"}) {
        CAPTURE(name);
        const Fill fill = *ParseFill(name);
        Canvas one(48, 40), two(48, 40), three(48, 40);
        RenderFill(fill, {}, scene, one, RenderControl{1, nullptr, nullptr});
        RenderFill(fill, {}, scene, two, RenderControl{2, nullptr, nullptr});
        RenderFill(fill, {}, scene, three, RenderControl{3, nullptr, nullptr});
        CHECK(DifferingPixels(one, two) == 0);
        CHECK(DifferingPixels(one, three) == 0);
    }
}

TEST_CASE("fill: center and N x N need a variant that traces rays") {
    CHECK(CheckFill({FillKind::center}, {Precision::exact}).value_or("").find("--fill center") ==
          0);
    CHECK(CheckFill({FillKind::grid, 4}, {Precision::exact}).value_or("").find("--fill 4x4") == 0);
    CHECK_FALSE(CheckFill({FillKind::average}, {Precision::exact}).has_value());
    CHECK_FALSE(CheckFill({FillKind::center}, {Precision::float_}).has_value());
}
