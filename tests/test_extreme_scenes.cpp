// The extreme scenes (chapter02_basic/scenes/extreme): at 200 x 200, how many
// pixels each variant gets wrong against the exact image, and the exact facts
// each scene was built on (the counts are in docs/accuracy.md, the facts in docs/precision.md).

#include "program/scene_file.h"
#include "variants/exact_render.h"
#include "variants/variant.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

using namespace cgfs;

namespace {

const std::string kExtremeDir = CGFS_SOURCE_DIR "/chapter02_basic/scenes/extreme";
constexpr int kSize = 200;
constexpr long kRefused = -1;

Scene Extreme(const std::string& name) {
    return LoadSceneFile(kExtremeDir + "/" + name + ".scene");
}

// Pixels of the variant's image that differ from the exact one, or kRefused
// when the variant's range does not hold the scene.
long WrongPixels(const Variant& variant, const Scene& scene, const Canvas& exact) {
    if (CheckRange(variant, scene))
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
    {"crossing_plane",   {     7,       1,     0,       4,      0,        0,    0}},
    {"giant_ground",     {     0,       0,   209,     217,      0,        0,    0}},
    {"inside_sphere",    {     1,       0,  4971,       2,      0,        0,    0}},
    {"interpenetrating", {   399,       0, kRefused, kRefused,  0,        0,    0}},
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
    const Scene scene = Extreme(name);
    Canvas exact(kSize, kSize);
    RenderExact(scene, exact);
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
    const Scene scene = Extreme("tangent_rays");
    // Canvas (63, 0): D = (63 Vw / 200, 0, d) = (2079, 0, 2161120) / 2^21; its distance to
    // the center (0, 0, 2161121) is 2161121 * 2079 / sqrt(2079^2 + 2161120^2) = 2079 = r.
    for (auto [x, y] : {std::pair{63, 0}, {-63, 0}, {0, 63}, {0, -63}}) {
        CAPTURE(x);
        CAPTURE(y);
        CHECK(TraceRayExact(scene, kSize, kSize, x, y).sphere == 0);
        // The next pixel outward misses; the next inward hits.
        CHECK(TraceRayExact(scene, kSize, kSize, x + x / 63, y + y / 63).sphere == -1);
        CHECK(TraceRayExact(scene, kSize, kSize, x - x / 63, y - y / 63).sphere == 0);
    }
    // It meets the sphere in its one point, t = -b / 2a = <C, D> / <D, D> = 2161120 * 2^21 /
    // 2161121.
    const ExactTrace tangent = TraceRayExact(scene, kSize, kSize, 63, 0);
    CHECK(tangent.color == Color{255, 0, 0});
    CHECK(double(tangent.t) == doctest::Approx(2161120.0 * 2097152.0 / 2161121.0).epsilon(1e-15));
}

TEST_CASE("extreme scene crossing_plane: rays leaving a sphere at exactly t = 1 count") {
    const Scene scene = Extreme("crossing_plane");
    // The red sphere's center (0, 0, 1) is on the plane z = d = 1; the ray of canvas
    // (50, 0) reaches V = (0.25, 0, 1), on the sphere (r = 0.25), at t = 1 exactly.
    const ExactTrace on_plane = TraceRayExact(scene, kSize, kSize, 50, 0);
    CHECK(on_plane.sphere == 0);
    CHECK(on_plane.t == 1.0L);
    // (-30, -40) lies on the same ring; one pixel further out leaves the sphere before t = 1.
    CHECK(TraceRayExact(scene, kSize, kSize, -30, -40).t == 1.0L);
    CHECK(TraceRayExact(scene, kSize, kSize, 51, 0).sphere != 0);
    // Blue (-0.375, 0.25, 1.5), r = 0.75: V = (0.175, 0.15, 1) of canvas (35, 30) is on it,
    // |V - C|^2 = 0.3025 + 0.01 + 0.25 = 0.5625 = r^2, so the ray enters blue at t = 1.
    const ExactTrace blue = TraceRayExact(scene, kSize, kSize, 35, 30);
    CHECK(blue.sphere == 1);
    CHECK(blue.t == 1.0L);
    // Inside the ring the ray leaves the sphere beyond the plane: the cut shows its inside.
    const ExactTrace center = TraceRayExact(scene, kSize, kSize, 0, 0);
    CHECK(center.sphere == 0);
    CHECK(center.t == 1.25L);
}

TEST_CASE("extreme scene interpenetrating: on the middle column the tie keeps red") {
    const Scene scene = Extreme("interpenetrating");
    for (int y : {-50, 0, 37}) {
        CAPTURE(y);
        CHECK(TraceRayExact(scene, kSize, kSize, 0, y).sphere == 0);  // tie: the earlier sphere
        CHECK(TraceRayExact(scene, kSize, kSize, -1, y).sphere == 0); // red is nearer on the left
        CHECK(TraceRayExact(scene, kSize, kSize, 1, y).sphere == 1);  // blue on the right
    }
}

TEST_CASE("extreme scene inside_sphere: every pixel ray hits the wall or a sphere") {
    const Scene scene = Extreme("inside_sphere");
    Canvas exact(kSize, kSize);
    RenderExact(scene, exact);
    CHECK(std::count(exact.Pixels().begin(), exact.Pixels().end(), scene.background_color) == 0);
    // Where no small sphere is in the way, the wall: 10 ahead, curving back by
    // 18 / (2 r) = 9e-8 at (-3, 3), so t = 10 - 9e-8 for D = (-0.3, 0.3, 1).
    const ExactTrace wall = TraceRayExact(scene, kSize, kSize, -60, 60);
    CHECK(wall.sphere == 0);
    CHECK(double(wall.t) == doctest::Approx(10 - 9e-8).epsilon(1e-11));
    // The ray of (0, 25), D = (0, 1/8, 1), happens to touch red exactly: |C|^2 - <C, D>^2 / <D, D>
    // = 67.25 - 65 = 2.25 = r^2, so disc = 0, a hit.
    CHECK(TraceRayExact(scene, kSize, kSize, 0, 25).sphere == 1);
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
            const Scene scene = Extreme(e.scene);
            Canvas filtered(64, 64), unfiltered(64, 64);
            RenderExact(scene, filtered);
            RenderExactUnfiltered(scene, unfiltered);
            CHECK(DifferingPixels(filtered, unfiltered) == 0);
        }
    }
}
