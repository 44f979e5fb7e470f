// The exact image (docs/exact.md): hard cases with known answers, the filter
// against the unfiltered GMP path on whole images, and how often the filter decides.

#include "chapter02_basic/exact/double_double.h"
#include "chapter02_basic/exact/double_double_stage.h"
#include "chapter02_basic/exact/exact_scene.h"
#include "chapter02_basic/exact/filter.h"
#include "chapter02_basic/exact/rational.h"
#include "chapter02_basic/exact/render_exact.h"
#include "chapter02_basic/exact/staged_trace.h"
#include "chapter02_basic/program/scene_file.h"
#include "chapter02_basic/render.h"
#include "common/image_file.h"

#include "tests/exact_value.h"

#include <doctest/doctest.h>

#include <algorithm>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

using namespace cgfs;

namespace {

const Color kRed{255, 0, 0}, kBlue{0, 0, 255}, kGreen{0, 255, 0}, kGray{128, 128, 128};
const long double kInf = std::numeric_limits<long double>::infinity();

Scene With(std::vector<Sphere> spheres, double Vw = 1, double Vh = 1, double d = 1) {
    Scene s;
    s.Vw = Vw;
    s.Vh = Vh;
    s.d = d;
    s.background_color = kGray;
    s.spheres = std::move(spheres);
    return s;
}

// b^2 - 4ac of E11..E13 in rationals, straight from the book's formulas, for
// the exact ray of canvas pixel (x, y): an independent witness for the cases.
mpq_class BookDiscriminant(const Scene& scene, int Cw, int Ch, int x, int y, const Sphere& sphere) {
    const mpq_class D[3] = {mpq_class(x) * mpq_class(scene.Vw) / Cw,
                            mpq_class(y) * mpq_class(scene.Vh) / Ch, mpq_class(scene.d)};
    const mpq_class CO[3] = {-mpq_class(sphere.center.x), -mpq_class(sphere.center.y),
                             -mpq_class(sphere.center.z)};
    const mpq_class r(sphere.radius);
    const mpq_class a = D[0] * D[0] + D[1] * D[1] + D[2] * D[2];
    const mpq_class b = 2 * (CO[0] * D[0] + CO[1] * D[1] + CO[2] * D[2]);
    const mpq_class c = CO[0] * CO[0] + CO[1] * CO[1] + CO[2] * CO[2] - r * r;
    return b * b - 4 * a * c;
}

// What the book's double arithmetic shows for one pixel.
Color BookPixel(const Scene& scene, int Cw, int Ch, int x, int y) {
    return TraceRay<double>(Vec3<double>(0, 0, 0), CanvasToViewport<double>(x, y, Cw, Ch, scene),
                            1.0, std::numeric_limits<double>::infinity(), scene);
}

// Filtered and unfiltered exact images of one scene, every pixel compared.
void CheckFilteredEqualsUnfiltered(const Scene& scene, int Cw, int Ch,
                                   ExactImageStats* stats = nullptr) {
    Canvas filtered(Cw, Ch), unfiltered(Cw, Ch);
    RenderExact(scene, filtered, stats);
    RenderExactUnfiltered(scene, unfiltered);
    CHECK(DifferingPixels(filtered, unfiltered) == 0);
}

// The hard scenes of the cross-check, each stressing one decision.
Scene Telephoto(double distance) { // a unit sphere filling a narrow viewport
    const double V = 3 / distance;
    return With({{{0, 0, distance}, 1, kRed}}, V, V, 1);
}
Scene TangentCircle() { // at 60 x 60, 20 pixels exactly tangent (5-12-13 and 7-24-25, 15-20-25)
    return With({{{0, 0, 13}, 5, kRed}});
}
Scene CrossingPlane() { // at 64 x 64, pixels whose ray meets the sphere at exactly t = 1
    return With({{{0, 0, 1}, 25.0 / 64, kRed}, {{0.25, 0.25, 1.5}, 0.5, kBlue}});
}
Scene Duplicates() { // the same sphere twice: every hit is a tie, the first must win
    return With({{{0, 0, 4}, 1.5, kRed}, {{0, 0, 4}, 1.5, kBlue}, {{1, 1, 5}, 1, kGreen}});
}
Scene EqualDepth() { // two spheres meeting the ray at one point, and interpenetrating
    return With({{{1, 0, 4}, 1, kRed}, {{4, 0, 7}, 5, kBlue}, {{-1, 0.5, 4}, 1, kGreen}}, 3, 3, 1);
}
Scene Inside() { // the camera inside a sphere, and on another's surface
    return With({{{0, 0, 0}, 10, kRed}, {{0, -3, 0}, 3, kBlue}, {{0, 0, -5}, 1, kGreen}});
}
Scene Ground() { // a giant sphere as ground just under the camera, small spheres on it
    const double R = 1e6;
    return With({{{0, -R - 1, 0}, R, kGreen}, {{0, 0, 4}, 1, kRed}, {{2, -0.5, 6}, 0.5, kBlue}});
}

// The scenes that defeat the double filter (tests/data/make_scenes.cpp writes larger ones): n
// spheres sharing a center, radii one ulp apart upward or downward from r.
Scene Concentric(int n, Vec3<double> center, double r, bool up, double V = 1, double d = 1) {
    Scene scene = With({}, V, V, d);
    for (int i = 0; i < n; ++i) {
        scene.spheres.push_back(
            {center, r,
             Color{static_cast<std::uint8_t>(i % 256), static_cast<std::uint8_t>(i / 256), 9}});
        r = std::nextafter(r, up ? 2 * r : 0.0);
    }
    return scene;
}

// A sphere whose surface is almost the projection plane, at index `at` among n - 1 spheres
// behind the camera.
Scene NearPlane(int n, Vec3<double> center, double r, int at, double d = 1) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(n) * 7919 + static_cast<std::uint64_t>(at));
    auto uniform = [&](double lo, double hi) {
        return std::uniform_real_distribution<double>(lo, hi)(rng);
    };
    Scene scene = With({}, 1, 1, d);
    for (int i = 0; i < n; ++i) {
        if (i == at) {
            scene.spheres.push_back({center, r, kBlue});
            continue;
        }
        const double z = -uniform(2, 100);
        scene.spheres.push_back({{uniform(-2, 2) * z, uniform(-2, 2) * z, z},
                                 uniform(0.05, 0.45) * -z,
                                 Color{static_cast<std::uint8_t>(i % 256), 0, 0}});
    }
    return scene;
}

// The kinds of tests/data/make_scenes.cpp's scenes with few spheres, at the sizes the cross-checks
// afford.
std::vector<Scene> SmallAdversarialScenes() {
    const double R = 1e15, R2 = 0x1.1p48, R3 = 7.0000000000000125e14;
    return {Concentric(200, {0, 0, 3}, 1, true),
            Concentric(150, {0.5, -0.25, 5}, 2, false),
            Concentric(120, {0, 0, 0.5}, 4, true, 2),
            Concentric(200, {0.3, -1.3, 2.9}, std::sqrt(2.0), true),
            Concentric(100, {-0.70710678118654757, 0.57735026918962573, 6.2831853071795862},
                       std::exp(1.0), false, 1.7320508075688772),
            Concentric(100, {1.0 / 3, -1.0 / 7, std::log(2.0)}, std::acos(-1.0), true,
                       std::sqrt(2.0), 0.91629073187415511),
            NearPlane(200, {0, 0, 1 + R}, R, 0),
            NearPlane(150, {0.1, -0.05, 0.75 + R2}, R2, 149, 0.75),
            NearPlane(100, {0, 0.01, 1.25 - R3}, R3, 50, 1.249999999999999)};
}

} // namespace

TEST_CASE("exact: sign of p + sigma sqrt(A) + tau sqrt(B)") {
    // sqrt(2) + sqrt(3) = 3.146... < sqrt(10) = 3.162...
    CHECK(SignPlusTwoSqrts(0, 1, 2, 1, 3) == 1);
    CHECK(SignPlusSqrt(0, -1, 10) == -1);
    CHECK(SignPlusTwoSqrts(mpq_class(0), 1, 2, -1, 10) == -1);
    CHECK(SignPlusTwoSqrts(-mpq_class(3146, 1000), 1, 2, 1, 3) == 1);  // 3.14626...
    CHECK(SignPlusTwoSqrts(-mpq_class(3147, 1000), 1, 2, 1, 3) == -1); // 3.14626...
    // sqrt(9/4) + sqrt(1/4) = 2 exactly; a hair more under one root tips it.
    CHECK(SignPlusTwoSqrts(2, -1, mpq_class(9, 4), -1, mpq_class(1, 4)) == 0);
    CHECK(SignPlusTwoSqrts(2, -1, mpq_class(9, 4) + mpq_class(1, mpz_class(1) << 200), -1,
                           mpq_class(1, 4)) == -1);
    // sqrt(8) - sqrt(2) = sqrt(2): p = 0 against two roots of opposite sign.
    CHECK(SignPlusTwoSqrts(0, 1, 8, -1, 2) == 1);
    CHECK(SignPlusTwoSqrts(0, 1, 8, -1, 8) == 0);
    CHECK(SignPlusSqrt(-3, 1, 9) == 0);
    CHECK(SignPlusSqrt(-3, 1, 10) == 1);
    CHECK(SignPlusSqrt(5, 0, 100) == 1);
}

TEST_CASE("exact: t rounded to the nearest long double") {
    const long double one = 1;
    auto root = [](mpq_class beta, int s, mpq_class disc, mpq_class a) {
        return ExactRoot{std::move(a), std::move(beta), std::move(disc), s};
    };
    // IEEE division and sqrt round correctly: the references.
    CHECK(RoundToLongDouble(root(468, 1, 0, 169)) == 468.0L / 169.0L);
    CHECK(RoundToLongDouble(root(0, 1, 2, 1)) == std::sqrt(2.0L));
    CHECK(RoundToLongDouble(root(0, 1, 8, 1)) == 2 * std::sqrt(2.0L));
    CHECK(RoundToLongDouble(root(5, -1, 16, 1)) == 1); // sqrt(disc) rational: 5 - 4
    // Halfway cases, for long double's significand of p bits: ties go to even, a hair above
    // goes up.
    const int p = std::numeric_limits<long double>::digits;
    const mpq_class ulp1(1, mpz_class(1) << (p - 1)); // ulp of [1, 2)
    CHECK(RoundToLongDouble(root(1 + ulp1 / 2, 1, 0, 1)) == 1);
    CHECK(RoundToLongDouble(root(1 + 3 * ulp1 / 2, 1, 0, 1)) == 1 + 2 * std::ldexp(one, 1 - p));
    CHECK(RoundToLongDouble(root(1 + ulp1 / 2, 1, mpq_class(1, mpz_class(1) << 300), 1)) ==
          1 + std::ldexp(one, 1 - p));
    CHECK(RoundToLongDouble(root(2 - ulp1 / 4, 1, 0, 1)) == 2); // rounds up across a binade
    CHECK(RoundToLongDouble(root(mpq_class(mpz_class(1) << 200), 1, 0, 1)) == std::ldexp(one, 200));
}

// For each width: float (24 bits), double (53, which long double is on macOS and Windows) and
// long double (64 bits on x87, 113 on a quad).
TEST_CASE_TEMPLATE("exact: a root rounded to the nearest float, double or long double", T, float,
                   double, long double) {
    auto root = [](mpq_class beta, int s, mpq_class disc, mpq_class a) {
        return ExactRoot{std::move(a), std::move(beta), std::move(disc), s};
    };
    const T one = 1;
    // IEEE division and sqrt round correctly in every width: the references.
    CHECK(RoundRoot<T>(root(468, 1, 0, 169)) == T(468) / T(169));
    CHECK(RoundRoot<T>(root(0, 1, 2, 1)) == std::sqrt(T(2)));
    CHECK(RoundRoot<T>(root(1, 1, 0, 3)) == one / T(3));
    // Halfway between 1 and its successor: to even (1); a hair above: up.
    const int p = std::numeric_limits<T>::digits;
    const mpq_class ulp1(1, mpz_class(1) << (p - 1));
    CHECK(RoundRoot<T>(root(1 + ulp1 / 2, 1, 0, 1)) == 1);
    CHECK(RoundRoot<T>(root(1 + ulp1 / 2, 1, mpq_class(1, mpz_class(1) << 300), 1)) ==
          std::nextafter(one, T(2)));
    CHECK(RoundRoot<T>(root(1 + 3 * ulp1 / 2, 1, 0, 1)) == 1 + 2 * std::ldexp(one, 1 - p));
    // The largest significand, every bit set, and its exact value back.
    const T most = std::nextafter(T(2), T(0)) * T(1024);
    CHECK(RoundRoot<T>(root(ExactValue(most), 1, 0, 1)) == most);
    CHECK(ExactValue(most) == (mpq_class((mpz_class(1) << p) - 1) * 2048) / (mpz_class(1) << p));
}

// NearestOf, which the depth view's numbers come from, in each width it runs in.
TEST_CASE_TEMPLATE("exact: a rational's nearest double or long double", T, double, long double) {
    const int p = std::numeric_limits<T>::digits;
    const mpq_class ulp1(1, mpz_class(1) << (p - 1));
    const T one = 1;
    CHECK(NearestOf<T>(mpq_class(1, 3)) == one / T(3));
    CHECK(NearestOf<T>(mpq_class(-468, 169)) == T(-468) / T(169));
    CHECK(NearestOf<T>(1 + ulp1 / 2) == 1); // a tie: to even
    CHECK(NearestOf<T>(1 + 3 * ulp1 / 2) == 1 + 2 * std::ldexp(one, 1 - p));
    CHECK(NearestOf<T>(1 + ulp1 / 2 + mpq_class(1, mpz_class(1) << 300)) ==
          std::nextafter(one, T(2)));
    // Within half an ulp of random rationals, and the same as NearestDouble in double.
    std::mt19937_64 rng(7);
    for (int i = 0; i < 2000; ++i) {
        // 30-bit numerators, 24-bit denominators: each fits any unsigned long.
        const mpq_class q(mpz_class(static_cast<unsigned long>(rng() >> 34)) - (1 << 29),
                          mpz_class(static_cast<unsigned long>(rng() >> 40) + 1));
        CAPTURE(q);
        const T v = NearestOf<T>(q);
        const mpq_class ulp = ExactValue(std::nextafter(v, T(2) * v) - v);
        CHECK(2 * abs(ExactValue(v) - q) <= abs(ulp));
        if constexpr (std::is_same_v<T, double>)
            CHECK(v == NearestDouble(q));
    }
}

TEST_CASE("exact: TraceRayExact's t is the true root rounded to nearest, its sphere the image's") {
    // Checked from the book's quadratic alone: a t^2 + b t + c changes sign (or is 0)
    // between the midpoints to t's neighbours, so the root is within half an ulp.
    const Scene scene = Figure2_10Scene();
    Canvas canvas(600, 600);
    RenderExact(scene, canvas);
    auto rational = [](long double v) { return ExactValue(v); };
    int hits = 0;
    for (int x = -300; x < 300; x += 23)
        for (int y = -300; y < 300; y += 19) {
            CAPTURE(x);
            CAPTURE(y);
            const ExactTrace trace = TraceRayExact(scene, 600, 600, x, y);
            REQUIRE(trace.color == canvas.At(ScreenX(600, x), ScreenY(600, y)));
            if (trace.sphere < 0)
                continue;
            ++hits;
            const Sphere& sphere = scene.spheres[static_cast<std::size_t>(trace.sphere)];
            const mpq_class D[3] = {mpq_class(x) / 600, mpq_class(y) / 600, 1};
            const mpq_class C[3] = {sphere.center.x, sphere.center.y, sphere.center.z};
            const mpq_class a = D[0] * D[0] + D[1] * D[1] + D[2] * D[2];
            const mpq_class b = -2 * (C[0] * D[0] + C[1] * D[1] + C[2] * D[2]);
            const mpq_class c = C[0] * C[0] + C[1] * C[1] + C[2] * C[2] - 1;
            auto f = [&](const mpq_class& t) -> mpq_class { return a * t * t + b * t + c; };
            const long double t = trace.t;
            const mpq_class below = (rational(t) + rational(std::nextafter(t, 0.0L))) / 2;
            const mpq_class above = (rational(t) + rational(std::nextafter(t, kInf))) / 2;
            CHECK(sgn(f(below)) * sgn(f(above)) <= 0);
            CHECK(t >= 1);
        }
    CHECK(hits > 50);
}

TEST_CASE("exact: rays exactly tangent are hits (disc = 0)") {
    SUBCASE("the Figure 2-10 scene at 600 x 600 has five tangent pixels, all red") {
        const Scene scene = Figure2_10Scene();
        const int tangent[5][2] = {{0, 0}, {200, -150}, {-200, -150}, {200, -300}, {-200, -300}};
        const ExactFilter filter(scene, 600, 600);
        for (const auto& p : tangent) {
            CAPTURE(p[0]);
            CAPTURE(p[1]);
            CHECK(BookDiscriminant(scene, 600, 600, p[0], p[1], scene.spheres[0]) == 0);
            CHECK(TraceRayExact(scene, 600, 600, p[0], p[1]).sphere == 0);
            CHECK(filter.Trace(p[0], p[1]) == ExactFilter::kUndecided); // no filter decides 0
        }
        // t = -b / 2a at the tangent point: 3 on the axis, 468/169 at V = (1/3, -1/4, 1).
        CHECK(TraceRayExact(scene, 600, 600, 0, 0).t == 3);
        CHECK(TraceRayExact(scene, 600, 600, 200, -150).t == 468.0L / 169.0L);
    }
    SUBCASE("a tangent ray the book's double misses") {
        // D = (13/84, 0, 1) against (0, 0, 255) r 39: r^2 (13^2 + 84^2) = 255^2 13^2.
        const Scene scene = With({{{0, 0, 255}, 39, kRed}});
        CHECK(BookDiscriminant(scene, 168, 1, 26, 0, scene.spheres[0]) == 0);
        const ExactTrace trace = TraceRayExact(scene, 168, 1, 26, 0);
        CHECK(trace.sphere == 0);
        CHECK(trace.color == kRed);
        CHECK(BookPixel(scene, 168, 1, 26, 0) == kGray); // rounding made disc < 0
    }
    SUBCASE("a circle of 20 tangent pixels at 60 x 60") {
        const Scene scene = TangentCircle();
        int tangent = 0;
        for (int x = -30; x < 30; ++x)
            for (int y = -30; y < 30; ++y)
                if (x * x + y * y == 625) {
                    ++tangent;
                    CHECK(BookDiscriminant(scene, 60, 60, x, y, scene.spheres[0]) == 0);
                    CHECK(TraceRayExact(scene, 60, 60, x, y).sphere == 0);
                }
        CHECK(tangent == 20);
        ExactImageStats stats;
        CheckFilteredEqualsUnfiltered(scene, 60, 60, &stats);
        CHECK(stats.pixels_settled_exactly >= 20);
    }
    SUBCASE("a near miss next to a tangent stays a miss") {
        Scene scene = With({{{0, 0, 255}, std::nextafter(39.0, 0.0), kRed}});
        CHECK(BookDiscriminant(scene, 168, 1, 26, 0, scene.spheres[0]) < 0);
        CHECK(TraceRayExact(scene, 168, 1, 26, 0).sphere == -1);
    }
}

TEST_CASE("exact: a root at exactly t = t_min = 1 counts") {
    // The ray of (-1, 0) at 64 x 64 is D = (-1/64, 0, 1); D - C = (0, 0, 1 - cz) has
    // length r, so D is on the sphere, and as the center is before the plane, t1 = 1.
    const double cz = 0.7505, r = 1 - cz; // r exact (Sterbenz)
    const Scene scene = With({{{-1.0 / 64, 0, cz}, r, kRed}});
    const ExactTrace trace = TraceRayExact(scene, 64, 64, -1, 0);
    CHECK(trace.sphere == 0);
    CHECK(trace.t == 1);
    CHECK(BookPixel(scene, 64, 64, -1, 0) == kGray); // the book's t1 = 0.99999999999999978
    auto [t1, t2] = IntersectRaySphere<double>(
        Vec3<double>(0, 0, 0), CanvasToViewport<double>(-1, 0, 64, 64, scene), scene.spheres[0]);
    CHECK(t1 < 1);
    CHECK(t2 < t1);
    SUBCASE("t = 1 as the nearer root t2, the far root behind it") {
        const Scene s2 = With({{{-1.0 / 64, 0, 1.25}, 0.25, kRed}, {{0, 0, 1.5}, 0.3, kBlue}});
        // red: t2 = 1 exactly; blue: t2 = 1.2 + ... > 1, so red is nearer.
        const ExactTrace e = TraceRayExact(s2, 64, 64, -1, 0);
        CHECK(e.sphere == 0);
        CHECK(e.t == 1);
    }
    CheckFilteredEqualsUnfiltered(CrossingPlane(), 64, 64);
}

TEST_CASE("exact: equal t keeps the earlier sphere") {
    // D = (1/3, 0, 1) meets (1, 0, 4) r 1 and (4, 0, 7) r 5 both first at t = 3.
    const Sphere A{{1, 0, 4}, 1, kRed}, B{{4, 0, 7}, 5, kBlue};
    const Scene AB = With({A, B}), BA = With({B, A});
    CHECK(TraceRayExact(AB, 3, 1, 1, 0).sphere == 0);
    CHECK(TraceRayExact(AB, 3, 1, 1, 0).t == 3);
    CHECK(TraceRayExact(BA, 3, 1, 1, 0).sphere == 0);
    CHECK(TraceRayExact(AB, 3, 1, 1, 0).color == kRed);
    CHECK(TraceRayExact(BA, 3, 1, 1, 0).color == kBlue);
    // The book's double rounds the two 3s apart and shows blue in both orders.
    CHECK(BookPixel(AB, 3, 1, 1, 0) == kBlue);
    CHECK(BookPixel(BA, 3, 1, 1, 0) == kBlue);
    SUBCASE("the filter cannot decide the tie, the whole render still keeps the first") {
        CHECK(ExactFilter(AB, 3, 1).Trace(1, 0) == ExactFilter::kUndecided);
        Canvas ab(3, 1), ba(3, 1);
        RenderExact(AB, ab);
        RenderExact(BA, ba);
        CHECK(ab.At(ScreenX(3, 1), 0) == kRed);
        CHECK(ba.At(ScreenX(3, 1), 0) == kBlue);
    }
    SUBCASE("near ties: one ulp of radius decides, against the book's rounding") {
        // B one ulp larger meets the ray just before t = 3: the later sphere wins.
        const Sphere B_larger{{4, 0, 7}, std::nextafter(5.0, 6.0), kBlue};
        const Sphere B_smaller{{4, 0, 7}, std::nextafter(5.0, 4.0), kBlue};
        const Scene larger = With({A, B_larger}), smaller = With({A, B_smaller});
        CHECK(TraceRayExact(larger, 3, 1, 1, 0).sphere == 1);
        CHECK(TraceRayExact(smaller, 3, 1, 1, 0).sphere == 0);
        Canvas l(3, 1), s(3, 1);
        RenderExact(larger, l);
        RenderExact(smaller, s);
        CHECK(l.At(ScreenX(3, 1), 0) == kBlue);
        CHECK(s.At(ScreenX(3, 1), 0) == kRed);
        CHECK(BookPixel(smaller, 3, 1, 1, 0) == kBlue); // the book's t for B is still < A's
    }
    SUBCASE("the same sphere twice: the first wins every pixel") {
        Canvas canvas(64, 64);
        RenderExact(Duplicates(), canvas);
        int blue = 0, red = 0;
        for (const Color& c : canvas.Pixels()) {
            blue += c == kBlue;
            red += c == kRed;
        }
        CHECK(blue == 0);
        CHECK(red > 0);
    }
}

TEST_CASE("exact: the double book gets these wrong, exact gets them right") {
    SUBCASE("a unit sphere at 1e8 through a telephoto viewport") {
        const Scene scene = Telephoto(1e8);
        Canvas exact(64, 64), book(64, 64);
        RenderExact(scene, exact);
        Render<double>(scene, book);
        const int wrong = DifferingPixels(exact, book);
        CHECK(wrong > 0);
        // Each pixel's true answer is the sign of the book's own b^2 - 4ac in rationals.
        int checked = 0;
        for (int x = -32; x < 32; ++x)
            for (int y = -32; y < 32; ++y) {
                const bool hit = BookDiscriminant(scene, 64, 64, x, y, scene.spheres[0]) >= 0;
                const Color want = hit ? kRed : kGray;
                checked += exact.At(ScreenX(64, x), ScreenY(64, y)) == want;
            }
        CHECK(checked == 64 * 64);
    }
}

TEST_CASE("exact: the camera inside a sphere, spheres behind the camera") {
    const Scene scene = Inside();
    // Inside the red sphere (r 10 about O): t2 < 0 < 1 < t1 = 10 / |D| on the axis.
    CHECK(TraceRayExact(scene, 64, 64, 0, 0).sphere == 0);
    CHECK(TraceRayExact(scene, 64, 64, 0, 0).t == 10);
    // The blue sphere's surface passes through O: looking down, t2 = 0 < 1 < t1.
    const ExactTrace down = TraceRayExact(scene, 64, 64, 0, -32); // D = (0, -1/2, 1)
    CHECK(down.sphere == 1);
    CHECK(down.t == 2.4L); // c = 0, so t1 = -b / a = 2 <C, D> / <D, D> = 3 / (5/4)
    // The green sphere behind the camera is never seen, however it is looked at.
    const Scene behind = With({{{0, 0, -5}, 1, kGreen}, {{1, 2, -3}, 2, kGreen}});
    const ExactTrace none = TraceRayExact(behind, 32, 32, 0, 0);
    CHECK(none.sphere == -1);
    CHECK(none.t == kInf);
    CHECK(none.color == kGray);
    Canvas canvas(32, 32);
    RenderExact(behind, canvas);
    for (const Color& c : canvas.Pixels())
        CHECK(c == kGray);
    CheckFilteredEqualsUnfiltered(scene, 64, 64);
    SUBCASE("the camera exactly on a huge sphere's surface: c = 0, decided in double") {
        const Scene on = With({{{0, 0, 1e30}, 1e30, kRed}});
        ExactImageStats stats;
        CheckFilteredEqualsUnfiltered(on, 32, 32, &stats);
        CHECK(stats.pixels_settled_exactly == 0); // c is exact per sphere, its bound 0
        Canvas canvas(32, 32);
        RenderExact(on, canvas);
        for (const Color& c : canvas.Pixels())
            CHECK(c == kRed); // t2 = 0 < 1 < t1 = 2 <C, D> / <D, D>
    }
}

TEST_CASE("exact: bad scenes are refused, out-of-range scenes are settled exactly") {
    Canvas canvas(8, 8);
    Scene nan = Figure2_10Scene();
    nan.spheres[1].radius = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_AS(RenderExact(nan, canvas), std::invalid_argument);
    Scene inf = Figure2_10Scene();
    inf.Vw = std::numeric_limits<double>::infinity();
    CHECK_THROWS_AS(RenderExactUnfiltered(inf, canvas), std::invalid_argument);
    Scene flat = Figure2_10Scene();
    flat.d = 0;
    CHECK_THROWS_AS(TraceRayExact(Figure2_10Scene(), 0, 8, 0, 0), std::invalid_argument);
    CHECK_THROWS_WITH_AS(TraceRayExact(flat, 8, 8, 0, 0),
                         "the exact image needs projection_plane_d > 0", std::invalid_argument);

    // Outside [2^-100, 2^100] the filter's bound is not proven: every pixel goes to GMP.
    const double k = std::ldexp(1.0, -120); // scaling every length by 2^-120 is exact
    const Scene tiny = With({{{0, 0, 3 * k}, k, kRed}, {{k, 0, 4 * k}, k, kBlue}}, k, k, k);
    CHECK_FALSE(ExactFilter::Applies(tiny, 16, 16));
    CHECK(ExactFilter::Applies(Figure2_10Scene(), 600, 600));
    CHECK(ExactFilter::Applies(With({{{1e30, -1e-30, 0}, 1e30, kRed}}, 1e-30, 1e30, 1e30), 16384,
                               16384));
    ExactImageStats stats;
    Canvas small(16, 16), unit(16, 16);
    RenderExact(tiny, small, &stats);
    CHECK(stats.pixels == 256);
    CHECK(stats.pixels_settled_exactly == 256);
    // t is unchanged when every length is scaled: the same image as at scale 1.
    RenderExact(With({{{0, 0, 3}, 1, kRed}, {{1, 0, 4}, 1, kBlue}}), unit);
    CHECK(DifferingPixels(small, unit) == 0);
}

TEST_CASE("exact: the filter decides almost every pixel of the Figure 2-10 scene") {
    const Scene scene = Figure2_10Scene();
    ExactImageStats stats;
    Canvas exact(600, 600), book(600, 600);
    RenderExact(scene, exact, &stats);
    CHECK(stats.pixels == 360000);
    // The five tangent pixels must go to GMP; at most one pixel in ten thousand does.
    CHECK(stats.pixels_settled_exactly >= 5);
    CHECK(stats.pixels_settled_exactly <= 36);
    // On this scene the book's double is right everywhere: the exact image is Figure 2-11.
    Render<double>(scene, book);
    CHECK(DifferingPixels(exact, book) == 0);
    const Canvas golden = ReadPNG(CGFS_SOURCE_DIR "/tests/data/golden/fig2_11_600x600.png");
    CHECK(DifferingPixels(exact, golden) == 0);
}

TEST_CASE("exact: filtered equals unfiltered on the default scene, 64 x 64") {
    ExactImageStats stats;
    CheckFilteredEqualsUnfiltered(Figure2_10Scene(), 64, 64, &stats);
    CHECK(stats.pixels == 4096);
    CHECK(stats.pixels_settled_exactly >= 1); // (0, 0) is tangent to the red sphere
    CHECK(stats.pixels_settled_exactly <= 4);
}

TEST_CASE("exact: a repeated sphere is left out, not settled in GMP") {
    // The blue copy of the red sphere never wins TraceRay's strict <; left out, the
    // filter needs GMP only as often as for the scene written without it.
    Canvas filtered(32, 32), unfiltered(32, 32), without_copy(32, 32);
    ExactImageStats stats, stats_without_copy;
    RenderExact(Duplicates(), filtered, &stats);
    RenderExactUnfiltered(Duplicates(), unfiltered);
    RenderExact(With({Duplicates().spheres[0], Duplicates().spheres[2]}), without_copy,
                &stats_without_copy);
    CHECK(DifferingPixels(filtered, unfiltered) == 0);
    CHECK(DifferingPixels(filtered, without_copy) == 0);
    CHECK(stats.pixels_settled_exactly == stats_without_copy.pixels_settled_exactly);
    CHECK(stats.pixels_settled_exactly < 10);
    CHECK(std::count(filtered.Pixels().begin(), filtered.Pixels().end(), kBlue) == 0);
    CHECK(std::count(filtered.Pixels().begin(), filtered.Pixels().end(), kRed) > 100);
}

TEST_CASE("exact: double-double arithmetic stays within its proven bounds") {
    // Against rationals: TwoSum and TwoProd exact; Add within 3.001 u^2 (|x| + |y|); Mul within
    // 3.001 u^2 |x b| by a double, 8.01 u^2 |x y| by a pair; every result normalized.
    std::mt19937_64 rng(20261215);
    auto random_double = [&](int scale) {
        const double m = std::uniform_real_distribution<double>(-1, 1)(rng);
        return std::ldexp(m,
                          static_cast<int>(rng() % static_cast<unsigned>(2 * scale + 1)) - scale);
    };
    auto pair = [&](int scale) { // a normalized pair: hi, then a low part below its ulp / 2
        const double hi = random_double(scale);
        return TwoSum(hi, hi * std::ldexp(random_double(0), -54));
    };
    auto value = [](DoubleDouble x) -> mpq_class { return mpq_class(x.hi) + mpq_class(x.lo); };
    auto normalized = [](DoubleDouble x) { return x.hi + x.lo == x.hi; };
    const mpq_class u2(1, mpz_class(1) << 106); // u^2
    for (int trial = 0; trial < 2000; ++trial) {
        CAPTURE(trial);
        const double a = random_double(60), b = random_double(60);
        const mpq_class A(a), B(b), exact_sum = A + B, exact_product = A * B;
        CHECK(value(TwoSum(a, b)) == exact_sum);
        CHECK(value(TwoProd(a, b)) == exact_product);
        const DoubleDouble x = pair(60), y = trial % 3 ? pair(60) : Neg(TwoSum(x.hi, 0));
        const mpq_class X = value(x), Y = value(y);
        const DoubleDouble sum = Add(x, y), product = Mul(x, y), scaled = Mul(x, b);
        CHECK(normalized(sum));
        CHECK(normalized(product));
        CHECK(normalized(scaled));
        const mpq_class sum_error = abs(value(sum) - (X + Y)),
                        sum_bound = mpq_class(3001, 1000) * u2 * (abs(X) + abs(Y));
        const mpq_class product_error = abs(value(product) - X * Y),
                        product_bound = mpq_class(801, 100) * u2 * abs(X * Y);
        const mpq_class scaled_error = abs(value(scaled) - X * B),
                        scaled_bound = mpq_class(3001, 1000) * u2 * abs(X * B);
        CHECK(sum_error <= sum_bound);
        CHECK(product_error <= product_bound);
        CHECK(scaled_error <= scaled_bound);
        CHECK(Less(x, y) == (X < Y));
    }
}

TEST_CASE("exact: double-double settles what double cannot, GMP only true ties") {
    SUBCASE("two spheres one ulp apart: the filter defers, double-double picks the nearer") {
        const Scene scene = Concentric(2, {0, 0, 3}, 1, true); // the larger, later, is nearer
        CHECK(ExactFilter(scene, 8, 8).Trace(0, 0) == ExactFilter::kUndecided);
        std::vector<Contender> contenders;
        ExactFilter(scene, 8, 8).Sift(0, 0, contenders);
        CHECK(contenders.size() == 2);
        ExactDoubleDouble(scene, 8, 8).Refine(0, 0, contenders);
        REQUIRE(contenders.size() == 1);
        CHECK(contenders[0].sphere == 1);
        CHECK(contenders[0].s == -1);
        CHECK(ExactScene(scene, 8, 8).Trace(0, 0) == 1);
    }
    SUBCASE("a miss by one ulp of radius next to a tangent: undecided in double, then out") {
        const Scene scene = With({{{0, 0, 255}, std::nextafter(39.0, 0.0), kRed}});
        std::vector<Contender> contenders;
        ExactFilter(scene, 168, 1).Sift(26, 0, contenders);
        REQUIRE(contenders.size() == 1);
        CHECK(contenders[0].s == 0); // disc < 0 by 2^-52 of its terms
        ExactDoubleDouble(scene, 168, 1).Refine(26, 0, contenders);
        CHECK(contenders.empty());
        ExactStagedTracer tracer(scene, 168, 1);
        CHECK(tracer.Trace(26, 0) == -1);
        CHECK(tracer.Stats().by_double_double == 1);
    }
    SUBCASE("an exact tie at t = 3 reaches GMP with only the two spheres that tie") {
        Scene scene = With({{{1, 0, 4}, 1, kRed}, {{4, 0, 7}, 5, kBlue}}); // D = (1/3, 0, 1)
        for (int i = 0; i < 50; ++i) // behind the camera: decided, and left out, by the filter
            scene.spheres.push_back({{0, 0, -10.0 - i}, 1, kGreen});
        ExactStagedTracer tracer(scene, 3, 1);
        CHECK(tracer.Trace(1, 0) == 0);
        CHECK(tracer.Stats().by_rationals == 1);
        CHECK(tracer.Stats().spheres_in_rationals == 2);
    }
    SUBCASE("a sphere through the plane at the pixel: f(1) = 0 goes to GMP alone") {
        const Scene scene = NearPlane(100, {0, 0, 1 + 1e15}, 1e15, 40);
        ExactStagedTracer tracer(scene, 8, 8);
        CHECK(tracer.Trace(0, 0) == 40); // t2 = 1 exactly on the axis
        CHECK(tracer.Stats().spheres_in_rationals == 1);
        CHECK(tracer.Trace(1, 1) == 40); // f(1) = |D|^2 - 1 > 0, decided in double-double
        CHECK(tracer.Stats().by_double_double == 1);
    }
}

TEST_CASE("exact: full-mantissa tangents stay undecided in double-double, GMP says hit") {
    // C = 2D + (r, 0, 0) for D = (0, y/16, 1.1): the ray's distance to C is r, disc = 0
    // exactly, yet beta^2 and a c need more than 106 bits: double-double cannot call it.
    int tangents = 0;
    for (const double r : {0.70710678118654757, 0.57735026918962573, 0.31830988618379069,
                           1.7320508075688772, 0.69314718055994529, 2.7182818284590451}) {
        for (int y = -7; y <= 7; y += 2) {
            CAPTURE(r);
            CAPTURE(y);
            const Scene scene = With({{{r, y / 8.0, 2.2}, r, kRed}}, 1, 1, 1.1);
            REQUIRE(BookDiscriminant(scene, 16, 16, 0, y, scene.spheres[0]) == 0);
            std::vector<Contender> contenders = {{0, 0, {}, {}}};
            ExactDoubleDouble(scene, 16, 16).Refine(0, y, contenders);
            REQUIRE(contenders.size() == 1);
            CHECK(contenders[0].s == 0); // no sign for a disc of exactly 0
            ExactStagedTracer tracer(scene, 16, 16);
            CHECK(tracer.Trace(0, y) == 0);
            CHECK(tracer.Stats().by_rationals == 1);
            ++tangents;
        }
    }
    CHECK(tangents == 48);
}

TEST_CASE("exact: full-mantissa roots at exactly t = 1 stay undecided in double-double") {
    // C = (0, Dy, d/2), r = d/2: D = (0, Dy, d) is on the sphere, f(1) = 0 and t1 = 1, while
    // a and beta need more than 106 bits; a wrong sign of f(1) would drop the sphere.
    const double Vh = 0.91629073187415511;
    int roots = 0;
    for (const double d : {1.1, 0.70710678118654757, 1.7320508075688772, 3.1415926535897931}) {
        for (const int y : {-4, -2, -1, 1, 2, 4}) {
            CAPTURE(d);
            CAPTURE(y);
            const Scene scene = With({{{0, y * Vh / 16, d / 2}, d / 2, kRed}}, 1, Vh, d);
            const ExactTrace exact = TraceRayExact(scene, 16, 16, 0, y);
            REQUIRE(exact.sphere == 0);
            REQUIRE(exact.t == 1);
            std::vector<Contender> contenders = {{0, 0, {}, {}}};
            ExactDoubleDouble(scene, 16, 16).Refine(0, y, contenders);
            REQUIRE(contenders.size() == 1);
            CHECK(contenders[0].s == 0);
            ExactStagedTracer tracer(scene, 16, 16);
            CHECK(tracer.Trace(0, y) == 0);
            ++roots;
        }
    }
    CHECK(roots == 24);
}

TEST_CASE("exact: filtered equals unfiltered on small scenes that defeat the double filter") {
    // The staged decision (filter, sphere by sphere, double-double, GMP) against pure GMP.
    const std::vector<Scene> scenes = SmallAdversarialScenes();
    for (std::size_t i = 0; i < scenes.size(); ++i) {
        CAPTURE(i);
        REQUIRE(ExactFilter::Applies(scenes[i], 24, 24));
        ExactImageStats stats;
        CheckFilteredEqualsUnfiltered(scenes[i], 24, 24, &stats);
        CHECK(stats.pixels_settled_exactly <= 4); // the one pixel where f(1) = 0, at most
        CheckFilteredEqualsUnfiltered(scenes[i], 17, 13);
    }
}

TEST_SUITE("slow") {
    TEST_CASE("exact: filtered equals unfiltered on the exact-cost scenes") {
        // 10000 spheres one ulp apart, full mantissas, a sphere almost the projection plane
        // among spheres behind the camera: 17 x 13, every pixel against pure GMP (5 x 4 under
        // an emulator, where GMP runs some 15 times slower).
        const bool emulated = std::getenv("CGFS_EMULATED") != nullptr;
        for (const char* name :
             {"concentric_ulp_10000", "concentric_ulp_3000_down", "concentric_ulp_1000_inside",
              "full_mantissa_10000", "full_mantissa_4000_down", "full_mantissa_1500_inside",
              "near_plane_10000", "near_plane_5000_last", "near_plane_2000_inside"}) {
            CAPTURE(name);
            const Scene scene =
                LoadSceneFile(std::string(CGFS_TEST_SCENES_DIR "/") + name + ".scene");
            CheckFilteredEqualsUnfiltered(scene, emulated ? 5 : 17, emulated ? 4 : 13);
        }
    }

    TEST_CASE("exact: filtered equals unfiltered on random scenes across the range") {
        // Scaling every length by 2^k leaves every t, so every pixel, unchanged: the filtered
        // render at scale 2^k must equal the unfiltered one at scale 1, for k up to +-90.
        std::mt19937_64 rng(20261213);
        auto uniform = [&](double lo, double hi) {
            return std::uniform_real_distribution<double>(lo, hi)(rng);
        };
        for (int trial = 0; trial < 150; ++trial) {
            Scene unit = With({}, uniform(0.25, 4), uniform(0.25, 4), uniform(0.25, 2));
            const int spheres = 1 + trial % 4;
            for (int i = 0; i < spheres; ++i) {
                const double z = uniform(-2, 8);
                unit.spheres.push_back({{uniform(-2, 2) * z, uniform(-2, 2) * z, z},
                                        uniform(0.05, 3),
                                        Color{static_cast<std::uint8_t>(40 * i), 0, 0}});
            }
            if (trial % 5 == 0) // a duplicate: ties on every pixel it covers
                unit.spheres.push_back(unit.spheres.front());
            const int k = static_cast<int>(rng() % 181) - 90;
            Scene scaled = unit;
            scaled.Vw = std::ldexp(unit.Vw, k);
            scaled.Vh = std::ldexp(unit.Vh, k);
            scaled.d = std::ldexp(unit.d, k);
            for (Sphere& s : scaled.spheres) {
                s.center = {std::ldexp(s.center.x, k), std::ldexp(s.center.y, k),
                            std::ldexp(s.center.z, k)};
                s.radius = std::ldexp(s.radius, k);
            }
            CAPTURE(trial);
            CAPTURE(k);
            REQUIRE(ExactFilter::Applies(scaled, 16, 12));
            Canvas filtered(16, 12), unfiltered(16, 12);
            RenderExact(scaled, filtered);
            RenderExactUnfiltered(unit, unfiltered);
            CHECK(DifferingPixels(filtered, unfiltered) == 0);
        }
    }

    TEST_CASE("exact: filtered equals unfiltered at the parser's extreme magnitudes") {
        // Every number 0, 1e-30 or 1e30 and mixes of them: the bound must hold at the ends.
        const double lo = 1e-30, hi = 1e30;
        const std::vector<Scene> scenes = {
            With({{{0, 0, hi}, hi / 2, kRed}, {{lo, 0, lo}, lo, kBlue}}, hi, hi, hi),
            With({{{0, 0, hi}, hi, kRed}, {{0, -lo, 3 * lo}, lo, kBlue}}, lo, lo, lo),
            With({{{hi, hi, hi}, hi, kRed}, {{-lo, lo, lo}, hi, kBlue}}, hi, lo, lo),
            With({{{0, -hi, 0}, hi, kGreen}, {{0, 0, lo}, lo, kRed}}, lo, lo, lo),
            With({{{lo, lo, hi}, lo, kRed}, {{0, 0, hi}, 1, kBlue}}, lo, lo, hi),
        };
        for (std::size_t i = 0; i < scenes.size(); ++i) {
            CAPTURE(i);
            REQUIRE(ExactFilter::Applies(scenes[i], 16, 16));
            CheckFilteredEqualsUnfiltered(scenes[i], 16, 16);
            // The widest canvas the command line allows: |C_x| up to 8192 in E1.
            REQUIRE(ExactFilter::Applies(scenes[i], 16384, 1));
            CheckFilteredEqualsUnfiltered(scenes[i], 16384, 1);
        }
    }

    TEST_CASE("exact: filtered equals unfiltered on hard scenes, 64 x 64") {
        for (double distance : {1e4, 1e6, 1e8}) {
            CAPTURE(distance);
            ExactImageStats stats;
            CheckFilteredEqualsUnfiltered(Telephoto(distance), 64, 64, &stats);
            CHECK(stats.by_filter == stats.pixels); // Lagrange's form: the one pass decides all
        }
        CheckFilteredEqualsUnfiltered(Duplicates(), 64, 64);
        CheckFilteredEqualsUnfiltered(EqualDepth(), 64, 64);
        CheckFilteredEqualsUnfiltered(Ground(), 64, 64);
        CheckFilteredEqualsUnfiltered(Figure2_10Scene(), 63, 65); // odd sizes, other loop bounds
    }
}
