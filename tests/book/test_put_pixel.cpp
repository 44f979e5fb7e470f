// PutPixel and the canvas-to-screen mapping (docs/chapter02.md, "Aside: Chapter 1's canvas
// and PutPixel").

#include "chapter02_basic/canvas_to_viewport.h"
#include "chapter02_basic/render.h"
#include "common/canvas.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <climits>
#include <limits>
#include <utility>
#include <vector>

using namespace cgfs;

namespace {

const Color kRed{255, 0, 0};

// The one screen pixel a PutPixel(x, y) painted, or (-1, -1) when none was.
std::pair<int, int> PaintedPixel(int Cw, int Ch, int x, int y) {
    Canvas canvas(Cw, Ch);
    canvas.PutPixel(x, y, kRed);
    std::pair<int, int> found{-1, -1};
    int count = 0;
    for (int Sy = 0; Sy < Ch; ++Sy)
        for (int Sx = 0; Sx < Cw; ++Sx)
            if (canvas.At(Sx, Sy) == kRed) {
                found = {Sx, Sy};
                ++count;
            }
    CHECK(count <= 1);
    return found;
}

// A formula in Listing 2-5's place, recording each ray's D instead of intersecting.
std::vector<Vec3<double>> traced;
struct RecordRay {
    static std::pair<double, double> IntersectRaySphere(Vec3<double>, Vec3<double> D,
                                                        const Sphere&) {
        traced.push_back(D);
        const double inf = std::numeric_limits<double>::infinity();
        return {inf, inf};
    }
};

} // namespace

TEST_CASE("PutPixel") {
    SUBCASE("the demo's mapping on 600 x 600: S_x = Cw/2 + C_x, S_y = Ch/2 - C_y - 1") {
        CHECK(PaintedPixel(600, 600, -300, 299) == std::pair{0, 0});
        CHECK(PaintedPixel(600, 600, 299, -300) == std::pair{599, 599});
        CHECK(PaintedPixel(600, 600, 0, 0) == std::pair{300, 299});
        CHECK(PaintedPixel(600, 600, -1, -1) == std::pair{299, 300});
        CHECK(PaintedPixel(600, 600, 17, 42) == std::pair{317, 257});
    }
    SUBCASE("the text's S_y = Ch/2 - C_y would miss row 0; the demo's form paints it") {
        CHECK(PaintedPixel(4, 4, -2, 1).second == 0);
        CHECK(PaintedPixel(4, 4, -2, -2).second == 3);
    }
    SUBCASE("odd sizes: the center pixel is C = (0, 0)") {
        CHECK(PaintedPixel(5, 3, 0, 0) == std::pair{2, 1});
        CHECK(PaintedPixel(5, 3, -2, 1) == std::pair{0, 0});
        CHECK(PaintedPixel(5, 3, 2, -1) == std::pair{4, 2});
        CHECK(PaintedPixel(1, 1, 0, 0) == std::pair{0, 0});
        // ...and its ray goes through the viewport's center.
        CHECK(CanvasToViewport(0, 0, 5, 3, Scene{}) == Vec3<double>(0, 0, 1));
    }
    SUBCASE("out of range does nothing") {
        for (auto [x, y] : std::vector<std::pair<int, int>>{{300, 0},
                                                            {-301, 0},
                                                            {0, 300},
                                                            {0, -301},
                                                            {INT_MAX, 0},
                                                            {0, INT_MIN},
                                                            {INT_MIN, INT_MAX}})
            CHECK(PaintedPixel(600, 600, x, y) == std::pair{-1, -1});
        CHECK(PaintedPixel(5, 3, 3, 0) == std::pair{-1, -1});
        CHECK(PaintedPixel(5, 3, -3, 0) == std::pair{-1, -1});
        CHECK(PaintedPixel(5, 3, 0, 2) == std::pair{-1, -1});
        CHECK(PaintedPixel(5, 3, 0, -2) == std::pair{-1, -1});
        CHECK(PaintedPixel(1, 1, 1, 0) == std::pair{-1, -1});
        CHECK(PaintedPixel(1, 1, 0, -1) == std::pair{-1, -1});
    }
    SUBCASE("the main loop's range paints every pixel exactly once, odd or even") {
        for (int Cw = 1; Cw <= 7; ++Cw)
            for (int Ch = 1; Ch <= 7; ++Ch) {
                std::vector<int> hits(static_cast<std::size_t>(Cw * Ch), 0);
                int calls = 0;
                for (int x = -Cw / 2; x < (Cw + 1) / 2; x++)
                    for (int y = -Ch / 2; y < (Ch + 1) / 2; y++, calls++) {
                        const auto [Sx, Sy] = PaintedPixel(Cw, Ch, x, y);
                        REQUIRE(Sx >= 0);
                        hits[static_cast<std::size_t>(Sy * Cw + Sx)]++;
                    }
                CHECK(calls == Cw * Ch);
                for (int h : hits)
                    CHECK(h == 1);
            }
    }
    SUBCASE("Render traces one ray per pixel; on odd sizes C = (0, 0) looks at the center") {
        for (auto [Cw, Ch] : std::vector<std::pair<int, int>>{{5, 3}, {4, 4}, {1, 1}, {2, 7}}) {
            // V_w = C_w and V_h = C_h make D = (C_x, C_y, d) exactly.
            Scene one;
            one.Vw = Cw;
            one.Vh = Ch;
            one.spheres = {{{0, 0, 5}, 1, kRed}};
            Canvas canvas(Cw, Ch);
            traced.clear();
            Render<double, RecordRay>(one, canvas);
            CHECK(traced.size() == static_cast<std::size_t>(Cw * Ch));
            std::vector<int> hits(static_cast<std::size_t>(Cw * Ch), 0);
            for (const Vec3<double>& D : traced) {
                const int Sx = ScreenX(Cw, int(D.x)), Sy = ScreenY(Ch, int(D.y));
                REQUIRE((Sx >= 0 && Sx < Cw && Sy >= 0 && Sy < Ch));
                hits[static_cast<std::size_t>(Sy * Cw + Sx)]++;
            }
            for (int h : hits)
                CHECK(h == 1);
            if (Cw % 2 == 1 && Ch % 2 == 1) {
                // The middle pixel's ray is the one through the viewport's center.
                const auto center = std::find(traced.begin(), traced.end(), Vec3<double>(0, 0, 1));
                REQUIRE(center != traced.end());
                CHECK(ScreenX(Cw, 0) == Cw / 2);
                CHECK(ScreenY(Ch, 0) == Ch / 2);
            }
        }
    }
    SUBCASE("Render paints all of an odd canvas") {
        Scene empty;
        empty.background_color = {1, 2, 3};
        Canvas canvas(3, 5);
        Render(empty, canvas);
        for (Color c : canvas.Pixels())
            CHECK(c == Color{1, 2, 3});
    }
}

TEST_CASE("canvas coordinates from screen coordinates") {
    // CanvasX, CanvasY invert ScreenX, ScreenY on every pixel, odd or even.
    for (int C : {1, 2, 3, 600, 601})
        for (int S = 0; S < C; ++S) {
            CHECK(ScreenX(C, CanvasX(C, S)) == S);
            CHECK(ScreenY(C, CanvasY(C, S)) == S);
        }
    CHECK(CanvasX(600, 0) == -300);
    CHECK(CanvasY(600, 0) == 299);
    CHECK(CanvasY(5, 4) == -2);
}

TEST_CASE("OnCanvas") {
    // [-floor(C/2), ceil(C/2)) on each axis: 5 x 3 spans x in -2..2, y in -1..1.
    CHECK(OnCanvas(5, 3, -2, -1));
    CHECK(OnCanvas(5, 3, 2, 1));
    CHECK_FALSE(OnCanvas(5, 3, 3, 0));
    CHECK_FALSE(OnCanvas(5, 3, -3, 0));
    CHECK_FALSE(OnCanvas(5, 3, 0, 2));
    CHECK_FALSE(OnCanvas(5, 3, 0, -2));
    CHECK(OnCanvas(600, 600, -300, 299));
    CHECK_FALSE(OnCanvas(600, 600, 300, 0));
    CHECK_FALSE(OnCanvas(600, 600, 0, -301));
    CHECK_FALSE(OnCanvas(600, 600, INT_MIN, INT_MAX));
}

TEST_CASE("ForEachCanvasPixel") {
    // Listing 2-2's loops as render.h runs them: the same pixels, in the same order.
    for (auto item : std::vector<std::pair<int, int>>{{5, 3}, {4, 4}, {1, 1}, {2, 7}, {6, 1}}) {
        const auto& Cw = std::get<0>(item);
        const auto& Ch = std::get<1>(item);
        CAPTURE(Cw);
        CAPTURE(Ch);
        // V_w = C_w and V_h = C_h make D = (C_x, C_y, d) exactly.
        Scene one;
        one.Vw = Cw;
        one.Vh = Ch;
        one.spheres = {{{0, 0, 5}, 1, kRed}};
        Canvas canvas(Cw, Ch);
        traced.clear();
        Render<double, RecordRay>(one, canvas);
        std::vector<Vec3<double>> visited;
        ForEachCanvasPixel(Cw, Ch, [&](int x, int y) { visited.emplace_back(x, y, 1); });
        CHECK(visited == traced);
        CHECK(visited.size() == static_cast<std::size_t>(Cw * Ch));
    }
}
