// --precision: book in double is the demo's arithmetic bit for bit, no FMA,
// each precision's stated range (docs/precision.md) and RenderVariant.

#include "chapter02_basic/arithmetic/intersect_ray_sphere_stable.h"
#include "chapter02_basic/arithmetic/quadratic_coefficients.h"
#include "chapter02_basic/canvas_to_viewport.h"
#include "chapter02_basic/intersect_ray_sphere.h"
#include "chapter02_basic/program/app.h"
#include "chapter02_basic/render.h"
#include "chapter02_basic/variants/variant.h"
#include "common/image_file.h"

#include <doctest/doctest.h>
#include <gmpxx.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>

using namespace cgfs;

namespace {

const double inf = std::numeric_limits<double>::infinity();

// One IEEE binary64 rounding per operation: the volatile store cannot be fused away.
double Op(double x) {
    volatile double v = x;
    return v;
}

// The demo's DotProduct: v1[0]*v2[0] + v1[1]*v2[1] + v1[2]*v2[2], left to right.
double DemoDot(const double u[3], const double v[3]) {
    return Op(Op(Op(u[0] * v[0]) + Op(u[1] * v[1])) + Op(u[2] * v[2]));
}

struct DemoValues {
    double a, b, c, discriminant, t1, t2;
};

// Listing 2-5 written out as the book's JavaScript demo evaluates it.
DemoValues DemoIntersectRaySphere(const double O[3], const double D[3], const double center[3],
                                  double r) {
    const double CO[3] = {Op(O[0] - center[0]), Op(O[1] - center[1]), Op(O[2] - center[2])};
    const double a = DemoDot(D, D);
    const double b = Op(2 * DemoDot(CO, D));
    const double c = Op(DemoDot(CO, CO) - Op(r * r));
    const double discriminant = Op(Op(b * b) - Op(Op(4 * a) * c));
    if (discriminant < 0)
        return {a, b, c, discriminant, inf, inf};
    const double t1 = Op(Op(-b + Op(std::sqrt(discriminant))) / Op(2 * a));
    const double t2 = Op(Op(-b - Op(std::sqrt(discriminant))) / Op(2 * a));
    return {a, b, c, discriminant, t1, t2};
}

std::uint64_t Bits(double v) {
    return std::bit_cast<std::uint64_t>(v);
}

// Deterministic random numbers: signed magnitudes 10^U(lo, hi).
struct Random {
    std::mt19937_64 engine;
    explicit Random(std::uint64_t seed) : engine(seed) {}
    double Unit() { return double(engine() >> 11) * 0x1p-53; }
    double Magnitude(double lo, double hi) { return std::pow(10.0, lo + (hi - lo) * Unit()); }
    double Signed(double lo, double hi) { return (engine() & 1 ? -1 : 1) * Magnitude(lo, hi); }
    int Int(int lo, int hi) { return lo + int(engine() % std::uint64_t(hi - lo + 1)); }
};

Scene With(std::vector<Sphere> spheres) {
    Scene s;
    s.spheres = std::move(spheres);
    return s;
}

} // namespace

TEST_CASE("book in double: Listing 2-5 bit for bit as the demo computes it") {
    Random random(20261213);
    int cases = 0, hits = 0, nans = 0;
    auto check = [&](const double O[3], const double D[3], const double C[3], double r) {
        const Sphere sphere{{C[0], C[1], C[2]}, r, {0, 0, 0}};
        const Vec3<double> o(O[0], O[1], O[2]), d(D[0], D[1], D[2]);
        const DemoValues demo = DemoIntersectRaySphere(O, D, C, r);
        const RaySphereQuadratic<double> abc = QuadraticCoefficients(o, d, sphere);
        const std::pair<double, double> roots = IntersectRaySphere(o, d, sphere);
        const double t1 = roots.first, t2 = roots.second;
        cases++;
        hits += demo.discriminant >= 0;
        nans += std::isnan(demo.t1);
        const bool same = Bits(abc.a) == Bits(demo.a) && Bits(abc.b) == Bits(demo.b) &&
                          Bits(abc.c) == Bits(demo.c) && Bits(t1) == Bits(demo.t1) &&
                          Bits(t2) == Bits(demo.t2);
        if (!same) {
            CAPTURE(O[0]);
            CAPTURE(D[0]);
            CAPTURE(C[0]);
            CAPTURE(r);
            CAPTURE(t1);
            CAPTURE(demo.t1);
            CAPTURE(t2);
            CAPTURE(demo.t2);
            FAIL_CHECK("IntersectRaySphere<double> differs from the demo's arithmetic");
        }
    };
    for (int i = 0; i < 20000; i++) {
        // Anything within the parser's range [1e-30, 1e30].
        const double O[3] = {random.Signed(-30, 30), random.Signed(-30, 30),
                             random.Signed(-30, 30)};
        const double D[3] = {random.Signed(-30, 30), random.Signed(-30, 30),
                             random.Signed(-30, 30)};
        const double C[3] = {random.Signed(-30, 30), random.Signed(-30, 30),
                             random.Signed(-30, 30)};
        check(O, D, C, random.Magnitude(-30, 30));
    }
    for (int i = 0; i < 20000; i++) {
        // Render's rays: O = 0, D from CanvasToViewport on a random canvas and viewport.
        Scene scene;
        scene.Vw = random.Magnitude(-3, 3);
        scene.Vh = random.Magnitude(-3, 3);
        scene.d = random.Magnitude(-3, 3);
        const int Cw = random.Int(1, 16384), Ch = random.Int(1, 16384);
        const Vec3<double> V = CanvasToViewport(random.Int(-Cw / 2, (Cw - 1) / 2),
                                                random.Int(-Ch / 2, (Ch - 1) / 2), Cw, Ch, scene);
        const double O[3] = {0, 0, 0}, D[3] = {V.x, V.y, V.z};
        const double C[3] = {random.Signed(-3, 3), random.Signed(-3, 3), random.Signed(0, 8)};
        check(O, D, C, random.Magnitude(-6, 8));
    }
    for (int i = 0; i < 20000; i++) {
        // c ~ 0: the camera on the sphere's surface; b^2 ~ 4ac: rays grazing it.
        const double r = random.Magnitude(-8, 8), s = random.Magnitude(-8, 8);
        const double C[3] = {s * random.Signed(-1, 0), s * random.Signed(-1, 0), s};
        const Vec3<double> n = glm::normalize(
            Vec3<double>(random.Signed(-1, 0), random.Signed(-1, 0), random.Signed(-1, 0)));
        const double O[3] = {C[0] + r * n.x, C[1] + r * n.y, C[2] + r * n.z};
        const double D[3] = {random.Signed(-2, 2), random.Signed(-2, 2), random.Signed(-2, 2)};
        check(O, D, C, r);
        const Vec3<double> toward(C[0], C[1], C[2]);
        const Vec3<double> side = glm::normalize(glm::cross(toward, Vec3<double>(n)));
        const double O0[3] = {0, 0, 0};
        const double G[3] = {C[0] + r * side.x, C[1] + r * side.y, C[2] + r * side.z};
        check(O0, G, C, r);
    }
    for (int i = 0; i < 20000; i++) {
        // Garbage: magnitudes that overflow to inf or underflow to 0 and give NaN.
        const double lo = i % 2 ? 100 : -300, hi = i % 2 ? 300 : -100;
        const double O[3] = {random.Signed(lo, hi), random.Signed(lo, hi), random.Signed(lo, hi)};
        const double D[3] = {random.Signed(lo, hi), random.Signed(lo, hi), random.Signed(lo, hi)};
        const double C[3] = {random.Signed(lo, hi), random.Signed(lo, hi), random.Signed(lo, hi)};
        check(O, D, C, random.Magnitude(lo, hi));
    }
    CHECK(cases == 100000);
    // The cases reach both branches of Listing 2-5, and NaN.
    CHECK(hits > 10000);
    CHECK(cases - hits > 10000);
    CHECK(nans > 100);
}

TEST_CASE("no fused multiply-add: -ffp-contract=off and no FMA instructions") {
#if defined(__FMA__) || defined(__FMA4__)
    constexpr bool kFmaTarget = true;
#else
    constexpr bool kFmaTarget = false;
#endif
    CHECK_FALSE(kFmaTarget);
    // x*x = 1 + 2^-29 + 2^-60 rounds to y; fused, x*x - y would be 2^-60.
    volatile double vx = 1 + 0x1p-30, vy = 1 + 0x1p-29;
    const double x = vx, y = vy;
    CHECK(x * x - y == 0.0);
    // The same in Listing 2-5's own b*b - 4*a*c: a = 1, b = 2x, c = y, disc = 4(x^2 - y).
    const Sphere sphere{{0, 0, -x}, std::sqrt(x * x - y + 0x1p-60), {0, 0, 0}};
    const RaySphereQuadratic<double> abc =
        QuadraticCoefficients<double>({0, 0, 0}, {0, 0, 1}, sphere);
    CHECK(abc.b * abc.b - 4 * abc.a * abc.c == Op(Op(abc.b * abc.b) - Op(Op(4 * abc.a) * abc.c)));
}

TEST_CASE("stated ranges lie inside the derived bounds") {
    // min^4 / 2^26 = the smallest normal, 32 max^4 = the largest finite (docs/precision.md).
    CHECK(DerivedRange(Precision::float_).min == 0x1p-25);
    CHECK(DerivedRange(Precision::double_).min == 0x1p-249);
    CHECK(DerivedRange(Precision::float_).max ==
          doctest::Approx(std::sqrt(std::sqrt(double(std::numeric_limits<float>::max()) / 32))));
    CHECK(DerivedRange(Precision::double_).max ==
          doctest::Approx(std::sqrt(std::sqrt(std::numeric_limits<double>::max() / 32))));
    for (Precision p :
         {Precision::float_, Precision::double_, Precision::long_double, Precision::exact}) {
        CAPTURE(Name(p));
        CHECK(StatedRange(p).min >= DerivedRange(p).min);
        CHECK(StatedRange(p).max <= DerivedRange(p).max);
    }
    // float is narrower than the parser's [1e-30, 1e30]; the others hold all of it.
    CHECK(StatedRange(Precision::float_).min > 1e-30);
    CHECK(StatedRange(Precision::float_).max < 1e30);
    for (Precision p : {Precision::double_, Precision::long_double, Precision::exact}) {
        CHECK(StatedRange(p).min <= 1e-30);
        CHECK(StatedRange(p).max >= 1e30);
    }
    if (std::numeric_limits<long double>::max_exponent >= 4 * 1024) { // x87 extended
        CHECK(StatedRange(Precision::long_double).min == std::numeric_limits<double>::denorm_min());
        CHECK(StatedRange(Precision::long_double).max == std::numeric_limits<double>::max());
    }
}

TEST_CASE("float's range: its ends are where b*b underflows and 4ac overflows") {
    // The worst pixel: the canvas's corner on a 16384-wide canvas, every number at the bound.
    auto worst = [](float v, int Cw) {
        Scene scene;
        scene.Vw = scene.Vh = scene.d = v;
        const Vec3<float> D = CanvasToViewport<float>(-Cw / 2, -Cw / 2, Cw, Cw, scene);
        const Sphere sphere{{v, v, -double(v)}, v, {0, 0, 0}};
        return QuadraticCoefficients<float>({0, 0, 0}, D, sphere);
    };
    const RaySphereQuadratic<float> big = worst(1e9f, 16384);
    CHECK(std::isfinite(big.b * big.b));
    CHECK(std::isfinite(4 * big.a * big.c));
    const RaySphereQuadratic<float> bigger = worst(1e10f, 16384);
    CHECK(std::isinf(4 * bigger.a * bigger.c));
    // The smallest b: one term CO_x D_x with D_x = m / 16384 (pixel x = -1 of 16384).
    auto smallest_b = [](float m) {
        Scene scene;
        scene.Vw = scene.Vh = scene.d = m;
        const Vec3<float> D = CanvasToViewport<float>(-1, 0, 16384, 16384, scene);
        return QuadraticCoefficients<float>({0, 0, 0}, D, {{m, 0, 0}, m, {0, 0, 0}}).b;
    };
    const float b = smallest_b(float(StatedRange(Precision::float_).min));
    CHECK(std::isnormal(b * b));
    const float b_at_bound = smallest_b(0x1p-25f);
    CHECK(b_at_bound * b_at_bound == std::numeric_limits<float>::min());
    const float b_below = smallest_b(0x1p-26f);
    CHECK_FALSE(std::isnormal(b_below * b_below));
}

TEST_CASE("double's range: the parser's extremes on a 16384 canvas stay finite and normal") {
    // Every number at 1e30, the corner pixel: C_x V_w = -8.192e33, then the largest terms.
    Scene big;
    big.Vw = big.Vh = big.d = 1e30;
    const Vec3<double> D = CanvasToViewport<double>(-8192, -8192, 16384, 16384, big);
    CHECK(D.x == -5e29);
    const Sphere far{{1e30, 1e30, -1e30}, 1e30, {0, 0, 0}};
    const RaySphereQuadratic<double> q = QuadraticCoefficients<double>({0, 0, 0}, D, far);
    CHECK(std::isfinite(q.b * q.b - 4 * q.a * q.c));
    CHECK(q.b * q.b < 1e122);
    CHECK(4 * q.a * q.c < 1e122);
    CHECK(std::isfinite(StableDiscriminant(q, D, far)));
    // Every number at 1e-30, pixel x = -1 of 16384: the smallest b is 2^-13 1e-60.
    Scene small;
    small.Vw = small.Vh = small.d = 1e-30;
    const Vec3<double> d = CanvasToViewport<double>(-1, 0, 16384, 16384, small);
    const Sphere tiny{{1e-30, 0, 0}, 1e-30, {0, 0, 0}};
    const RaySphereQuadratic<double> p = QuadraticCoefficients<double>({0, 0, 0}, d, tiny);
    CHECK(std::isnormal(p.b * p.b));
    CHECK(p.b * p.b > 1e-129);
    CHECK(p.c == 0); // the camera on the surface: 1e-60 - 1e-60
    CHECK(std::isnormal(StableDiscriminant(p, d, tiny)));
}

TEST_CASE("CheckRange: refuses a value outside the precision and names one that holds it") {
    Scene scene = Figure2_10Scene();
    for (const Variant& v : AllVariants())
        CHECK_FALSE(CheckRange(v, scene).has_value());

    scene.spheres.push_back({{0, 0, 5}, 1e-25, {0, 0, 0}});
    CHECK(CheckRange({Precision::float_, Quadratic::stable}, scene).value_or("") ==
          "sphere 3 radius 1e-25 is outside the range of --precision float, magnitudes "
          "[1e-07, 1e+09]; --precision double holds this scene");
    CHECK_FALSE(CheckRange({Precision::double_, Quadratic::book}, scene).has_value());

    Scene far = Figure2_10Scene();
    far.spheres[1].center.z = 3e10;
    CHECK(CheckRange({Precision::float_, Quadratic::book}, far).value_or("") ==
          "sphere 1 center z 3e+10 is outside the range of --precision float, magnitudes "
          "[1e-07, 1e+09]; --precision double holds this scene");

    Scene tele = Figure2_10Scene();
    tele.Vw = 1e-8;
    CHECK(CheckRange({Precision::float_, Quadratic::book}, tele)
              .value_or("")
              .starts_with("viewport_size Vw 1e-08 is outside the range of --precision float"));

    // The parser's whole range, and zero coordinates, are double's.
    Scene edges = With({{{0, 1e-30, -1e30}, 1e30, {0, 0, 0}}, {{0, 0, 1}, 1e-30, {0, 0, 0}}});
    edges.d = 1e-30;
    for (Precision p : {Precision::double_, Precision::long_double, Precision::exact})
        CHECK_FALSE(CheckRange({p, Quadratic::book}, edges).has_value());
    CHECK(CheckRange({Precision::float_, Quadratic::book}, edges).value_or("") ==
          "projection_plane_d 1e-30 is outside the range of --precision float, magnitudes "
          "[1e-07, 1e+09]; --precision double holds this scene");

    // Outside double's range (a scene built in code): long double holds it.
    Scene huge = With({{{0, 0, 1e75}, 1, {0, 0, 0}}});
    CHECK(CheckRange({Precision::double_, Quadratic::stable}, huge).value_or("") ==
          "sphere 0 center z 1e+75 is outside the range of --precision double, magnitudes "
          "[1e-70, 1e+70]; --precision long-double holds this scene");
    CHECK_FALSE(CheckRange({Precision::exact, Quadratic::book}, huge).has_value());

    Scene nan = With({{{0, 0, 1}, std::nan(""), {0, 0, 0}}});
    CHECK(CheckRange({Precision::exact, Quadratic::book}, nan).value_or("") ==
          "sphere 0 radius nan is not a finite number");
    Scene flat = Figure2_10Scene();
    flat.d = 0;
    CHECK(CheckRange({Precision::double_, Quadratic::book}, flat).value_or("") ==
          "projection_plane_d 0 must be > 0");
}

TEST_CASE("RenderVariant: every variant renders Figure 2-11 but for exact tangents") {
    const Canvas golden = ReadPNG(CGFS_SOURCE_DIR "/tests/data/golden/fig2_11_600x600.png");
    const Scene scene = Figure2_10Scene();
    for (const Variant& variant : AllVariants()) {
        CAPTURE(Name(variant));
        Canvas canvas(600, 600);
        RenderVariant(variant, scene, canvas);
        int differing = 0;
        for (int Sy = 0; Sy < 600; Sy++)
            for (int Sx = 0; Sx < 600; Sx++) {
                if (canvas.At(Sx, Sy) == golden.At(Sx, Sy))
                    continue;
                differing++;
                // Only a ray exactly tangent to a sphere (disc = 0 for the exact
                // D = (C_x/600, C_y/600, 1)) may go either way: the rounding of D decides.
                const int x = Sx - 300, y = 299 - Sy;
                bool tangent = false;
                for (const Sphere& s : scene.spheres) {
                    mpq_class D[3] = {mpq_class(x, 600), mpq_class(y, 600), 1};
                    D[0].canonicalize();
                    D[1].canonicalize();
                    const mpq_class CO[3] = {-s.center.x, -s.center.y, -s.center.z};
                    const mpq_class a = D[0] * D[0] + D[1] * D[1] + D[2] * D[2];
                    const mpq_class b = 2 * (CO[0] * D[0] + CO[1] * D[1] + CO[2] * D[2]);
                    const mpq_class c = CO[0] * CO[0] + CO[1] * CO[1] + CO[2] * CO[2] -
                                        mpq_class(s.radius) * s.radius;
                    tangent = tangent || b * b - 4 * a * c == 0;
                }
                CAPTURE(x);
                CAPTURE(y);
                CHECK(tangent);
            }
        // x87's long double (a 64-bit significand) rounds D = (+-1/3, -1/4, 1) just outside the
        // red sphere; a quad's (113 bits, arm64 Linux) is the exact image, a 53-bit one double's.
        const long long_double_stable = std::numeric_limits<long double>::digits == 64 ? 4 : 0;
        CHECK(differing == (variant == Variant{Precision::long_double, Quadratic::stable}
                                ? long_double_stable
                                : 0));
    }
}

TEST_CASE("RenderVariant: the quadratic chosen is the one that runs") {
    // A unit sphere 1e4 away in float: b^2 - 4ac loses every digit, the stable form none.
    Scene scene = With({{{0, 0, 1e4}, 1, {255, 0, 0}}});
    scene.Vw = scene.Vh = 4e-4;
    Canvas reference(64, 64), book(64, 64), stable(64, 64);
    RenderVariant({Precision::long_double, Quadratic::stable}, scene, reference);
    RenderVariant({Precision::float_, Quadratic::book}, scene, book);
    RenderVariant({Precision::float_, Quadratic::stable}, scene, stable);
    Canvas direct(64, 64);
    Render<float>(scene, direct);
    CHECK(DifferingPixels(book, direct) == 0);
    CHECK(DifferingPixels(book, reference) > 100);
    CHECK(DifferingPixels(stable, reference) <= 4);
}

TEST_CASE("--precision float: a scene outside its range exits 2, names the value, writes nothing") {
    namespace fs = std::filesystem;
    const fs::path dir =
        fs::temp_directory_path() / ("cgfs-precision-test-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string scene = (dir / "tiny.scene").string(), out = (dir / "out.png").string();
    std::ofstream(scene) << "viewport_size = 1 x 1\nprojection_plane_d = 1\n"
                            "sphere { center = (0, 0, 3) radius = 1e-25 color = (255, 0, 0) }\n";
    auto run = [&](std::vector<std::string> args, std::string& err) {
        std::ostringstream o, e;
        const int status = RunCommandLine(args, o, e, [](const auto&...) { return 0; });
        err = e.str();
        return status;
    };
    std::string err;
    CHECK(run({scene, "--precision", "float", "-o", out}, err) == 2);
    CHECK(err == scene + ":3:38: error: sphere 0 radius 1e-25 is outside the range of --precision "
                         "float, magnitudes [1e-07, 1e+09]; --precision double holds this scene\n");
    CHECK(run({scene, "--precision", "float", "--probe", "0,0"}, err) == 2);
    CHECK_FALSE(fs::exists(out));
    CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
    // The precision the message names renders it.
    CHECK(run({scene, "--precision", "double", "--quadratic", "stable", "-o", out}, err) == 0);
    CHECK(fs::exists(out));
    fs::remove_all(dir);
}

TEST_CASE("variants: long double has rows of its own only where it is not double") {
    const auto names = [](int digits) {
        std::string joined;
        for (const Variant& v : VariantsFor(digits))
            joined += Name(v) + " ";
        return joined;
    };
    CHECK(names(53) == "double/book double/stable float/book float/stable exact ");
    for (int digits : {64, 113})
        CHECK(names(digits) == "double/book double/stable float/book float/stable "
                               "long-double/book long-double/stable exact ");
    CHECK(AllVariants() == VariantsFor(std::numeric_limits<long double>::digits));
    // And the pages name what it is here.
    const std::string kind = LongDoubleKind();
    CHECK(kind.find(std::to_string(std::numeric_limits<long double>::digits) + "-bit") !=
          std::string::npos);
}
