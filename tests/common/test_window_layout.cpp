// The window's layout at any size: the canvas's scale, the strip's room, and clicks mapped
// back to canvas pixels.

#include "common/window_layout.h"

#include <doctest/doctest.h>

using namespace cgfs;

TEST_CASE("window layout: the canvas at the largest whole factor above the strip") {
    // 600 x 600 above the 140-pixel strip: factor 1, the strip the rest.
    CHECK(LayOut(600, 740, 600, 600, 140) == WindowLayout{{0, 0, 600, 600}, {0, 600, 600, 140}});
    // 101 x 57 in 600 x 320: factor min(600 / 101, 180 / 57) = 3.
    CHECK(LayOut(600, 320, 101, 57, 140) == WindowLayout{{0, 0, 303, 171}, {0, 171, 600, 149}});
    // A strip that needs more: the canvas goes down a factor rather than lose a line.
    CHECK(LayOut(600, 320, 101, 57, 200).canvas == Box{0, 0, 202, 114});
    // Not even factor 1 fits: the largest reduction, by the tighter side.
    CHECK(LayOut(1280, 860, 1920, 1080, 140).canvas == Box{0, 0, 1280, 720});
    CHECK(LayOut(600, 700, 600, 600, 200).canvas == Box{0, 0, 500, 500});
    // A window smaller than its strip: all of it strip, no canvas, nothing negative.
    CHECK(LayOut(1, 1, 600, 600, 140) == WindowLayout{{0, 0, 0, 0}, {0, 0, 1, 1}});
    CHECK(LayOut(0, 0, 600, 600, 140) == WindowLayout{{0, 0, 0, 0}, {0, 0, 0, 0}});
}

TEST_CASE("window layout: the window it opens fits the screen") {
    CHECK(OpeningSize(600, 600, 140, 600, 1024, 768) == std::pair{600, 740});
    CHECK(OpeningSize(101, 57, 140, 600, 1024, 768) == std::pair{600, 197});
    // 1920 x 1080 on 1280 x 1024: reduced by 2/3 to 1280 x 720, and the strip below.
    CHECK(OpeningSize(1920, 1080, 140, 600, 1280, 1024) == std::pair{1280, 860});
    // A tall canvas: reduced by the screen's height less the strip.
    CHECK(OpeningSize(4096, 4096, 140, 600, 1024, 768) == std::pair{628, 768});
}

TEST_CASE("window layout: a click maps back to the canvas pixel drawn there") {
    const WindowLayout x3 = LayOut(600, 320, 101, 57, 140);
    CHECK(CanvasPointAt(x3, 101, 57, 0, 0) == std::pair{0, 0});
    CHECK(CanvasPointAt(x3, 101, 57, 2, 2) == std::pair{0, 0});
    CHECK(CanvasPointAt(x3, 101, 57, 3, 5) == std::pair{1, 1});
    CHECK(CanvasPointAt(x3, 101, 57, 151, 85) == std::pair{50, 28});
    CHECK(CanvasPointAt(x3, 101, 57, 302, 170) == std::pair{100, 56});
    CHECK_FALSE(CanvasPointAt(x3, 101, 57, 303, 0)); // right of the canvas
    CHECK_FALSE(CanvasPointAt(x3, 101, 57, 0, 171)); // on the strip
    CHECK_FALSE(CanvasPointAt(x3, 101, 57, -1, 0));
    // Reduced by 2/3: window column u shows canvas column floor(3 u / 2).
    const WindowLayout reduced = LayOut(1280, 860, 1920, 1080, 140);
    CHECK(CanvasPointAt(reduced, 1920, 1080, 1, 1) == std::pair{1, 1});
    CHECK(CanvasPointAt(reduced, 1920, 1080, 1279, 719) == std::pair{1918, 1078});
    CHECK_FALSE(CanvasPointAt(LayOut(1, 1, 600, 600, 140), 600, 600, 0, 0));
}
