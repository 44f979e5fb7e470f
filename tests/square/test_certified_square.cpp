// The certified areas against independent numbers: a sphere on the axis projects to a circle,
// whose area inside a square has a closed form.

#include "chapter02_basic/program/scene_file.h"
#include "chapter02_basic/square/certified_square.h"
#include "chapter02_basic/square/fill.h"
#include "chapter02_basic/square/render_fill.h"
#include "chapter02_basic/square/sampled_fill.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

using namespace cgfs;

namespace {

// The integral of sqrt(R^2 - X^2) from 0 to t, for 0 <= t <= R.
double UnderArc(double R, double t) {
    return (t * std::sqrt(std::max(0.0, R * R - t * t)) + R * R * std::asin(std::min(1.0, t / R))) /
           2;
}

// The area of {0 <= X <= x, 0 <= Y <= y} inside the disc of radius R about the origin, for
// x, y >= 0, and its odd extension in each coordinate.
double Corner(double R, double x, double y) {
    if (x < 0)
        return -Corner(R, -x, y);
    if (y < 0)
        return -Corner(R, x, -y);
    x = std::min(x, R), y = std::min(y, R);
    const double xs = std::sqrt(std::max(0.0, R * R - y * y)); // where the arc meets Y = y
    if (x <= xs)
        return x * y;
    return y * xs + UnderArc(R, x) - UnderArc(R, xs);
}

// The disc's area inside [x0, x1] x [y0, y1].
double DiscInBox(double R, double x0, double x1, double y0, double y1) {
    return Corner(R, x1, y1) - Corner(R, x0, y1) - Corner(R, x1, y0) + Corner(R, x0, y0);
}

// A sphere of radius r at (0, 0, z) seen through a viewport V x V at distance d: its
// silhouette on the projection plane is the circle of radius d r / sqrt(z^2 - r^2), in canvas
// units that times C / V. Every pixel's certified areas must hold the closed form's.
void CheckDisc(double scale, double V, double d, double z, double r, int C, SquareGoal goal) {
    CAPTURE(scale);
    CAPTURE(z);
    CAPTURE(r);
    Scene scene;
    scene.Vw = scene.Vh = V * scale;
    scene.d = d * scale;
    scene.spheres = {{{0, 0, z * scale}, r * scale, {200, 10, 30}}};
    const CertifiedSquares squares(scene, C, C);
    REQUIRE(squares.Palette().size() == 2); // background, the sphere's color
    const double R = d * r / std::sqrt(z * z - r * r) * C / V;
    int edge = 0, undecided = 0;
    for (int x = -C / 2; x < (C + 1) / 2; x++)
        for (int y = -C / 2; y < (C + 1) / 2; y++) {
            const double area = DiscInBox(R, x, x + 1, y, y + 1);
            const SquareAreas a = squares.Areas(x, y, goal);
            CAPTURE(x);
            CAPTURE(y);
            CAPTURE(area);
            // The areas tile the square: dyadic sums, exact in double.
            CHECK(a.low[0] + a.low[1] + a.undecided == 1);
            CHECK(a.low[1] <= area + 1e-12);
            CHECK(area <= a.low[1] + a.undecided + 1e-12);
            CHECK(a.low[0] <= 1 - area + 1e-12);
            CHECK(1 - area <= a.low[0] + a.undecided + 1e-12);
            edge += area > 0 && area < 1;
            undecided += a.at_limit;
            bool proven = false;
            if (goal == SquareGoal::predominant && std::abs(area - 0.5) > 1e-3) {
                const Color c = PredominantColor(a, squares.Palette(), &proven);
                CHECK(proven);
                CHECK(c == (area > 0.5 ? Color{200, 10, 30} : Color{255, 255, 255}));
            }
            if (goal == SquareGoal::average) {
                const Color c = AverageColor(a, squares.Palette(), &proven);
                CHECK(proven);
                // Faithful: each channel the floor or the ceiling of the true mean.
                const double mean[3] = {255 + (200 - 255) * area, 255 + (10 - 255) * area,
                                        255 + (30 - 255) * area};
                const int got[3] = {c.r, c.g, c.b};
                for (int k = 0; k < 3; ++k)
                    CHECK(std::abs(got[k] - mean[k]) < 1 + 1e-9);
            }
        }
    CHECK(edge > 4 * R); // the test reached the silhouette: about 2 pi R squares on it
    CHECK(undecided == 0);
}

} // namespace

TEST_CASE("certified square: a circle's area in every square, inside, on and outside its edge") {
    for (SquareGoal goal : {SquareGoal::predominant, SquareGoal::average}) {
        CheckDisc(1, 1, 1, 4, 1, 48, goal);         // R = 48 / sqrt(15), about 12.4 pixels
        CheckDisc(1, 0.5, 1, 10, 2.2, 40, goal);    // wider than the canvas's half: clipped
        CheckDisc(1, 1e-3, 1, 1e4, 1e-3, 32, goal); // a tiny sphere, far, through a narrow viewport
    }
}

TEST_CASE("certified square: the same circles at the extreme scenes' magnitudes") {
    // Every length times 2^k leaves each ray's t and so the image as it is.
    for (double scale : {0x1p-90, 0x1p-40, 0x1p40, 0x1p90})
        CheckDisc(scale, 1, 1, 4, 1, 24, SquareGoal::average);
}

TEST_CASE("certified square: a square wholly inside one sphere is its color in every fill") {
    Scene scene;
    scene.spheres = {{{0, 0, 4}, 1, {10, 20, 30}}};
    for (const char* name : {"corner", "center", "4x4", "predominant", "average"}) {
        CAPTURE(name);
        Canvas canvas(8, 8);
        RenderFill(*ParseFill(name), {}, scene, canvas);
        CHECK(canvas.At(ScreenX(8, 0), ScreenY(8, 0)) == Color{10, 20, 30});
        CHECK(canvas.At(ScreenX(8, -1), ScreenY(8, -1)) == Color{10, 20, 30});
    }
    const CertifiedSquares squares(scene, 8, 8);
    CHECK(squares.ColorOf(-0.5, -0.5, 1).value_or(-1) == 1);
    CHECK(squares.ColorOf(3, 3, 1).value_or(-1) == 0); // the background at the corner
}

TEST_CASE("certified square: N x N sampling's error against the average shrinks as N grows") {
    const Scene scene = Figure2_10Scene();
    const int C = 120;
    Canvas average(C, C);
    RenderFill({FillKind::average}, {}, scene, average);
    double previous = 1e9;
    for (int n : {1, 2, 4, 8, 16}) {
        Canvas sampled(C, C);
        RenderFill({FillKind::grid, n}, {}, scene, sampled);
        double error = 0;
        for (int Sx = 0; Sx < C; Sx++)
            for (int Sy = 0; Sy < C; Sy++) {
                const Color a = average.At(Sx, Sy), s = sampled.At(Sx, Sy);
                error += std::abs(a.r - s.r) + std::abs(a.g - s.g) + std::abs(a.b - s.b);
            }
        CAPTURE(n);
        CHECK(error < previous);
        previous = error;
    }
}

TEST_CASE("certified square: two spheres, one in front of the other, and one cut by the plane") {
    // The nearer sphere covers part of the farther one's disc: the occlusion edge is decided
    // by comparing roots; a sphere through the projection plane shows only beyond t = 1.
    Scene scene;
    scene.spheres = {{{0.3, 0, 6}, 1.5, {0, 0, 255}},
                     {{-0.2, 0, 3}, 0.6, {255, 0, 0}},
                     {{0, -1.2, 1.1}, 0.5, {0, 255, 0}}};
    const CertifiedSquares squares(scene, 40, 40);
    // Against 64 x 64 rays per square in double: the certified area bounds hold each color's
    // share up to the sampling error (a 1/64 strip along each edge).
    long checked = 0;
    for (int x = -20; x < 20; x++)
        for (int y = -20; y < 20; y++) {
            const SquareAreas a = squares.Areas(x, y, SquareGoal::average);
            CHECK(a.low[0] + a.low[1] + a.low[2] + a.low[3] + a.undecided == 1);
            int counts[4] = {};
            for (int i = 0; i < 64; i++)
                for (int j = 0; j < 64; j++) {
                    const Vec3<double> D = CanvasPointToViewport<double>(
                        x + (i + 0.5) / 64, y + (j + 0.5) / 64, 40, 40, scene);
                    const Color c = TraceRay({0, 0, 0}, D, 1.0, 1e300, scene);
                    const auto at =
                        std::find(squares.Palette().begin(), squares.Palette().end(), c);
                    ++counts[at - squares.Palette().begin()];
                }
            for (int k = 0; k < 4; ++k) {
                const double share = counts[k] / 4096.0;
                CHECK(a.low[static_cast<std::size_t>(k)] <= share + 0.05);
                CHECK(share <= a.low[static_cast<std::size_t>(k)] + a.undecided + 0.05);
            }
            ++checked;
        }
    CHECK(checked == 1600);
}

TEST_CASE("certified square: a repeated sphere shows nothing, one a hair larger is not a repeat") {
    // The same numbers twice: the second never wins TraceRay's strict <, whatever its color.
    const WrittenScene twice =
        ParseWrittenScene("viewport_size = 1 x 1\nprojection_plane_d = 1\n"
                          "sphere { center = (0, 0, 4) radius = 1 color = (255, 0, 0) }\n"
                          "sphere { center = (0, 0, 4) radius = 1 color = (0, 0, 255) }\n",
                          "twice.scene");
    bool proven = false;
    const CertifiedSquares repeated(twice, 16, 16);
    CHECK(PredominantColor(repeated.Areas(0, 0, SquareGoal::predominant), repeated.Palette(),
                           &proven) == Color{255, 0, 0});
    CHECK(proven);
    // A radius of 1 + 1e-19 reads as the double 1, but the sphere as written is larger, so
    // nearer: the blue one is what is seen. Doubles cannot tell; the square is left unsettled
    // rather than proven red.
    const WrittenScene hair = ParseWrittenScene(
        "viewport_size = 1 x 1\nprojection_plane_d = 1\n"
        "sphere { center = (0, 0, 4) radius = 1 color = (255, 0, 0) }\n"
        "sphere { center = (0, 0, 4) radius = 1.0000000000000000001 color = (0, 0, 255) }\n",
        "hair.scene");
    REQUIRE(hair.scene.spheres[1].radius == 1);
    const CertifiedSquares larger(hair, 16, 16);
    const Color c =
        PredominantColor(larger.Areas(0, 0, SquareGoal::predominant), larger.Palette(), &proven);
    CHECK((!proven || c == Color{0, 0, 255}));
    CHECK_FALSE(proven);
}
