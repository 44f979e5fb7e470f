// The window's live controls: what P and F switch to, and what the title says.

#include "program/live.h"

#include <doctest/doctest.h>

using namespace cgfs;

TEST_CASE("window keys") {
    const Scene scene = Figure2_10Scene();
    SUBCASE("P cycles the precision, keeping the formula") {
        Variant v{Precision::float_, Quadratic::stable};
        v = NextPrecision(v, scene);
        CHECK(v == Variant{Precision::double_, Quadratic::stable});
        v = NextPrecision(v, scene);
        CHECK(v == Variant{Precision::long_double, Quadratic::stable});
        v = NextPrecision(v, scene);
        CHECK(v.precision == Precision::exact);
        v = NextPrecision(v, scene);
        CHECK(v == Variant{Precision::float_, Quadratic::stable});
    }
    SUBCASE("P skips a precision whose range cannot hold the scene") {
        Scene tiny = scene;
        tiny.spheres.push_back({{0, 0, 5}, 1e-25, {1, 2, 3}}); // below float's range
        REQUIRE(CheckRange(Variant{Precision::float_, Quadratic::book}, tiny));
        const Variant exact{Precision::exact, Quadratic::book};
        CHECK(NextPrecision(exact, tiny) == Variant{Precision::double_, Quadratic::book});
    }
    SUBCASE("F switches the formula; the exact image has none") {
        CHECK(NextQuadratic(Variant{}) == Variant{Precision::double_, Quadratic::stable});
        CHECK(NextQuadratic(Variant{Precision::double_, Quadratic::stable}) == Variant{});
        const Variant exact{Precision::exact, Quadratic::book};
        CHECK(NextQuadratic(exact) == exact);
    }
    SUBCASE("the title names the chapter, the variant, the time and the probe") {
        CHECK(WindowTitle(Variant{}, 12.34, "") ==
              "Computer Graphics from Scratch - Chapter 2: Basic Raytracing | double/book 12.3 ms");
        CHECK(WindowTitle(Variant{Precision::exact, Quadratic::book}, 0.05, "C=(1,2) background") ==
              "Computer Graphics from Scratch - Chapter 2: Basic Raytracing | exact 0.1 ms | "
              "C=(1,2) background");
    }
}
