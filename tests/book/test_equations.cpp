// One TEST_CASE per equation of Chapter 2 of Gabriel Gambetta's Computer Graphics from Scratch,
// https://gabrielgambetta.com/computer-graphics-from-scratch/02-basic-raytracing.html; the book
// numbers none, so E1..E13 are this repository's labels for them, in the chapter's order.

#include "chapter02_basic/arithmetic/quadratic_coefficients.h"
#include "chapter02_basic/canvas_to_viewport.h"
#include "chapter02_basic/intersect_ray_sphere.h"
#include "chapter02_basic/ray.h"

#include <doctest/doctest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

using namespace cgfs;
using V3 = Vec3<double>;

namespace {
const double inf = std::numeric_limits<double>::infinity();

Scene ViewportScene(double Vw, double Vh, double d) {
    Scene s;
    s.Vw = Vw;
    s.Vh = Vh;
    s.d = d;
    return s;
}

// A ray and sphere with exact small-integer answers: roots t = 4 and t = 2.
const V3 O0(0, 0, 0);
const V3 Dz(0, 0, 1);
const Sphere kAhead{{0, 0, 3}, 1, {255, 0, 0}};

// The red sphere of Figure 2-10 seen through canvas pixel (40, -120) of 600 x 600.
const Sphere kRed{{0, -1, 3}, 1, {255, 0, 0}};
const V3 kRedRay = CanvasToViewport(40, -120, 600, 600, Scene{});
} // namespace

TEST_CASE("E1") {
    // V_x = C_x * V_w / C_w
    CHECK(CanvasToViewport(150, 0, 600, 600, ViewportScene(1, 1, 1)).x == 0.25);
    CHECK(CanvasToViewport(-100, 7, 400, 100, ViewportScene(2, 0.5, 3)).x == -0.5);
    CHECK(CanvasToViewport(-300, 0, 600, 600, ViewportScene(1, 1, 1)).x == -0.5);
    // The chapter's field of view: 2 atan(V_w / 2d) = 53.13 degrees for V_w = d = 1.
    const V3 edge = CanvasToViewport(300, 0, 600, 600, ViewportScene(1, 1, 1));
    const double fov = 2 * std::atan(edge.x / edge.z) * 180 / std::acos(-1.0);
    CHECK(fov == doctest::Approx(53.1301).epsilon(1e-5));
    // Doubling d halves the view: 2 atan(1/4) = 28.07 degrees.
    const V3 far = CanvasToViewport(300, 0, 600, 600, ViewportScene(1, 1, 2));
    CHECK(2 * std::atan(far.x / far.z) * 180 / std::acos(-1.0) ==
          doctest::Approx(28.0725).epsilon(1e-5));
}

TEST_CASE("E2") {
    // V_y = C_y * V_h / C_h
    CHECK(CanvasToViewport(0, -300, 600, 600, ViewportScene(1, 1, 1)).y == -0.5);
    CHECK(CanvasToViewport(-100, 25, 400, 100, ViewportScene(2, 0.5, 3)).y == 0.125);
    CHECK(CanvasToViewport(0, 1, 3, 3, ViewportScene(1, 1, 1)).y == 1.0 / 3);
}

TEST_CASE("E3") {
    // V_z = d: every viewport point lies on the projection plane.
    for (int x : {-300, 0, 299})
        CHECK(CanvasToViewport(x, x, 600, 600, ViewportScene(1, 1, 2.5)).z == 2.5);
}

TEST_CASE("E4") {
    // P = O + t(V - O): t = 0 gives O, t = 1 gives V, t = 0.5 the midpoint.
    const V3 O(1, 2, 3), V(3, 6, 11);
    CHECK(PointOnRay(O, V - O, 0.0) == O);
    CHECK(PointOnRay(O, V - O, 1.0) == V);
    CHECK(PointOnRay(O, V - O, 0.5) == V3(2, 4, 7));
}

TEST_CASE("E5") {
    // P = O + tD: from the camera at the origin, D = V and t = 2 is twice as far.
    const V3 V = CanvasToViewport(150, -150, 600, 600, Scene{});
    CHECK(PointOnRay(O0, V, 0.0) == O0);
    CHECK(PointOnRay(O0, V, 1.0) == V);
    CHECK(PointOnRay(O0, V, 2.0) == V3(0.5, -0.5, 2));
    CHECK(PointOnRay(O0, V, -1.0) == V3(-0.25, 0.25, -1)); // behind the camera
}

TEST_CASE("E6") {
    // distance(P, C) = r, |P - C| = r, sqrt(<P - C, P - C>) = r at both hits.
    auto [t1, t2] = IntersectRaySphere(O0, kRedRay, kRed);
    REQUIRE(t1 != inf);
    for (double t : {t1, t2}) {
        const V3 P = PointOnRay(O0, kRedRay, t);
        CHECK(glm::distance(P, kRed.center) == doctest::Approx(1.0).epsilon(1e-12));
        CHECK(glm::length(P - kRed.center) == doctest::Approx(1.0).epsilon(1e-12));
        CHECK(std::sqrt(dot(P - kRed.center, P - kRed.center)) ==
              doctest::Approx(1.0).epsilon(1e-12));
    }
    // A point not returned is not on the sphere.
    CHECK(glm::distance(PointOnRay(O0, kRedRay, (t1 + t2) / 2), kRed.center) < 0.99);
}

TEST_CASE("E7") {
    // <P - C, P - C> = r^2, for a sphere of radius 2.
    const Sphere s{{1, 1, 6}, 2, {}};
    const V3 D = CanvasToViewport(30, 20, 600, 600, Scene{});
    auto [t1, t2] = IntersectRaySphere(O0, D, s);
    REQUIRE(t1 != inf);
    for (double t : {t1, t2}) {
        const V3 P = PointOnRay(O0, D, t);
        CHECK(dot(P - s.center, P - s.center) == doctest::Approx(4.0).epsilon(1e-12));
    }
}

TEST_CASE("E8") {
    // <O + tD - C, O + tD - C> = r^2 from a camera away from the origin.
    const V3 O(0.5, -0.25, -1);
    auto [t1, t2] = IntersectRaySphere(O, kRedRay, kRed);
    REQUIRE(t1 != inf);
    for (double t : {t1, t2}) {
        const V3 v = O + t * kRedRay - kRed.center;
        CHECK(dot(v, v) == doctest::Approx(1.0).epsilon(1e-12));
    }
}

TEST_CASE("E9") {
    // CO = O - C; <CO + tD, CO + tD> = r^2, and it equals the E8 form.
    const V3 O(0.5, -0.25, -1);
    const V3 CO = QuadraticCoefficients(O, kRedRay, kRed).CO;
    CHECK(CO == V3(0.5, 0.75, -4));
    auto [t1, t2] = IntersectRaySphere(O, kRedRay, kRed);
    for (double t : {t1, t2, 0.0, 2.5}) {
        const V3 e9 = CO + t * kRedRay;
        const V3 e8 = O + t * kRedRay - kRed.center;
        CHECK(dot(e9, e9) == doctest::Approx(dot(e8, e8)).epsilon(1e-14));
    }
    CHECK(dot(CO + t1 * kRedRay, CO + t1 * kRedRay) == doctest::Approx(1.0).epsilon(1e-12));
}

TEST_CASE("E10") {
    // t^2 <D, D> + t (2 <CO, D>) + <CO, CO> - r^2 = 0 is E9 expanded: equal for any t.
    const V3 CO = O0 - kRed.center;
    for (double t : {-3.0, 0.0, 1.0, 2.75}) {
        const V3 v = CO + t * kRedRay;
        const double expanded =
            t * t * dot(kRedRay, kRedRay) + t * (2 * dot(CO, kRedRay)) + dot(CO, CO) - 1.0;
        CHECK(expanded == doctest::Approx(dot(v, v) - 1.0).epsilon(1e-12));
    }
}

TEST_CASE("E11") {
    // a = <D, D>, b = 2 <CO, D>, c = <CO, CO> - r^2
    const auto q = QuadraticCoefficients(O0, Dz, kAhead);
    CHECK(q.a == 1);
    CHECK(q.b == -6);
    CHECK(q.c == 8);
    const auto q2 = QuadraticCoefficients(V3(1, 0, 0), V3(1, 2, 2), Sphere{{0, 0, 4}, 2, {}});
    CHECK(q2.CO == V3(1, 0, -4));
    CHECK(q2.a == 9);
    CHECK(q2.b == -14);
    CHECK(q2.c == 13);
}

TEST_CASE("E12") {
    // a t^2 + b t + c = 0 holds at both roots IntersectRaySphere returns.
    const auto q = QuadraticCoefficients(O0, kRedRay, kRed);
    auto [t1, t2] = IntersectRaySphere(O0, kRedRay, kRed);
    for (double t : {t1, t2})
        CHECK(q.a * t * t + q.b * t + q.c == doctest::Approx(0.0).epsilon(1e-12).scale(1));
    CHECK(q.a * 2.0 * 2.0 + q.b * 2.0 + q.c != doctest::Approx(0.0)); // not at any t
}

TEST_CASE("E13") {
    // {t1, t2} = (-b +- sqrt(b^2 - 4ac)) / 2a, t1 with the plus sign.
    auto [t1, t2] = IntersectRaySphere(O0, Dz, kAhead); // a = 1, b = -6, c = 8
    CHECK(t1 == 4);
    CHECK(t2 == 2);
    // The roots are exactly those of the coefficients of E11, bit for bit.
    const auto q = QuadraticCoefficients(O0, kRedRay, kRed);
    const double disc = q.b * q.b - 4 * q.a * q.c;
    auto [r1, r2] = IntersectRaySphere(O0, kRedRay, kRed);
    CHECK(r1 == (-q.b + std::sqrt(disc)) / (2 * q.a));
    CHECK(r2 == (-q.b - std::sqrt(disc)) / (2 * q.a));
    CHECK(r1 > r2);
}

TEST_CASE("Figure 2-8") {
    // No solutions: the ray passes beside the sphere (b^2 - 4ac < 0).
    auto [m1, m2] = IntersectRaySphere(O0, Dz, Sphere{{3, 0, 5}, 1, {}});
    CHECK(m1 == inf);
    CHECK(m2 == inf);
    // One double solution: tangent at (0, 0, 5) (b^2 - 4ac = 0 exactly).
    const Sphere tangent{{1, 0, 5}, 1, {}};
    const auto q = QuadraticCoefficients(O0, Dz, tangent);
    CHECK(q.b * q.b - 4 * q.a * q.c == 0);
    auto [s1, s2] = IntersectRaySphere(O0, Dz, tangent);
    CHECK(s1 == 5);
    CHECK(s2 == 5);
    // Two solutions: the ray enters at t = 2 and leaves at t = 4.
    auto [e1, e2] = IntersectRaySphere(O0, Dz, kAhead);
    CHECK(e2 == 2);
    CHECK(e1 == 4);
}
