// The extreme scenes (chapter02_basic/scenes/extreme): at 200 x 200, how many
// pixels each variant gets wrong against the exact image of the scene as written, and
// the exact facts each scene was built on (the counts are in docs/accuracy.md, the facts
// in docs/precision.md).

#include "chapter02_basic/arithmetic/intersect_ray_sphere_stable.h"
#include "chapter02_basic/canvas_to_viewport.h"
#include "chapter02_basic/exact/render_exact.h"
#include "chapter02_basic/intersect_ray_sphere.h"
#include "chapter02_basic/program/scene_file.h"
#include "chapter02_basic/variants/variant.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

using namespace cgfs;

namespace {

const std::string kExtremeDir = CGFS_SOURCE_DIR "/chapter02_basic/scenes/extreme";
constexpr int kSize = 200;
constexpr long kRefused = -1;

Scene Extreme(const std::string& name) {
    return LoadSceneFile(kExtremeDir + "/" + name + ".scene");
}

// The file as written, which the exact image takes.
WrittenScene Written(const std::string& name) {
    return LoadWrittenScene(kExtremeDir + "/" + name + ".scene");
}

// The exact image of the scene as written.
Canvas ExactImage(const std::string& name, int Cw, int Ch) {
    Canvas exact(Cw, Ch);
    RenderExact(Written(name), exact);
    return exact;
}

// TraceRayExact of the scene as written.
ExactTrace Trace(const std::string& name, int x, int y) {
    return TraceRayExact(Written(name), kSize, kSize, x, y);
}

// Pixels of the variant's image that differ from the exact one, or kRefused
// when the variant's range does not hold the scene. exact itself renders the decimals.
long WrongPixels(const Variant& variant, const WrittenScene& scene, const Canvas& exact) {
    if (CheckRange(variant, scene.scene))
        return kRefused;
    Canvas canvas(exact.Cw(), exact.Ch());
    RenderVariant(variant, scene, canvas);
    return DifferingPixels(canvas, exact);
}

// Measured on x86-64 (SSE float and double, x87 80-bit long double), with
// -ffp-contract=off; the same numbers every run. Columns in AllVariants() order.
const std::vector<std::string> kColumns = {"double/book",  "double/stable",    "float/book",
                                           "float/stable", "long-double/book", "long-double/stable",
                                           "exact"};
struct Expectation {
    std::string scene;
    std::vector<long> wrong; // per column; kRefused where CheckRange refuses the scene
};
const std::vector<Expectation> kExpected = {
    // clang-format off
    //                     d/book d/stable f/book f/stable ld/book ld/stable exact
    {"crossing_plane",   {     6,       0,     1,       3,      1,        1,    0}},
    {"decimal_tangents", {     0,       1,    20,       9,      1,        1,    0}},
    {"decimal_ties",     {     4,       3,     3,       3,     23,       23,    0}},
    {"giant_ground",     {     0,       0,   209,     217,      0,        0,    0}},
    {"inside_sphere",    {     1,       0,  4971,       2,      0,        0,    0}},
    {"interpenetrating", {   399,       0,  7088,    6916,      0,        0,    0}},
    {"tangent_rays",     {     0,       0,   388,       0,      0,        0,    0}},
    {"telephoto_1e4",    {     0,       0, 19919,       8,      0,        0,    0}},
    {"telephoto_1e6",    {    12,       0, 19919,       0,      0,        0,    0}},
    {"telephoto_1e8",    {  2260,       0, kRefused, kRefused, 16,        0,    0}},
    {"tiny_sphere",      {     0,       0,  1620,       0,      0,        0,    0}},
    // clang-format on
};

const Expectation& Expected(const std::string& scene) {
    for (const Expectation& e : kExpected)
        if (e.scene == scene)
            return e;
    throw std::invalid_argument("no expectation for " + scene);
}

// The long double counts hold for x87's 64-bit significand only.
bool LongDoubleIsX87() {
    return std::numeric_limits<long double>::digits == 64;
}

void CheckWrongPixels(const std::string& name) {
    const WrittenScene scene = Written(name);
    const Canvas exact = ExactImage(name, kSize, kSize);
    const Expectation& expected = Expected(name);
    REQUIRE(AllVariants().size() == kColumns.size());
    for (std::size_t i = 0; i < AllVariants().size(); i++) {
        const Variant& variant = AllVariants()[i];
        if (variant.precision == Precision::long_double && !LongDoubleIsX87())
            continue;
        CAPTURE(Name(variant));
        CHECK(WrongPixels(variant, scene, exact) == expected.wrong.at(i));
    }
    // The stable quadratic in double is (nearly) right on every extreme scene.
    CHECK(WrongPixels({Precision::double_, Quadratic::stable}, scene, exact) <= 3);
}

} // namespace

TEST_CASE("extreme scenes: the folder holds exactly the scenes with expected counts") {
    std::vector<std::string> found;
    for (const auto& entry : std::filesystem::directory_iterator(kExtremeDir))
        if (entry.path().extension() == ".scene")
            found.push_back(entry.path().stem().string());
    std::sort(found.begin(), found.end());
    std::vector<std::string> expected;
    for (const Expectation& e : kExpected) {
        expected.push_back(e.scene);
        CHECK(e.wrong.size() == kColumns.size());
    }
    CHECK(found == expected);
    std::vector<std::string> names;
    for (const Variant& v : AllVariants())
        names.push_back(Name(v));
    CHECK(names == kColumns);
}

TEST_CASE("extreme scene telephoto_1e4: wrong pixels per variant") {
    CheckWrongPixels("telephoto_1e4");
}
TEST_CASE("extreme scene telephoto_1e6: wrong pixels per variant") {
    CheckWrongPixels("telephoto_1e6");
}
TEST_CASE("extreme scene telephoto_1e8: wrong pixels per variant") {
    CheckWrongPixels("telephoto_1e8");
}
TEST_CASE("extreme scene giant_ground: wrong pixels per variant") {
    CheckWrongPixels("giant_ground");
}
TEST_CASE("extreme scene tiny_sphere: wrong pixels per variant") {
    CheckWrongPixels("tiny_sphere");
}
TEST_CASE("extreme scene crossing_plane: wrong pixels per variant") {
    CheckWrongPixels("crossing_plane");
}
TEST_CASE("extreme scene decimal_ties: wrong pixels per variant") {
    CheckWrongPixels("decimal_ties");
}
TEST_CASE("extreme scene decimal_tangents: wrong pixels per variant") {
    CheckWrongPixels("decimal_tangents");
}
TEST_CASE("extreme scene tangent_rays: wrong pixels per variant") {
    CheckWrongPixels("tangent_rays");
}
TEST_CASE("extreme scene interpenetrating: wrong pixels per variant") {
    CheckWrongPixels("interpenetrating");
}
TEST_CASE("extreme scene inside_sphere: wrong pixels per variant") {
    CheckWrongPixels("inside_sphere");
}

// The facts the scenes' header comments promise, each decided exactly.

TEST_CASE("extreme scene tangent_rays: four pixel rays are exactly tangent, and hit") {
    // Canvas (63, 0): D = (63 Vw / 200, 0, d) = (2079, 0, 2161120) / 2^21; its distance to
    // the center (0, 0, 2161121) is 2161121 * 2079 / sqrt(2079^2 + 2161120^2) = 2079 = r.
    for (auto item : {std::pair{63, 0}, {-63, 0}, {0, 63}, {0, -63}}) {
        const auto& x = std::get<0>(item);
        const auto& y = std::get<1>(item);
        CAPTURE(x);
        CAPTURE(y);
        CHECK(Trace("tangent_rays", x, y).sphere == 0);
        // The next pixel outward misses; the next inward hits.
        CHECK(Trace("tangent_rays", x + x / 63, y + y / 63).sphere == -1);
        CHECK(Trace("tangent_rays", x - x / 63, y - y / 63).sphere == 0);
    }
    // It meets the sphere in its one point, t = -b / 2a = <C, D> / <D, D> = 2161120 * 2^21 /
    // 2161121.
    const ExactTrace tangent = Trace("tangent_rays", 63, 0);
    CHECK(tangent.color == Color{255, 0, 0});
    CHECK(double(tangent.t) == doctest::Approx(2161120.0 * 2097152.0 / 2161121.0).epsilon(1e-15));
}

TEST_CASE("extreme scene crossing_plane: rays leaving a sphere at exactly t = 1 count") {
    // The red sphere's center (0, 0, 1) is on the plane z = d = 1; the ray of canvas
    // (50, 0) reaches V = (0.25, 0, 1), on the sphere (r = 0.25), at t = 1 exactly.
    const ExactTrace on_plane = Trace("crossing_plane", 50, 0);
    CHECK(on_plane.sphere == 0);
    CHECK(on_plane.t == 1.0L);
    // (-30, -40) lies on the same ring; one pixel further out leaves the sphere before t = 1.
    CHECK(Trace("crossing_plane", -30, -40).t == 1.0L);
    CHECK(Trace("crossing_plane", 51, 0).sphere != 0);
    // Blue (-0.375, 0.25, 1.5), r = 0.75: V = (0.175, 0.15, 1) of canvas (35, 30) is on it,
    // |V - C|^2 = 0.3025 + 0.01 + 0.25 = 0.5625 = r^2, so the ray enters blue at t = 1.
    const ExactTrace blue = Trace("crossing_plane", 35, 30);
    CHECK(blue.sphere == 1);
    CHECK(blue.t == 1.0L);
    // Inside the ring the ray leaves the sphere beyond the plane: the cut shows its inside.
    const ExactTrace center = Trace("crossing_plane", 0, 0);
    CHECK(center.sphere == 0);
    CHECK(center.t == 1.25L);
}

TEST_CASE("extreme scene decimal_ties: rays leave red and blue at exactly t = 1, as written") {
    // At 200 x 200, V = (x, y, 200) / 200 is on red (-0.15, 0.05, 0.7), r = 0.45, where
    // (x + 30)^2 + (y - 10)^2 = 4500, and on blue (0.3, -0.25, 0.6), r = 0.5, where
    // (x - 60)^2 + (y + 50)^2 = 3600: the ray leaves the sphere there at t = 1.
    int red = 0, blue = 0;
    ForEachCanvasPixel(kSize, kSize, [&](int x, int y) {
        const bool on_red = (x + 30) * (x + 30) + (y - 10) * (y - 10) == 4500;
        const bool on_blue = (x - 60) * (x - 60) + (y + 50) * (y + 50) == 3600;
        if (!on_red && !on_blue)
            return;
        const ExactTrace trace = Trace("decimal_ties", x, y);
        CAPTURE(x);
        CAPTURE(y);
        CHECK(trace.sphere >= 0); // the sphere that t = 1 leaves, or one nearer
        red += on_red && trace.sphere == 0 && trace.t == 1;
        blue += on_blue && trace.sphere == 1 && trace.t == 1;
    });
    CHECK(red == 16);
    CHECK(blue == 7); // of 12: 4 are off the canvas, and red is nearer at (0, -50)
    // The doubles of the same decimals decide some of those ties the other way.
    Canvas doubles(kSize, kSize);
    RenderExact(Extreme("decimal_ties"), doubles);
    CHECK(DifferingPixels(doubles, ExactImage("decimal_ties", kSize, kSize)) > 0);
}

TEST_CASE("extreme scene decimal_tangents: thirteen rays touch a sphere exactly, and hit") {
    // Red (0, 0, 2.6), r = 1.56: |D_xy| = 0.75 (D_z = 1) is tangent, at 200 x 200 the canvas
    // points at distance 75 with integer legs; blue is tangent at (-80, 60).
    const std::vector<std::pair<int, int>> red = {{75, 0},  {-75, 0},  {0, 75},   {0, -75},
                                                  {45, 60}, {-45, 60}, {45, -60}, {-45, -60},
                                                  {60, 45}, {-60, 45}, {60, -45}, {-60, -45}};
    for (const auto& item : red) {
        const auto& x = std::get<0>(item);
        const auto& y = std::get<1>(item);
        CAPTURE(x);
        CAPTURE(y);
        const ExactTrace trace = Trace("decimal_tangents", x, y);
        CHECK(trace.sphere == 0);
        CHECK(double(trace.t) == doctest::Approx(1.664).epsilon(1e-15));
        // One pixel outward along the axis misses.
        if (y == 0 || x == 0)
            CHECK(Trace("decimal_tangents", x + x / 75, y + y / 75).sphere == -1);
    }
    const ExactTrace blue = Trace("decimal_tangents", -80, 60);
    CHECK(blue.sphere == 1);
    CHECK(blue.t == 1.5L);
}

TEST_CASE("extreme scene interpenetrating: on the middle column the tie keeps red") {
    for (int y : {-50, 0, 37}) {
        CAPTURE(y);
        CHECK(Trace("interpenetrating", 0, y).sphere == 0);  // tie: the earlier sphere
        CHECK(Trace("interpenetrating", -1, y).sphere == 0); // red is nearer on the left
        CHECK(Trace("interpenetrating", 1, y).sphere == 1);  // blue on the right
    }
}

TEST_CASE("extreme scene inside_sphere: every pixel ray hits the wall or a sphere") {
    const Scene scene = Extreme("inside_sphere");
    const Canvas exact = ExactImage("inside_sphere", kSize, kSize);
    CHECK(std::count(exact.Pixels().begin(), exact.Pixels().end(), scene.background_color) == 0);
    // Where no small sphere is in the way, the wall: 10 ahead, curving back by
    // 18 / (2 r) = 9e-8 at (-3, 3), so t = 10 - 9e-8 for D = (-0.3, 0.3, 1).
    const ExactTrace wall = Trace("inside_sphere", -60, 60);
    CHECK(wall.sphere == 0);
    CHECK(double(wall.t) == doctest::Approx(10 - 9e-8).epsilon(1e-11));
    // The ray of (0, 25), D = (0, 1/8, 1), happens to touch red exactly: |C|^2 - <C, D>^2 / <D, D>
    // = 67.25 - 65 = 2.25 = r^2, so disc = 0, a hit.
    CHECK(Trace("inside_sphere", 0, 25).sphere == 1);
}

namespace {

Scene OneSphere(Vec3<double> center, double radius) {
    Scene scene;
    scene.spheres = {{center, radius, {255, 0, 0}}};
    return scene;
}

// Listing 2-5 in T, book and stable, on every pixel's ray: no NaN anywhere.
template <typename T> bool NoNaN(const Scene& scene, int Cw, int Ch) {
    bool clean = true;
    ForEachCanvasPixel(Cw, Ch, [&](int x, int y) {
        const Vec3<T> O(0, 0, 0), D = CanvasToViewport<T>(x, y, Cw, Ch, scene);
        for (const Sphere& s : scene.spheres) {
            const auto [b1, b2] = IntersectRaySphere<T>(O, D, s);
            const auto [s1, s2] = IntersectRaySphereStable<T>(O, D, s);
            clean =
                clean && !std::isnan(b1) && !std::isnan(b2) && !std::isnan(s1) && !std::isnan(s2);
        }
    });
    return clean;
}

} // namespace

TEST_CASE("ranges: a center coordinate too small to matter is accepted, the ends refused") {
    for (const Precision p : {Precision::float_, Precision::double_}) {
        CAPTURE(Name(p));
        const MagnitudeRange range = StatedRange(p);
        // Far below the range, beside terms that dwarf it: c holds r^2, a holds d^2. The
        // image is the one with those coordinates 0, and no root is NaN.
        const double tiny = p == Precision::float_ ? 1e-30 : 1e-300;
        for (const auto& item : {std::pair{Vec3<double>{tiny, -tiny, 5}, 1.0},
                                 {Vec3<double>{0, tiny, 3}, 1.0},
                                 {Vec3<double>{tiny, tiny, tiny}, 2.0}}) {
            const auto& center = std::get<0>(item);
            const auto& radius = std::get<1>(item);
            CAPTURE(center.x);
            CAPTURE(center.z);
            const Scene scene = OneSphere(center, radius);
            REQUIRE_FALSE(CheckRange({p, Quadratic::book}, scene));
            const Scene zeroed = OneSphere({center.x == tiny || center.x == -tiny ? 0 : center.x,
                                            center.y == tiny || center.y == -tiny ? 0 : center.y,
                                            center.z == tiny ? 0 : center.z},
                                           radius);
            for (const Quadratic q : {Quadratic::book, Quadratic::stable}) {
                Canvas image(48, 48), expected(48, 48);
                RenderVariant({p, q}, scene, image);
                RenderVariant({p, q}, zeroed, expected);
                CHECK(DifferingPixels(image, expected) == 0);
            }
            CHECK((p == Precision::float_ ? NoNaN<float>(scene, 48, 48)
                                          : NoNaN<double>(scene, 48, 48)));
        }
        // The ends: a center coordinate at max is held, just above refused; a radius and d
        // keep their lower end.
        CHECK_FALSE(CheckRange({p, Quadratic::book}, OneSphere({0, 0, range.max}, 1)));
        CHECK(CheckRange({p, Quadratic::book},
                         OneSphere({0, 0, std::nextafter(range.max, 2 * range.max)}, 1)));
        CHECK_FALSE(CheckRange({p, Quadratic::book}, OneSphere({0, 0, 5}, range.min)));
        CHECK(
            CheckRange({p, Quadratic::book}, OneSphere({0, 0, 5}, std::nextafter(range.min, 0.0))));
    }
    // The scene the per-number check refused: float now renders it (wrongly in places, for
    // want of digits, which is accuracy, not range).
    CHECK_FALSE(CheckRange({Precision::float_, Quadratic::book}, Extreme("interpenetrating")));
}

TEST_CASE("extreme scenes: refusals name the value and a precision that holds it") {
    const auto refusal = CheckRange({Precision::float_, Quadratic::book}, Extreme("telephoto_1e8"));
    REQUIRE(refusal);
    CHECK(refusal->find("2.5e-08") != std::string::npos);
    CHECK(refusal->find("--precision double") != std::string::npos);
}

TEST_SUITE("slow") {
    // The exact image's filter against GMP alone on every extreme scene, at 64 x 64.
    TEST_CASE("extreme scenes: the filtered exact image equals the unfiltered one") {
        for (const Expectation& e : kExpected) {
            CAPTURE(e.scene);
            const WrittenScene scene = Written(e.scene);
            Canvas filtered(64, 64), unfiltered(64, 64);
            RenderExact(scene, filtered);
            RenderExactUnfiltered(scene, unfiltered);
            CHECK(DifferingPixels(filtered, unfiltered) == 0);
        }
    }
}
