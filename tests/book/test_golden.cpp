// The 600 x 600 render of the Figure 2-10 scene is Figure 2-11, pixel for pixel.

#include "chapter02_basic/render.h"
#include "common/image_file.h"

#include <doctest/doctest.h>

using namespace cgfs;

TEST_CASE("Figure 2-11 golden image") {
    // Made by an independent implementation, checked pixel for pixel against the book's figure.
    const Canvas golden = ReadPNG(CGFS_SOURCE_DIR "/tests/data/golden/fig2_11_600x600.png");
    REQUIRE(golden.Cw() == 600);
    REQUIRE(golden.Ch() == 600);

    Canvas canvas(600, 600);
    Render(Figure2_10Scene(), canvas);

    int differing = 0, firstSx = -1, firstSy = -1;
    for (int Sy = 0; Sy < 600; ++Sy)
        for (int Sx = 0; Sx < 600; ++Sx)
            if (!(canvas.At(Sx, Sy) == golden.At(Sx, Sy)) && differing++ == 0) {
                firstSx = Sx;
                firstSy = Sy;
            }
    CHECK_MESSAGE(differing == 0,
                  "first difference at screen (" << firstSx << ", " << firstSy << ")");
    // A few pixels named outright: background corner, each sphere's center.
    CHECK(canvas.At(0, 0) == Color{255, 255, 255});
    CHECK(canvas.At(300, 399) == Color{255, 0, 0}); // red (0, -1, 3): V = (0, -1/3, 1)
    CHECK(canvas.At(450, 299) == Color{0, 0, 255}); // blue (2, 0, 4): V = (0.5, 0, 1)
    CHECK(canvas.At(150, 299) == Color{0, 255, 0}); // green (-2, 0, 4)
}
