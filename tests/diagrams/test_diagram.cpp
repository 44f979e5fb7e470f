// --diagram: the chapter's geometry drawn; its numbers are the probe's and the chapter's.

#include "chapter02_basic/diagrams/diagram.h"
#include "chapter02_basic/program/app.h"
#include "chapter02_basic/variants/probe.h"

#include "tests/file_text.h"
#include "tests/fresh_folder.h"

#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using namespace cgfs;

namespace {

// The page position of each mark, in the order the SVG draws them.
struct PageMark {
    double t, x, y;
};
std::vector<PageMark> PageMarks(const std::string& svg) {
    const std::regex mark(
        R"re(<circle class="mark" data-t="([^"]+)" data-sphere="[^"]+" cx="([^"]+)" cy="([^"]+)")re");
    std::vector<PageMark> marks;
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), mark); it != std::sregex_iterator();
         ++it)
        marks.push_back(
            {std::stod((*it)[1].str()), std::stod((*it)[2].str()), std::stod((*it)[3].str())});
    return marks;
}

} // namespace

TEST_CASE("diagram: Figure 2-9's ray, pixel (0, -150) meeting the red sphere at t1 = 4 and "
          "t2 = 36/17") {
    const Scene scene = Figure2_10Scene();
    const Diagram g = MakeDiagram(scene, 600, 600, DiagramPlane::side, std::pair{0, -150});
    CHECK(g.viewport_side == 1);
    CHECK(g.d == 1);
    CHECK(g.fov_degrees == doctest::Approx(53.130102354156));
    // D = (0, -1/4, 1): in the y-z plane each point t D is (z, y) = (t, -t/4).
    REQUIRE(g.marks.size() == 3); // V, then the red sphere's two roots; blue and green miss
    CHECK(g.marks[0].name == "t = 1 (V)");
    CHECK(g.marks[0].at.h == 1);
    CHECK(g.marks[0].at.v == -0.25);
    CHECK(g.marks[1].name == "t1");
    CHECK(g.marks[1].sphere == 0);
    CHECK(g.marks[1].t == 4);
    CHECK(g.marks[1].at.h == 4);
    CHECK(g.marks[1].at.v == -1);
    CHECK_FALSE(g.marks[1].chosen);
    CHECK(g.marks[2].name == "t2");
    CHECK(g.marks[2].t == doctest::Approx(36.0 / 17));
    CHECK(g.marks[2].chosen); // TraceRay keeps the nearer root
    // The probe's numbers, the same ones.
    const PixelProbe<double> p = ProbePixel<double, BookQuadratic>(scene, 600, 600, 0, -150);
    CHECK(g.marks[2].t == p.closest_t);
    CHECK(g.marks[2].at.h == p.closest_t * p.D.z);
    CHECK(g.marks[2].at.v == p.closest_t * p.D.y);
    // The red sphere lies on the plane x = 0 (its cut is the whole radius); blue and green,
    // at x = 2 and -2, lie off it and show as outlines.
    REQUIRE(g.circles.size() == 3);
    CHECK(g.circles[0].cut);
    CHECK(g.circles[0].center.h == 3);
    CHECK(g.circles[0].center.v == -1);
    CHECK(g.circles[0].radius == 1);
    CHECK_FALSE(g.circles[1].cut);
    CHECK_FALSE(g.circles[2].cut);
    CHECK(g.circles[1].center.h == 4);

    const std::string svg = DiagramSvg(g);
    CHECK(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0) == 0);
    CHECK(svg.find(">t1 = 4 (sphere 0)</text>") != std::string::npos);
    CHECK(svg.find(">t2 = 2.11765 (sphere 0): closest_t</text>") != std::string::npos);
    CHECK(svg.find(">FOV 53.1301&#176;</text>") != std::string::npos);
    CHECK(svg.find(">viewport: V_h = 1 at d = 1</text>") != std::string::npos);
    CHECK(svg.find(">sphere 0: its cut by the plane</text>") != std::string::npos);
    CHECK(svg.find(">spheres 1, 2 (off the plane): its outline, dashed</text>") !=
          std::string::npos);
    // On the page, the marks lie on one line through O, at distances in proportion to t.
    const std::vector<PageMark> marks = PageMarks(svg);
    REQUIRE(marks.size() == 3);
    const double dx = (marks[1].x - marks[0].x) / (marks[1].t - marks[0].t);
    const double dy = (marks[1].y - marks[0].y) / (marks[1].t - marks[0].t);
    CHECK(dx > 0);                                           // z grows to the right
    CHECK(dy == doctest::Approx(-dx * -0.25).epsilon(1e-3)); // y = -z/4, y up the page
    CHECK(marks[2].x == doctest::Approx(marks[0].x + dx * (marks[2].t - 1)).epsilon(1e-3));
    CHECK(marks[2].y == doctest::Approx(marks[0].y + dy * (marks[2].t - 1)).epsilon(1e-3));
}

TEST_CASE("diagram: a tangent ray, whose one double root TraceRay takes as t1") {
    // Pixel (0, 0): D = (0, 0, 1) touches the red sphere at its top, (0, 0, 3).
    const Diagram g = MakeDiagram(Figure2_10Scene(), 600, 600, DiagramPlane::side, std::pair{0, 0});
    REQUIRE(g.marks.size() == 3);
    CHECK(g.marks[1].t == 3);
    CHECK(g.marks[2].t == 3);
    CHECK(g.marks[1].chosen); // t1 = 3 becomes closest_t; t2 = 3 is not < closest_t
    CHECK_FALSE(g.marks[2].chosen);
}

TEST_CASE("diagram: the top view of Figure 2-10, and a wider field of view") {
    Scene scene = Figure2_10Scene();
    const Diagram top = MakeDiagram(scene, 600, 600, DiagramPlane::top, std::nullopt);
    CHECK(top.marks.empty());
    // In the x-z plane: blue at (x, z) = (2, 4), green at (-2, 4), both cut through their
    // centers; red's center is at y = -1, one radius off the plane, so it is an outline.
    CHECK(top.circles[1].center.h == 2);
    CHECK(top.circles[1].center.v == 4);
    CHECK(top.circles[1].cut);
    CHECK(top.circles[2].center.h == -2);
    CHECK_FALSE(top.circles[0].cut);
    scene.Vw = 2;
    CHECK(MakeDiagram(scene, 600, 600, DiagramPlane::top, std::nullopt).fov_degrees ==
          doctest::Approx(90));
    // A sphere the plane cuts off its center: the cut's radius is sqrt(r^2 - x^2).
    scene.spheres = {{{0.6, 0, 5}, 1, {1, 2, 3}}};
    const Diagram side = MakeDiagram(scene, 600, 600, DiagramPlane::side, std::nullopt);
    CHECK(side.circles[0].cut);
    CHECK(side.circles[0].radius == doctest::Approx(0.8));
    CHECK_THROWS_AS(MakeDiagram(scene, 600, 600, DiagramPlane::side, std::pair{300, 0}),
                    PixelOffCanvas);
}

TEST_CASE("diagram: --diagram on the command line") {
    const auto run = [](const std::vector<std::string>& args, std::string* err_text = nullptr) {
        std::ostringstream out, err;
        const int status = RunCommandLine(args, out, err, [](auto&&...) { return 0; });
        if (err_text)
            *err_text = err.str();
        return status;
    };
    const auto dir = FreshFolder("diagram");
    const std::string path = (dir / "ray.svg").string();
    CHECK(run({"--diagram", "side", "--probe", "0,-150", "-o", path}) == 0);
    CHECK(Slurp(path) == DiagramSvg(MakeDiagram(Figure2_10Scene(), 600, 600, DiagramPlane::side,
                                                std::pair{0, -150})));
    std::string err;
    CHECK(run({"--diagram", "front", "-o", path}, &err) == 2);
    CHECK(err == "chapter02_basic: error: --diagram 'front': expected side or top (see --help)\n");
    CHECK(run({"--diagram", "side"}, &err) == 2);
    CHECK(err == "chapter02_basic: error: --diagram draws into a file: give it -o FILE.svg (or "
                 "FILE.png, a picture of --size; in the window, G shows the diagram) (see "
                 "--help)\n");
    CHECK(run({"-o", path}, &err) == 2);
    CHECK(err.find("an .svg file holds a --diagram") != std::string::npos);
    CHECK(run({"--diagram", "top", "--view", "depth", "-o", path}, &err) == 2);
    CHECK(run({"--diagram", "side", "--probe", "0,300", "-o", path}, &err) == 2);
    CHECK(err.find("--probe 0,300: not on the 600x600 canvas") != std::string::npos);
}
