// Listing 2-4 and Table 2-1.

#include "chapter02_basic/trace_ray.h"

#include <doctest/doctest.h>

#include <limits>

using namespace cgfs;
using V3 = Vec3<double>;

namespace {

const double inf = std::numeric_limits<double>::infinity();
const V3 O(0, 0, 0), Dz(0, 0, 1);
const Color kRed{255, 0, 0}, kBlue{0, 0, 255}, kGreen{0, 255, 0}, kGray{128, 128, 128};

Scene With(std::vector<Sphere> spheres) {
    Scene s;
    s.background_color = kGray;
    s.spheres = std::move(spheres);
    return s;
}

} // namespace

TEST_CASE("Table 2-1") {
    SUBCASE("t < 0, behind the camera: ignored") {
        const Scene s = With({{{0, 0, -5}, 1, kRed}}); // roots t = -4, -6
        CHECK(TraceRay(O, Dz, 1.0, inf, s) == kGray);
        CHECK(TraceRay(O, Dz, -inf, inf, s) == kRed); // the equation does find it
    }
    SUBCASE("0 <= t <= 1, between the camera and the projection plane: ignored") {
        const Scene s = With({{{0, 0, 0.5}, 0.25, kRed}}); // roots t = 0.25, 0.75
        CHECK(TraceRay(O, Dz, 1.0, inf, s) == kGray);
        CHECK(TraceRay(O, Dz, 0.0, inf, s) == kRed);
    }
    SUBCASE("t = t_min itself counts: [t_min, t_max] is inclusive") {
        const Scene s = With({{{0, 0, 2}, 1, kRed}}); // roots t = 1, 3
        CHECK(TraceRay(O, Dz, 1.0, inf, s) == kRed);
        CHECK(TraceRay(O, Dz, 3.0, 3.0, s) == kRed);
        CHECK(TraceRay(O, Dz, std::nextafter(3.0, inf), inf, s) == kGray);
    }
    SUBCASE("t > 1, beyond the projection plane: seen, however far") {
        CHECK(TraceRay(O, Dz, 1.0, inf, With({{{0, 0, 1e12}, 1, kRed}})) == kRed);
    }
    SUBCASE("a sphere crossing the plane shows its far side, t1 > 1 > t2") {
        const Scene s = With({{{0, 0, 1}, 1, kRed}}); // roots t = 0, 2
        CHECK(TraceRay(O, Dz, 1.0, inf, s) == kRed);
        CHECK(TraceRay(O, Dz, 2.5, inf, s) == kGray);
    }
}

TEST_CASE("TraceRay") {
    SUBCASE("the background on a miss") {
        CHECK(TraceRay(O, Dz, 1.0, inf, With({})) == kGray);
        CHECK(TraceRay(O, Dz, 1.0, inf, With({{{3, 0, 5}, 1, kRed}})) == kGray);
    }
    SUBCASE("the closest sphere wins, whatever the order") {
        const Sphere near{{0, 0, 5}, 1, kRed}, far{{0, 0, 10}, 1, kBlue};
        CHECK(TraceRay(O, Dz, 1.0, inf, With({near, far})) == kRed);
        CHECK(TraceRay(O, Dz, 1.0, inf, With({far, near})) == kRed);
    }
    SUBCASE("t_max cuts the ray short") {
        const Sphere near{{0, 0, 5}, 1, kRed}, far{{0, 0, 10}, 1, kBlue};
        CHECK(TraceRay(O, Dz, 1.0, 3.0, With({near, far})) == kGray);
        CHECK(TraceRay(O, Dz, 7.0, inf, With({near, far})) == kBlue);
    }
    SUBCASE("equal t keeps the earlier sphere") {
        const Sphere a{{0, 0, 5}, 1, kGreen}, b{{0, 0, 5}, 1, kBlue};
        CHECK(TraceRay(O, Dz, 1.0, inf, With({a, b})) == kGreen);
        CHECK(TraceRay(O, Dz, 1.0, inf, With({b, a})) == kBlue);
    }
    SUBCASE("the camera inside a sphere sees its inside, t2 < 0 < 1 < t1") {
        CHECK(TraceRay(O, Dz, 1.0, inf, With({{{0, 0, 0}, 10, kRed}})) == kRed);
    }
}
