// What the exact image costs where it once ran away: the probe of a root whose formula
// cancels (RoundToLongDouble's bounded search), in every variant at the ends of its range,
// and the staged decision on scenes that defeat the double filter (tests/data/make_scenes.cpp
// writes them at build time).

#include "chapter02_basic/arithmetic/intersect_ray_sphere_stable.h"
#include "chapter02_basic/exact/exact_scene.h"
#include "chapter02_basic/exact/rational.h"
#include "chapter02_basic/exact/render_exact.h"
#include "chapter02_basic/exact/staged_trace.h"
#include "chapter02_basic/intersect_ray_sphere.h"
#include "chapter02_basic/program/app.h"
#include "chapter02_basic/program/scene_file.h"
#include "chapter02_basic/variants/probe.h"
#include "chapter02_basic/variants/variant.h"
#include "tests/fresh_folder.h"

#include "tests/exact_value.h"

#include <doctest/doctest.h>

#include <gmpxx.h>
#include <utility>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace cgfs;

namespace {

const Color kRed{255, 0, 0};

Scene With(std::vector<Sphere> spheres, double Vw, double Vh, double d) {
    Scene s;
    s.Vw = Vw;
    s.Vh = Vh;
    s.d = d;
    s.spheres = std::move(spheres);
    return s;
}

// The scene that hung the probe at M = 1e30, m = 1e-30: t2 = 4 / (beta + sqrt(disc)) is
// about 2, and beta - sqrt(disc) cancels some 120 digits.
Scene Cancelling(double M, double m) {
    return With({{{2, 0, M}, M, kRed}}, m, m, m);
}

// The same in the file notation, for the program itself.
std::string SceneText(double M, double m) {
    std::ostringstream s;
    s.precision(17);
    s << "viewport_size = " << m << " x " << m << "\nprojection_plane_d = " << m
      << "\nsphere {\n    center = (2, 0, " << M << ")\n    radius = " << M
      << "\n    color = (255, 0, 0)\n}\n";
    return s.str();
}

// A long double as a rational, exactly, at any width.
mpq_class Rational(long double v) {
    return ExactValue(v);
}

// E11's a, b, c for pixel (x, y) and one sphere, straight from the book, in rationals.
struct ExactCoefficients {
    mpq_class a, b, c;
    mpq_class At(const mpq_class& t) const { return a * t * t + b * t + c; }
};
ExactCoefficients QuadraticOf(const ExactNumbers& n, int Cw, int Ch, int x, int y, std::size_t i) {
    const mpq_class D[3] = {mpq_class(x) * n.Vw / Cw, mpq_class(y) * n.Vh / Ch, n.d};
    const auto& [Cx, Cy, Cz, r] = n.spheres[i];
    const mpq_class CO[3] = {-Cx, -Cy, -Cz};
    return {D[0] * D[0] + D[1] * D[1] + D[2] * D[2],
            2 * (CO[0] * D[0] + CO[1] * D[1] + CO[2] * D[2]),
            CO[0] * CO[0] + CO[1] * CO[1] + CO[2] * CO[2] - r * r};
}
ExactCoefficients QuadraticOf(const Scene& scene, int Cw, int Ch, int x, int y, const Sphere& s) {
    return QuadraticOf(NumbersOf(With({s}, scene.Vw, scene.Vh, scene.d)), Cw, Ch, x, y, 0);
}

// A scene file's numbers as written: what --precision exact renders from the file.
ExactNumbers WrittenNumbers(const std::string& file) {
    ScenePlaces places;
    const Scene scene = LoadSceneFile(file, &places);
    const SceneDecimals decimals = DecimalsOf(places);
    return NumbersOf(WrittenScene(scene, decimals));
}

// Whether t is the smaller (s = -1) or larger (s = +1) root of q, of two distinct roots,
// rounded to the nearest long double: the quadratic changes sign the root's way between
// the midpoints to t's neighbours, and a root on a midpoint (a tie) left t even.
bool IsRoundedRoot(const ExactCoefficients& q, int s, long double t) {
    const long double inf = std::numeric_limits<long double>::infinity();
    const mpq_class below = (Rational(t) + Rational(std::nextafter(t, -inf))) / 2;
    const mpq_class above = (Rational(t) + Rational(std::nextafter(t, inf))) / 2;
    const int at_below = sgn(q.At(below)), at_above = sgn(q.At(above));
    const bool brackets = s < 0
                              ? at_below >= 0 && at_above <= 0 && !(at_below == 0 && at_above == 0)
                              : at_below <= 0 && at_above >= 0 && !(at_below == 0 && at_above == 0);
    return brackets && ((at_below != 0 && at_above != 0) || SignificandEven(t));
}

// The root by the book's formula E13 in 20000-bit floats, where cancellation costs nothing.
mpf_class BookRoot(const ExactCoefficients& q, int s) {
    const mp_bitcnt_t bits = 20000;
    const mpf_class a(q.a, bits), b(q.b, bits), c(q.c, bits);
    const mpf_class disc(b * b - 4 * a * c, bits);
    return mpf_class((-b + s * sqrt(disc)) / (2 * a), bits);
}

// Which root of q is the nearest with t >= 1 (-1: t2, +1: t1, 0: none), from 20000-bit roots.
int NearestRoot(const ExactCoefficients& q) {
    if (sgn(q.b * q.b - 4 * q.a * q.c) < 0)
        return 0;
    return BookRoot(q, -1) >= 1 ? -1 : BookRoot(q, +1) >= 1 ? +1 : 0;
}

// Both independent witnesses: the rational bracket, and the 20000-bit root within an ulp.
void CheckRoot(const ExactCoefficients& q, int s, long double t) {
    CHECK(IsRoundedRoot(q, s, t));
    const mpf_class exact = BookRoot(q, s);
    const mpf_class got(Rational(t), 20000);
    const mpf_class ulp(
        Rational(std::nextafter(t, std::numeric_limits<long double>::infinity()) - t), 20000);
    CHECK(abs(exact - got) <= ulp);
}

// A window that must not open: --probe prints and exits (any ShowWindowFn signature).
const auto NoWindow = [](const auto&...) -> int {
    FAIL("--probe opened the window");
    return 99;
};

struct Run {
    int status;
    std::string out, err;
};

Run Probe(const std::string& file, const Variant& variant) {
    std::vector<std::string> args = {
        file, "--probe", "0,0", "--size", "8x8", "--precision", Name(variant.precision)};
    if (variant.precision != Precision::exact)
        args.insert(args.end(), {"--quadratic", Name(variant.quadratic)});
    std::ostringstream out, err;
    const int status = RunCommandLine(args, out, err, NoWindow);
    return {status, out.str(), err.str()};
}

// The value of the probe's line that starts with `name` (then spaces), or "".
std::string Value(const std::string& text, const std::string& name) {
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        if (line.rfind(name + " ", 0) == 0)
            return line.substr(line.find_first_not_of(' ', name.size()));
    return "";
}

// Listing 2-4 over Listing 2-5 (or the stable roots) in T, for the probe's own pixel.
template <typename T> long double NearestT(const Scene& scene, Quadratic quadratic) {
    const Vec3<T> D = CanvasToViewport<T>(0, 0, 8, 8, scene);
    T closest = std::numeric_limits<T>::infinity();
    for (const Sphere& sphere : scene.spheres) {
        const auto [t1, t2] = quadratic == Quadratic::stable
                                  ? IntersectRaySphereStable<T>(Vec3<T>(0, 0, 0), D, sphere)
                                  : IntersectRaySphere<T>(Vec3<T>(0, 0, 0), D, sphere);
        for (const T t : {t1, t2})
            if (T(1) <= t && t < closest)
                closest = t;
    }
    return static_cast<long double>(closest);
}

long double NearestFor(const Variant& variant, const Scene& scene) {
    switch (variant.precision) {
    case Precision::float_:
        return NearestT<float>(scene, variant.quadratic);
    case Precision::long_double:
        return NearestT<long double>(scene, variant.quadratic);
    default:
        return NearestT<double>(scene, variant.quadratic);
    }
}

const std::string kScenes = CGFS_TEST_SCENES_DIR "/";
const std::vector<std::string> kAdversarial = {
    "concentric_ulp_10000", "concentric_ulp_3000_down", "concentric_ulp_1000_inside",
    "full_mantissa_10000",  "full_mantissa_4000_down",  "full_mantissa_1500_inside",
    "near_plane_10000",     "near_plane_5000_last",     "near_plane_2000_inside"};

} // namespace

TEST_CASE("exact cost: the probe of a root whose formula cancels ends, rounded right") {
    // Once 4.5e19 unit steps at 1e30 (and 0.8 s at 1e22): now a handful of comparisons.
    const std::filesystem::path dir = FreshFolder("exact_cost_probe");
    for (const int k : {30, 25, 22}) {
        CAPTURE(k);
        const double M = std::stod("1e" + std::to_string(k)),
                     m = std::stod("1e-" + std::to_string(k));
        const std::string file = (dir / ("cancel_" + std::to_string(k) + ".scene")).string();
        std::ofstream(file) << SceneText(M, m);
        REQUIRE(LoadSceneFile(file).spheres.size() == 1);
        const Run run = Probe(file, Variant{Precision::exact, Quadratic::book});
        REQUIRE(run.status == 0);
        const long double t = std::strtold(Value(run.out, "closest_t, rounded").c_str(), nullptr);
        CHECK(t > 1.9L);
        CHECK(t < 2.1L);
        // The file's decimals, 10^30 exactly, not the double 1e30 (10^30 + 19884624838656).
        const ExactNumbers written = WrittenNumbers(file);
        const ExactCoefficients q = QuadraticOf(written, 8, 8, 0, 0, 0);
        CheckRoot(q, -1, t);
        // The same root straight from the rationals: five comparisons settle all 64 bits.
        ExactRoot root;
        REQUIRE(ExactScene(written, 8, 8).Trace(0, 0, &root) == 0);
        int comparisons = 0;
        CHECK(RoundToLongDouble(root, &comparisons) == t);
        CHECK(comparisons <= 8);
        // The far root t1, about 2e60, through the form without cancellation.
        const long double t1 = RoundToLongDouble(ExactRoot{root.a, root.beta, root.disc, +1});
        CheckRoot(q, +1, t1);
    }
}

TEST_CASE("exact cost: every variant's probe at the parser's extremes") {
    // Each variant either refuses the scene (its range) or prints its own arithmetic's t.
    const std::filesystem::path dir = FreshFolder("exact_cost_variants");
    const std::vector<std::pair<double, double>> forms = {
        {1e30, 1e-30}, {1e25, 1e-25}, {1e22, 1e-22}, {1e9, 1e-7}, {1e30, 1e30}, {1e-30, 1e-30}};
    int n = 0;
    for (const auto& item : forms) {
        const auto& M = std::get<0>(item);
        const auto& m = std::get<1>(item);
        const std::string file = (dir / ("form_" + std::to_string(n++) + ".scene")).string();
        std::ofstream(file) << SceneText(M, m);
        const Scene scene = LoadSceneFile(file);
        for (const Variant& variant : AllVariants()) {
            CAPTURE(M);
            CAPTURE(m);
            CAPTURE(Name(variant));
            const Run run = Probe(file, variant);
            if (CheckRange(variant, scene)) {
                CHECK(run.status == 2);
                continue;
            }
            REQUIRE(run.status == 0);
            if (variant.precision == Precision::exact) {
                const std::string value = Value(run.out, "closest_t, rounded");
                const ExactCoefficients q = QuadraticOf(WrittenNumbers(file), 8, 8, 0, 0, 0);
                if (value == "inf") { // a miss: no root t >= 1 in 20000-bit floats either
                    CHECK(NearestRoot(q) == 0);
                    continue;
                }
                REQUIRE(NearestRoot(q) != 0);
                CheckRoot(q, NearestRoot(q), std::strtold(value.c_str(), nullptr));
            } else {
                // Printed with the digits that round-trip in the variant's type: read back in it.
                const std::string value = Value(run.out, "closest_t");
                const long double got = variant.precision == Precision::float_
                                            ? std::strtof(value.c_str(), nullptr)
                                        : variant.precision == Precision::double_
                                            ? std::strtod(value.c_str(), nullptr)
                                            : std::strtold(value.c_str(), nullptr);
                CHECK(got == NearestFor(variant, scene));
            }
        }
    }
}

TEST_CASE("exact cost: every variant's probe at the ends of its stated range") {
    // Beyond the parser, in-process: the cancelling scene and a scaled unit sphere, with
    // every number at the precision's StatedRange ends (every finite double for exact).
    for (const Variant& variant : AllVariants()) {
        const MagnitudeRange range = StatedRange(variant.precision);
        CAPTURE(Name(variant));
        const std::vector<Scene> scenes = {
            Cancelling(range.max, range.min),
            With({{{0, 0, 3 * range.min}, range.min, kRed}}, range.min, range.min, range.min),
            With({{{0, 0, range.max / 2}, range.max / 4, kRed}}, range.max, range.max,
                 range.max / 8)};
        for (const Scene& scene : scenes) {
            REQUIRE_FALSE(CheckRange(variant, scene));
            const ProbeResult probe = cgfs::Probe(scene, 8, 8, 0, 0, variant);
            if (variant.precision != Precision::exact) {
                CHECK(probe.t == NearestFor(variant, scene));
                continue;
            }
            REQUIRE(probe.sphere == 0);
            const ExactCoefficients q = QuadraticOf(scene, 8, 8, 0, 0, scene.spheres[0]);
            REQUIRE(NearestRoot(q) != 0);
            CheckRoot(q, NearestRoot(q), probe.t);
        }
        if (variant.precision == Precision::exact) // t is scale-free: the unit sphere's 2
            CHECK(cgfs::Probe(scenes[1], 8, 8, 0, 0, variant).t == 2);
    }
}

TEST_CASE("exact cost: RoundToLongDouble's comparisons stay bounded") {
    // Random roots of every size, with and without cancellation: each is the rounded root,
    // and the search never takes more than its bound (about 2 log2 of the range, twice).
    std::mt19937_64 rng(20261214);
    int most = 0;
    for (int trial = 0; trial < 300; ++trial) {
        CAPTURE(trial);
        const int scale = static_cast<int>(rng() % 1201) - 600;
        auto random_rational = [&](int bits) {
            mpz_class n(std::to_string(rng() >> 1)), d(std::to_string((rng() >> 1) | 1));
            mpq_class q(n, d);
            if (bits >= 0)
                mpq_mul_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(bits));
            else
                mpq_div_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(-bits));
            q.canonicalize();
            return q;
        };
        // Roots t1 > t2 > 0 of a t^2 - 2 beta t + c: c = a t1 t2 > 0, beta = a (t1 + t2) / 2,
        // their ratio 1 + 2^-k (close) or 2^k (t2 cancels in beta - sqrt(disc)).
        const mpq_class a = random_rational(static_cast<int>(rng() % 400) - 200);
        const mpq_class t_small = random_rational(scale);
        const int k = 1 + static_cast<int>(rng() % 60);
        const mpq_class t_large = trial % 2
                                      ? mpq_class(t_small * (1 + mpq_class(1, mpz_class(1) << k)))
                                      : mpq_class(t_small * Rational(std::ldexp(1.0L, 3 * k)));
        const mpq_class beta = a * (t_small + t_large) / 2, c = a * t_small * t_large;
        const mpq_class disc = beta * beta - a * c;
        const ExactCoefficients q{a, -2 * beta, c};
        for (const int s : {-1, +1}) {
            int comparisons = 0;
            const long double t = RoundToLongDouble(ExactRoot{a, beta, disc, s}, &comparisons);
            CHECK(IsRoundedRoot(q, s, t));
            most = std::max(most, comparisons);
        }
    }
    CHECK(most <= 200);
}

TEST_CASE("exact cost: the scenes that defeat the double filter send little to GMP") {
    // Before the staged decision, each pixel the filter could not decide went to GMP with
    // every sphere: 10000 spheres one ulp apart made that every pixel they cover.
    for (const std::string& name : kAdversarial) {
        CAPTURE(name);
        const Scene scene = LoadSceneFile(kScenes + name + ".scene");
        constexpr int kW = 24, kH = 24;
        ExactStagedTracer tracer(scene, kW, kH);
        int hit = 0;
        ForEachCanvasPixel(kW, kH, [&](int x, int y) { hit += tracer.Trace(x, y) >= 0; });
        const ExactTracerStats& stats = tracer.Stats();
        CHECK(stats.pixels == kW * kH);
        CHECK(hit > kW * kH / 8);
        // The filter's one pass fails on most pixels the spheres cover ...
        CHECK(stats.pixels - stats.by_filter >= static_cast<std::uint64_t>(hit) / 2);
        // ... yet at most one pixel in a hundred, with a handful of spheres, reaches GMP,
        CHECK(stats.by_rationals * 100 <= stats.pixels);
        CHECK(stats.spheres_in_rationals <= 4 * stats.by_rationals);
        // and double-double sees a small part of the spheres of each undecided pixel.
        const std::uint64_t undecided = stats.pixels - stats.by_filter;
        CHECK(stats.spheres_in_double_double <= undecided * scene.spheres.size() / 10);
        ExactImageStats exact_stats;
        Canvas canvas(kW, kH);
        RenderExact(scene, canvas, &exact_stats);
        CHECK(exact_stats.pixels_settled_exactly == stats.by_rationals);
        CHECK(exact_stats.pixels_settled_exactly * 100 <= exact_stats.pixels);
    }
}

TEST_CASE("exact cost: the exact probe of a 10000-sphere scene is linear in the spheres") {
    // Each sphere's own decision once built a scene of every sphere, 10^8 rational copies
    // in all (some 40 s); the probe's choice must still be the exact image's.
    const std::string path = CGFS_TEST_SCENES_DIR "/concentric_ulp_10000.scene";
    ScenePlaces places;
    const Scene scene = LoadSceneFile(path, &places);
    const SceneDecimals decimals = DecimalsOf(places);
    REQUIRE(scene.spheres.size() == 10000);
    std::ostringstream text;
    PrintProbe(text, WrittenScene(scene, decimals), 9, 9, 0, 0, Variant{Precision::exact});
    Canvas image(9, 9);
    RenderExact(WrittenScene(scene, decimals), image, nullptr, {});
    const Color chosen = image.At(ScreenX(9, 0), ScreenY(9, 0));
    // Appended, not "(" + string: GCC 12 warns falsely (-Wrestrict) on the latter.
    std::string want = "(";
    want.append(std::to_string(chosen.r)).append(", ").append(std::to_string(chosen.g));
    want.append(", ").append(std::to_string(chosen.b)).append(")");
    CHECK(text.str().find("\ncolor                               " + want + "\n") !=
          std::string::npos);
}
