// The diagram drawn into a canvas (the window's G, --diagram with -o FILE.png): its shapes
// where the diagram's numbers put them.

#include "chapter02_basic/diagrams/diagram_picture.h"
#include "chapter02_basic/program/app.h"
#include "common/image_file.h"

#include "tests/file_text.h"
#include "tests/fresh_folder.h"
#include "tests/written_scene.h"

#include <doctest/doctest.h>

#include <cmath>
#include <sstream>

using namespace cgfs;

namespace {

constexpr Color kWhite{255, 255, 255}, kBlack{0, 0, 0};

Color At(const Canvas& c, const Diagram& g, const DiagramFit& fit, PlanePoint p) {
    return c.At(static_cast<int>(std::floor(fit.Sx(g, p))),
                static_cast<int>(std::floor(fit.Sy(g, p))));
}

} // namespace

TEST_CASE("diagram picture: Figure 2-9's ray, each shape where the diagram's numbers put it") {
    const Diagram g =
        MakeDiagram(Figure2_10Scene(), 600, 600, DiagramPlane::side, std::pair{0, -150});
    Canvas c(600, 400);
    DrawDiagram(g, c);
    const DiagramFit fit = FitDiagram(g, 600, 400);
    // One scale for both axes, the drawing inside the canvas and centered.
    CHECK(fit.left >= 0);
    CHECK(fit.top >= 0);
    CHECK(fit.Sx(g, g.high) <= 600);
    CHECK(fit.Sy(g, g.low) <= 400);
    CHECK(fit.left + fit.Sx(g, g.high) == doctest::Approx(600));
    CHECK(c.At(0, 0) == kWhite);
    CHECK(At(c, g, fit, {0, 0}) == kBlack);     // O
    CHECK(At(c, g, fit, {1, 0.25}) == kBlack);  // the viewport, z = d = 1, |y| <= V_h / 2
    CHECK(At(c, g, fit, {1.2, 0.7}) == kWhite); // beyond its top, off every shape
    // The red sphere's cut, center (z, y) = (3, -1): white tinted 30% red.
    CHECK(At(c, g, fit, {3, -1.4}) == Color{255, 179, 179});
    // The marks: t = 1 and t1 = 4 rings (paper inside), t2 = 36/17, closest_t, filled.
    REQUIRE(g.marks.size() == 3);
    CHECK(g.marks[2].chosen);
    CHECK(At(c, g, fit, g.marks[2].at) == kBlack);
    CHECK(At(c, g, fit, g.marks[1].at) == kWhite);
    CHECK(c.At(static_cast<int>(std::floor(fit.Sx(g, g.marks[1].at))) + 4,
               static_cast<int>(std::floor(fit.Sy(g, g.marks[1].at)))) == kBlack);
    // The ray between O and V: y = -z / 4.
    CHECK(At(c, g, fit, {0.6, -0.15}) == kBlack);
    CHECK(DiagramLegend(g).find("pixel (0, -150)'s ray") != std::string::npos);
    CHECK(DiagramLegend(g).find("FOV (53.13 degrees)") != std::string::npos);
    // The blue and green spheres, at x = 2 and x = -2, are one circle from the side.
    CHECK(DiagramLegend(g).find("spheres 1 and 2 share one circle") != std::string::npos);
}

TEST_CASE("diagram picture: -o FILE.png writes it at --size; PPM the same pixels") {
    const auto dir = FreshFolder("diagram_picture");
    const std::string png = (dir / "ray.png").string(), ppm = (dir / "ray.ppm").string();
    std::ostringstream out, err;
    const auto run = [&](const std::string& path) {
        return RunCommandLine(
            {"--diagram", "top", "--probe", "100,0", "--size", "320x200", "-o", path}, out, err,
            [](auto&&...) { return 0; });
    };
    REQUIRE(run(png) == 0);
    REQUIRE(run(ppm) == 0);
    Canvas expected(320, 200);
    DrawDiagram(MakeDiagram(Figure2_10Scene(), 320, 200, DiagramPlane::top, std::pair{100, 0}),
                expected);
    CHECK(ReadPNG(png).Pixels() == expected.Pixels());
    CHECK(Slurp(ppm) == EncodeImage(ImageFormat::ppm, expected));
}

TEST_CASE("diagram picture: every shipped and extreme scene draws, whatever its scale") {
    // Giant and tiny spheres put shapes far off the canvas: they are clipped, not cast.
    for (const auto& file : ShippedScenes()) {
        CAPTURE(file.filename().string());
        const Scene scene = LoadSceneFile(file.string());
        for (const DiagramPlane plane : {DiagramPlane::side, DiagramPlane::top}) {
            Canvas c(64, 48);
            DrawDiagram(MakeDiagram(scene, 64, 48, plane, std::pair{0, 0}), c);
            long ink = 0;
            for (const Color& p : c.Pixels())
                ink += !(p == kWhite);
            CHECK(ink > 0);       // something is drawn: at least O and the viewport
            CHECK(ink < 64 * 48); // and it is not all ink
        }
    }
}
