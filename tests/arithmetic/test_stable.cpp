// --quadratic stable against the exact roots (GMP), the book formula's losses where
// docs/precision.md predicts them, tangent rays, and a seeded property test over each
// precision's stated range.

#include "chapter02_basic/arithmetic/intersect_ray_sphere_stable.h"
#include "chapter02_basic/canvas_to_viewport.h"
#include "chapter02_basic/intersect_ray_sphere.h"
#include "chapter02_basic/variants/variant.h"

#include "tests/exact_value.h"

#include <doctest/doctest.h>
#include <gmpxx.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

using namespace cgfs;

namespace {

constexpr unsigned kBits = 1024; // mpf precision of the "exact" roots: far beyond any T

template <typename T> constexpr double kU = std::numeric_limits<T>::epsilon() / 2; // unit roundoff

// The exact value of a float, double or long double.
template <typename T> mpq_class Exact(T v) {
    return ExactValue(v);
}

mpq_class Abs(const mpq_class& q) {
    return abs(q);
}

// E9..E13 in rationals for the numbers T's code is given: O, D and T(center), T(radius).
struct ExactQuadratic {
    mpq_class CO[3], D[3], r, a, b, c, disc;
    mpq_class b_scale; // 2 sum |CO_i D_i|
    mpq_class c_scale; // sum CO_i^2 + r^2
    mpq_class l2;      // |l|^2, l from the center to the ray's closest point
};

template <typename T> ExactQuadratic ExactOf(Vec3<T> O, Vec3<T> D, const Sphere& sphere) {
    ExactQuadratic e;
    const Vec3<T> C(sphere.center);
    for (int i = 0; i < 3; i++) {
        e.CO[i] = Exact(O[i]) - Exact(C[i]);
        e.D[i] = Exact(D[i]);
    }
    e.r = Exact(T(sphere.radius));
    mpq_class co_d = 0, co_co = 0;
    e.a = 0;
    e.b_scale = 0;
    for (int i = 0; i < 3; i++) {
        e.a += e.D[i] * e.D[i];
        co_d += e.CO[i] * e.D[i];
        co_co += e.CO[i] * e.CO[i];
        e.b_scale += 2 * Abs(e.CO[i] * e.D[i]);
    }
    e.b = 2 * co_d;
    e.c = co_co - e.r * e.r;
    e.disc = e.b * e.b - 4 * e.a * e.c;
    e.c_scale = co_co + e.r * e.r;
    e.l2 = co_co - co_d * co_d / e.a;
    return e;
}

mpf_class F(const mpq_class& q) {
    return mpf_class(q, kBits);
}

// docs/precision.md: |computed - exact| for b*b - 4*a*c.
template <typename T> mpf_class BookDiscriminantBound(const ExactQuadratic& e) {
    return 16 * kU<T> * F(e.b_scale * e.b_scale + 4 * e.a * e.c_scale);
}

// docs/precision.md: |computed - exact| for StableDiscriminant.
template <typename T> mpf_class StableDiscriminantBound(const ExactQuadratic& e) {
    const mpf_class l = sqrt(F(e.l2));
    mpf_class co = 0;
    for (const mpq_class& x : e.CO)
        co += F(x * x);
    // The last term is |delta l|^2: it matters once r < u |CO|.
    return 4 * F(e.a) *
           (16 * kU<T> * (F(e.r * e.r) + F(e.l2) + l * sqrt(co)) + 100 * kU<T> * kU<T> * co);
}

struct ExactRoots {
    bool hit;
    mpf_class t1, t2, s; // s = sqrt(disc)
};

ExactRoots RootsOf(const ExactQuadratic& e) {
    if (e.disc < 0)
        return {false, 0, 0, 0};
    const mpf_class s = sqrt(F(e.disc)), a = F(e.a), b = F(e.b), c = F(e.c);
    mpf_class q = -(b + s) / 2;
    if (sgn(e.b) < 0)
        q = (s - b) / 2;
    if (q == 0)
        return {true, 0, 0, s};
    const mpf_class x = q / a, y = c / q;
    return x > y ? ExactRoots{true, x, y, s} : ExactRoots{true, y, x, s};
}

// The problem's condition (docs/precision.md): how far root t moves, absolutely, when
// every coordinate of CO, D and r moves by a relative 1; P = CO + tD is the hit point.
mpf_class Condition(const ExactQuadratic& e, const mpf_class& t, const mpf_class& s) {
    mpf_class sum = F(e.r * e.r);
    for (int i = 0; i < 3; i++) {
        const mpf_class P = abs(F(e.CO[i]) + t * F(e.D[i]));
        sum += P * abs(F(e.CO[i])) + abs(t) * P * abs(F(e.D[i]));
    }
    return 2 * sum / s;
}

template <typename T> mpf_class Error(T computed, const mpf_class& exact) {
    return abs(F(Exact(computed)) - exact);
}

double ToDouble(const mpf_class& x) {
    return x.get_d();
}

// Deterministic random numbers.
struct Random {
    std::mt19937_64 engine;
    explicit Random(std::uint64_t seed) : engine(seed) {}
    double Unit() { return double(engine() >> 11) * 0x1p-53; }
    double Uniform(double lo, double hi) { return lo + (hi - lo) * Unit(); }
    double Magnitude(double lo, double hi) { return std::pow(10.0, Uniform(lo, hi)); }
    double Sign() { return engine() & 1 ? -1 : 1; }
    int Int(int lo, int hi) { return lo + int(engine() % std::uint64_t(hi - lo + 1)); }
    Vec3<double> Direction() {
        for (;;) {
            const Vec3<double> v(Uniform(-1, 1), Uniform(-1, 1), Uniform(-1, 1));
            if (dot(v, v) > 0.01 && dot(v, v) <= 1)
                return glm::normalize(v);
        }
    }
};

// A pixel's ray as Listing 2-2 makes it: O = 0, D = CanvasToViewport on a random canvas.
template <typename T> Vec3<T> RandomRay(Random& random, double lo, double hi) {
    Scene scene;
    scene.Vw = random.Magnitude(lo, hi);
    scene.Vh = random.Magnitude(lo, hi);
    scene.d = random.Magnitude(lo, hi);
    const int Cw = random.Int(1, 16384), Ch = random.Int(1, 16384);
    return CanvasToViewport<T>(random.Int(-Cw / 2, (Cw - 1) / 2), random.Int(-Ch / 2, (Ch - 1) / 2),
                               Cw, Ch, scene);
}

// A sphere whose center lies t0 along D, off the ray by rho * r.
Sphere SphereAlong(Vec3<double> D, double t0, double r, double rho, Vec3<double> n) {
    const Vec3<double> side = glm::normalize(n - dot(n, D) / dot(D, D) * D);
    return {t0 * D + rho * r * side, r, {0, 0, 0}};
}

struct Worst {
    double ratio = 0;
    void Add(const mpf_class& error, const mpf_class& bound) {
        if (bound > 0)
            ratio = std::max(ratio, ToDouble(error / bound));
    }
};

// Both formulas' roots against the exact ones; returns the largest error / (u * condition).
template <typename T>
void CompareRoots(Vec3<T> O, Vec3<T> Dir, const Sphere& sphere, Worst& stable, Worst& book,
                  int& compared) {
    const ExactQuadratic e = ExactOf(O, Dir, sphere);
    const ExactRoots exact = RootsOf(e);
    const auto [s1, s2] = IntersectRaySphereStable(O, Dir, sphere);
    const auto [b1, b2] = IntersectRaySphere(O, Dir, sphere);
    if (!exact.hit || exact.s == 0 || std::isinf(s1) || std::isinf(b1))
        return; // a decision, not a root: the property test's business
    compared++;
    const mpf_class k1 = kU<T> * Condition(e, exact.t1, exact.s);
    const mpf_class k2 = kU<T> * Condition(e, exact.t2, exact.s);
    stable.Add(Error(s1, exact.t1), k1);
    stable.Add(Error(s2, exact.t2), k2);
    book.Add(Error(b1, exact.t1), k1);
    book.Add(Error(b2, exact.t2), k2);
}

} // namespace

TEST_CASE("StableRoots: the book's order, t1 the larger, and (0, 0) when q = 0") {
    // (t - 4)(t - 2) = t^2 - 6t + 8: b < 0.
    CHECK(StableRoots(1.0, -6.0, 8.0, 4.0) == std::pair{4.0, 2.0});
    // (t + 2)(t + 4) = t^2 + 6t + 8: b > 0, both roots behind the camera.
    CHECK(StableRoots(1.0, 6.0, 8.0, 4.0) == std::pair{-2.0, -4.0});
    // b = +0 and b = -0: roots +-2 of t^2 - 4, still t1 the larger.
    CHECK(StableRoots(1.0, 0.0, -4.0, 16.0) == std::pair{2.0, -2.0});
    CHECK(StableRoots(1.0, -0.0, -4.0, 16.0) == std::pair{2.0, -2.0});
    // q = 0: b = 0 and disc = 0, so c = 0 and t = 0 twice.
    CHECK(StableRoots(1.0, 0.0, 0.0, 0.0) == std::pair{0.0, 0.0});
    // As TraceRay's argument, on Listing 2-5's own example: t = 4 and 2 in that order.
    const Sphere ahead{{0, 0, 3}, 1, {255, 0, 0}};
    CHECK(IntersectRaySphereStable<double>({0, 0, 0}, {0, 0, 1}, ahead) ==
          IntersectRaySphere<double>({0, 0, 0}, {0, 0, 1}, ahead));
    CHECK(IntersectRaySphereStable<float>({0, 0, 0}, {0, 0, 1}, ahead) == std::pair{4.0f, 2.0f});
    // A miss is inf, inf as in the book.
    const double inf = std::numeric_limits<double>::infinity();
    CHECK(IntersectRaySphereStable<double>({0, 0, 0}, {0, 1, 0}, ahead) == std::pair{inf, inf});
    // The stable discriminant is b^2 - 4ac: 4a (r^2 - |l|^2) = 4 (1 - 0) here.
    const auto abc = QuadraticCoefficients<double>({0, 0, 0}, {0, 0, 1}, ahead);
    CHECK(StableDiscriminant(abc, Vec3<double>(0, 0, 1), ahead) == 4.0);
    CHECK(abc.b * abc.b - 4 * abc.a * abc.c == 4.0);
}

TEST_CASE("stable roots: within a few ulps times the condition number") {
    Random random(7);
    Worst stable, book;
    int compared = 0;
    for (int i = 0; i < 3000; i++) {
        const Vec3<double> D = RandomRay<double>(random, -2, 2);
        const double t0 = random.Magnitude(0.1, 8),
                     r = t0 * std::sqrt(dot(D, D)) * random.Magnitude(-9, -0.1);
        // Rays through the middle, near the rim, and grazing (b^2 ~ 4ac).
        const double rho = i % 3 == 0 ? random.Unit() : 1 - random.Magnitude(-12, -1);
        CompareRoots<double>({0, 0, 0}, D, SphereAlong(D, t0, r, rho, random.Direction()), stable,
                             book, compared);
        // The camera at height h above the surface (c ~ 0), looking anywhere.
        const double h = r * random.Magnitude(-12, 0);
        const Sphere under{(r + h) * random.Direction(), r, {0, 0, 0}};
        CompareRoots<double>({0, 0, 0}, D, under, stable, book, compared);
        // Arbitrary O: CO = O - C is rounded too.
        const Vec3<double> O = random.Magnitude(-3, 3) * random.Direction();
        CompareRoots<double>(O, D, SphereAlong(D, t0, r, rho, random.Direction()), stable, book,
                             compared);
    }
    MESSAGE("double: " << compared << " ray/sphere pairs; worst error / (u condition): stable "
                       << stable.ratio << ", book " << book.ratio);
    CHECK(compared > 5000);
    CHECK(stable.ratio <= 4);
    // The book formula falls far outside: b^2 - 4ac cancels for the far small spheres.
    CHECK(book.ratio > 1e6);

    Worst stable_f, book_f, stable_ld, book_ld;
    int compared_f = 0, compared_ld = 0;
    for (int i = 0; i < 2000; i++) {
        const Vec3<double> n = random.Direction();
        const double t0 = random.Magnitude(0.1, 4), rel = random.Magnitude(-5, -0.1);
        const double rho = i % 2 ? random.Unit() : 1 - random.Magnitude(-6, -1);
        const Vec3<float> Df = RandomRay<float>(random, -1, 1);
        CompareRoots<float>({0, 0, 0}, Df,
                            SphereAlong(Df, t0, t0 * std::sqrt(dot(Df, Df)) * rel, rho, n),
                            stable_f, book_f, compared_f);
        const Vec3<long double> Dl = RandomRay<long double>(random, -2, 2);
        const Vec3<double> Dd(Dl);
        CompareRoots<long double>({0, 0, 0}, Dl,
                                  SphereAlong(Dd, t0, t0 * std::sqrt(dot(Dd, Dd)) * rel, rho, n),
                                  stable_ld, book_ld, compared_ld);
    }
    MESSAGE("float: worst stable " << stable_f.ratio << ", book " << book_f.ratio
                                   << "; long double: stable " << stable_ld.ratio << ", book "
                                   << book_ld.ratio);
    CHECK(compared_f > 1000);
    CHECK(compared_ld > 1000);
    CHECK(stable_f.ratio <= 4);
    CHECK(stable_ld.ratio <= 4);
}

TEST_CASE("b^2 ~ 4ac: the book's discriminant loses digits as a small sphere recedes") {
    // A unit sphere at distance Z, the ray through its middle (|l| = r/2): b^2 and 4ac are
    // both ~4aZ^2, their difference 3a. docs/precision.md predicts a relative error of
    // order u Z^2 / r^2 for the book and u Z / r for the geometric form.
    const Vec3<double> O(0, 0, 0);
    for (int k = 1; k <= 7; k++) {
        const double Z = std::pow(10.0, k);
        const Vec3<double> D(0.1, 0.2, 1);
        const Sphere sphere = SphereAlong(D, Z / std::sqrt(dot(D, D)), 1, 0.5, {1, 0, 0});
        const ExactQuadratic e = ExactOf(O, D, sphere);
        const auto abc = QuadraticCoefficients(O, D, sphere);
        const mpf_class exact = F(e.disc);
        const mpf_class book_error = Error(abc.b * abc.b - 4 * abc.a * abc.c, exact);
        const mpf_class stable_error = Error(StableDiscriminant(abc, D, sphere), exact);
        CAPTURE(Z);
        CAPTURE(ToDouble(book_error / exact));
        CAPTURE(ToDouble(stable_error / exact));
        CHECK(book_error <= BookDiscriminantBound<double>(e));
        CHECK(stable_error <= StableDiscriminantBound<double>(e));
        // The bounds themselves: u Z^2 and u Z, relative, up to a constant.
        CHECK(ToDouble(BookDiscriminantBound<double>(e) / exact) <= 200 * kU<double> * Z * Z);
        CHECK(ToDouble(StableDiscriminantBound<double>(e) / exact) <= 200 * kU<double> * Z);
        if (k >= 4) // shown: at Z = 1e4 the book has lost more than 6 of its 16 digits
            CHECK(ToDouble(book_error / exact) > 1e-10);
        CHECK(ToDouble(stable_error / exact) < 1e-15 * Z);
    }
    // At Z = 1e8 in double the book's b^2 - 4ac is noise larger than itself.
    const Vec3<double> D(0.1, 0.2, 1);
    const Sphere far = SphereAlong(D, 1e8 / std::sqrt(dot(D, D)), 1, 0.5, {1, 0, 0});
    const ExactQuadratic e = ExactOf(O, D, far);
    const auto abc = QuadraticCoefficients(O, D, far);
    CHECK(ToDouble(Error(abc.b * abc.b - 4 * abc.a * abc.c, F(e.disc)) / F(e.disc)) > 0.01);
    CHECK(ToDouble(Error(StableDiscriminant(abc, D, far), F(e.disc)) / F(e.disc)) < 1e-7);
}

TEST_CASE("c ~ 0: near the surface the book's small root loses digits, the stable one not") {
    // c computed exactly (integers below 2^53): the loss is the formula's alone. r = 2^20,
    // the camera h = 1 .. 64 above the surface: c = 2rh + h^2, b^2 / 4ac ~ r / 2h.
    const Vec3<double> O(0, 0, 0), D(0.001, 0.002, 1);
    for (double h : {1.0, 3.0, 16.0, 64.0}) {
        const double r = 0x1p20;
        const Sphere sphere{{0, 0, r + h}, r, {0, 0, 0}};
        const ExactQuadratic e = ExactOf(O, D, sphere);
        const ExactRoots exact = RootsOf(e);
        const auto abc = QuadraticCoefficients(O, D, sphere);
        REQUIRE(F(e.c) == F(Exact(abc.c))); // c has no rounding error here
        const auto [s1, s2] = IntersectRaySphereStable(O, D, sphere);
        const auto [b1, b2] = IntersectRaySphere(O, D, sphere);
        const double stable_rel = ToDouble(Error(s2, exact.t2) / exact.t2);
        const double book_rel = ToDouble(Error(b2, exact.t2) / exact.t2);
        // The coefficients' condition of the small root: (a t^2 + |b| t + |c|) / (t s).
        const double kappa =
            ToDouble((F(e.a) * exact.t2 * exact.t2 + abs(F(e.b)) * exact.t2 + abs(F(e.c))) /
                     (exact.t2 * exact.s));
        const double cancellation = ToDouble(F(e.b * e.b) / abs(F(4 * e.a * e.c)));
        CAPTURE(h);
        CAPTURE(stable_rel);
        CAPTURE(book_rel);
        CAPTURE(kappa);
        CHECK(kappa < 3);
        CHECK(stable_rel <= 4 * kU<double> * kappa);
        CHECK(book_rel <= 16 * kU<double> * cancellation); // bounded where expected
        CHECK(ToDouble(Error(s1, exact.t1) / exact.t1) <= 4 * kU<double>);
    }
    // Shown: summed over heights h = 1 .. 64 the book's small root carries 1e4 ulps.
    double book_sum = 0;
    for (int h = 1; h <= 64; h++) {
        const Sphere sphere{{0, 0, 0x1p20 + h}, 0x1p20, {0, 0, 0}};
        const ExactRoots exact = RootsOf(ExactOf(O, D, sphere));
        book_sum += ToDouble(Error(IntersectRaySphere(O, D, sphere).second, exact.t2) / exact.t2);
    }
    CHECK(book_sum > 1e4 * kU<double>);

    // With c itself rounded (a camera at h above a sphere in general position), c's own
    // cancellation dominates: both formulas stay within a few ulps of the condition
    // ~2r/h (the problem's own), the book by a constant more.
    Random random(11);
    Worst stable, book;
    int compared = 0;
    for (int i = 0; i < 2000; i++) {
        const double r = random.Magnitude(-3, 3), h = r * random.Magnitude(-13, -1);
        const Sphere sphere{(r + h) * random.Direction(), r, {0, 0, 0}};
        CompareRoots<double>(O, Vec3<double>(-sphere.center) + r * random.Direction(), sphere,
                             stable, book, compared);
    }
    MESSAGE("near the surface: worst error / (u condition): stable " << stable.ratio << ", book "
                                                                     << book.ratio);
    CHECK(compared > 1000);
    CHECK(stable.ratio <= 4);
    CHECK(book.ratio <= 16);
}

TEST_CASE("tangent rays: an exact tangent is a hit with one double root") {
    // D along z, the sphere touching the ray's line at t = z / 2^j: every operation
    // exact, so both formulas find disc = 0 and t1 = t2.
    auto check = [](auto zero, double r, double z, int j) {
        using T = decltype(zero);
        const Vec3<T> O(0, 0, 0), D(0, 0, std::ldexp(T(1), j));
        const Sphere sphere{{r, 0, z}, r, {0, 0, 0}};
        const T t = T(z) / D.z;
        CHECK(IntersectRaySphere(O, D, sphere) == std::pair{t, t});
        CHECK(IntersectRaySphereStable(O, D, sphere) == std::pair{t, t});
        CHECK(StableDiscriminant(QuadraticCoefficients(O, D, sphere), D, sphere) == 0);
    };
    for (int j : {-20, -3, 0, 5, 20}) {
        check(0.0f, 1, 3, j);
        check(0.0, 0.5, 1e6, j);
        check(0.0L, 3, 7, j);
        check(0.0, 0x1p-60, 0x1p40, j);
    }
    // The red sphere of Figure 2-10 is tangent to the center pixel's ray (0, 0, 1) at t = 3.
    const Sphere red = Figure2_10Scene().spheres[0];
    CHECK(IntersectRaySphereStable<double>({0, 0, 0}, {0, 0, 1}, red) == std::pair{3.0, 3.0});

    // D = (3, 4, 12), |D| = 13, center (0, 0, 13k), r = 5k: tangent at t = 12k/13. The
    // book's integers stay exact, so disc = 0 and t1 = t2; the stable form's t_closest
    // rounds, so its disc lands a few ulps of 4a r^2 either side of 0: within its bound,
    // and its roots (when it hits) within sqrt(bound) / 2a of each other.
    for (double k : {1.0, 7.0, 1e3, 123457.0}) {
        const Vec3<double> O(0, 0, 0), D(3, 4, 12);
        const Sphere sphere{{0, 0, 13 * k}, 5 * k, {0, 0, 0}};
        const ExactQuadratic e = ExactOf(O, D, sphere);
        REQUIRE(e.disc == 0);
        const auto [b1, b2] = IntersectRaySphere(O, D, sphere);
        CHECK(b1 == b2);
        CHECK(b1 == doctest::Approx(12 * k / 13).epsilon(1e-15));
        const double disc = StableDiscriminant(QuadraticCoefficients(O, D, sphere), D, sphere);
        CHECK(Error(disc, 0) <= StableDiscriminantBound<double>(e));
        const auto [s1, s2] = IntersectRaySphereStable(O, D, sphere);
        if (disc >= 0)
            CHECK(s1 - s2 <= ToDouble(sqrt(StableDiscriminantBound<double>(e)) / (2 * F(e.a))));
    }
}

namespace {

// One seeded case of the property test: book and stable in T on a pixel's ray.
template <typename T> struct PropertyTally {
    int cases = 0, hits = 0, book_ties = 0, stable_ties = 0, failures = 0;
};

template <typename T> void PropertyCase(Random& random, PropertyTally<T>& tally) {
    const MagnitudeRange range = StatedRange(Precision(std::is_same_v<T, float>    ? 0
                                                       : std::is_same_v<T, double> ? 1
                                                                                   : 2));
    const double lo = std::log10(range.min), hi = std::log10(range.max);
    Scene scene;
    scene.Vw = random.Magnitude(lo, hi);
    scene.Vh = random.Magnitude(lo, hi);
    scene.d = random.Magnitude(lo, hi);
    const int Cw = random.Int(1, 16384), Ch = random.Int(1, 16384);
    const Vec3<T> D = CanvasToViewport<T>(random.Int(-Cw / 2, (Cw - 1) / 2),
                                          random.Int(-Ch / 2, (Ch - 1) / 2), Cw, Ch, scene);
    Sphere sphere;
    if (random.Int(0, 1)) { // anywhere, any size; a coordinate is 0 now and then
        for (int i = 0; i < 3; i++)
            sphere.center[i] = random.Int(0, 9) ? random.Sign() * random.Magnitude(lo, hi) : 0;
        sphere.radius = random.Magnitude(lo, hi);
    } else { // grazing the ray: the decisions that rounding can flip
        const Vec3<double> Dd(D);
        const double t0 = random.Magnitude(lo, hi) / std::sqrt(dot(Dd, Dd));
        const double r = t0 * std::sqrt(dot(Dd, Dd)) * random.Magnitude(-12, 0);
        sphere = SphereAlong(Dd, t0, r, 1 + random.Sign() * random.Magnitude(-16, -1),
                             random.Direction());
    }
    scene.spheres = {sphere};
    if (CheckRange({Precision(std::is_same_v<T, float>    ? 0
                              : std::is_same_v<T, double> ? 1
                                                          : 2),
                    Quadratic::book},
                   scene))
        return; // outside the stated range: not this precision's promise
    tally.cases++;

    const Vec3<T> O(0, 0, 0);
    const ExactQuadratic e = ExactOf(O, D, sphere);
    const auto [b1, b2] = IntersectRaySphere(O, D, sphere);
    const auto [s1, s2] = IntersectRaySphereStable(O, D, sphere);
    tally.hits += !std::isinf(s1);
    auto judge = [&](const char* formula, T t1, T t2, const mpf_class& bound, int& ties) {
        const bool nan = std::isnan(t1) || std::isnan(t2);
        const bool hit = !std::isinf(t1) || !std::isinf(t2);
        const bool finite = std::isfinite(t1) && std::isfinite(t2);
        const bool tie = abs(F(e.disc)) <= bound;
        ties += tie;
        const bool wrong = !tie && hit != (e.disc >= 0);
        if (nan || wrong || (hit && !finite)) {
            tally.failures++;
            if (tally.failures <= 5) {
                const std::string which = formula;
                CAPTURE(which);
                CAPTURE(sphere.center.x);
                CAPTURE(sphere.center.y);
                CAPTURE(double(D.x));
                CAPTURE(double(D.y));
                CAPTURE(double(D.z));
                CAPTURE(double(t1));
                CAPTURE(double(t2));
                CAPTURE(ToDouble(F(e.disc)));
                CAPTURE(ToDouble(bound));
                CAPTURE(sphere.radius);
                CAPTURE(sphere.center.z);
                FAIL_CHECK("NaN, a spurious hit or miss, or an infinite root");
            }
        }
    };
    judge("book", b1, b2, BookDiscriminantBound<T>(e), tally.book_ties);
    judge("stable", s1, s2, StableDiscriminantBound<T>(e), tally.stable_ties);
}

template <typename T> void Property(std::uint64_t seed, int n) {
    Random random(seed);
    PropertyTally<T> tally;
    for (int i = 0; i < n; i++)
        PropertyCase<T>(random, tally);
    MESSAGE(tally.cases << " cases in range, " << tally.hits
                        << " hits; within the error bound of a tie: book " << tally.book_ties
                        << ", stable " << tally.stable_ties);
    CHECK(tally.failures == 0);
    CHECK(tally.cases > n / 2);
    CHECK(tally.hits > tally.cases / 10);
}

} // namespace

TEST_CASE("property: no NaN, no spurious hit or miss within float's stated range") {
    Property<float>(101, 4000);
}

TEST_CASE("property: no NaN, no spurious hit or miss within double's stated range") {
    Property<double>(102, 4000);
}

TEST_CASE("property: no NaN, no spurious hit or miss within long double's stated range") {
    Property<long double>(103, 2000);
}

// Ten times as many cases, outside the sanitizer pass.
TEST_SUITE("slow") {
    TEST_CASE("property, 40000 cases: no NaN, no spurious hit or miss within float's range") {
        Property<float>(201, 40000);
    }
    TEST_CASE("property, 40000 cases: no NaN, no spurious hit or miss within double's range") {
        Property<double>(202, 40000);
    }
    TEST_CASE("property, 20000 cases: no NaN, no spurious hit or miss within long double's range") {
        Property<long double>(203, 20000);
    }
}
