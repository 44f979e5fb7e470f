// The window's live controls: what P and F switch to, and what the title says.

#include "chapter02_basic/program/live.h"
#include "chapter02_basic/variants/probe.h"
#include "common/window_layout.h"
#include "common/wrap.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <sstream>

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
    SUBCASE("the title: the chapter, the variant, the view, the scene, the time") {
        CHECK(WindowTitle(Variant{}, View::image, "Figure 2-10", 12.34) ==
              "Chapter 2: Basic Raytracing | double/book | image | Figure 2-10 | 12.3 ms");
        CHECK(WindowTitle(Variant{Precision::exact, Quadratic::book}, View::depth, "wide.scene",
                          0.05) ==
              "Chapter 2: Basic Raytracing | exact | depth | wide.scene | 0.1 ms");
        // Before the first render, and under --no-times: no time at all, not 0.0 ms.
        CHECK(WindowTitle(Variant{}, View::image, "Figure 2-10", std::nullopt) ==
              "Chapter 2: Basic Raytracing | double/book | image | Figure 2-10");
    }
}

namespace {

ProbeReport ProbeOf(const Scene& scene, int x, int y, const Variant& variant) {
    return Report(scene, 600, 600, x, y, variant);
}

} // namespace

TEST_CASE("window strip") {
    const Scene scene = Figure2_10Scene();
    SUBCASE("the probe of a hit: the chosen sphere's a, b, c, discriminant, roots and color") {
        const auto lines = StripProbe(ProbeOf(scene, 0, -150, Variant{}));
        REQUIRE(lines.size() == 3);
        CHECK(lines[0] == "C = (0, -150)  V = (0, -0.25, 1)  FOV 53.13 x 53.13 degrees");
        CHECK(lines[1] == "sphere 0: a = 1.0625  b = -6.5  c = 9  discriminant = 4");
        CHECK(lines[2] == "t1 = 4  t2 = 2.1176470588235294  color (255, 0, 0)");
        const auto exact = StripProbe(ProbeOf(scene, 0, -150, Variant{Precision::exact}));
        REQUIRE(exact.size() == 3);
        CHECK(exact[0] == "C = (0, -150)  V = (0, -1/4, 1)  FOV 53.13 x 53.13 degrees");
        CHECK(exact[1] == "sphere 0: a = 17/16  b = -13/2  c = 9  discriminant = 4");
    }
    SUBCASE("a long number keeps its ends and says its length") {
        ProbeReport r = Report(scene, 600, 600, 0, -150, Variant{});
        r.spheres[0].a = std::string(1000, '1') + "/" + std::string(1000, '3');
        const auto lines = StripProbe(r);
        CHECK(lines[1] == "sphere 0: a = 1111111111111111...(2001 characters)...33333333  b = "
                          "-6.5  c = 9  discriminant = 4");
    }
    SUBCASE("the probe of a miss: the background") {
        const auto lines = StripProbe(ProbeOf(scene, -300, 299, Variant{}));
        REQUIRE(lines.size() == 2);
        CHECK(lines[1] == "TraceRay: background, no root in [t_min, t_max]; color (255, 255, 255)");
    }
    SUBCASE("the lines: scene, variant, view, time and rays per second first; keys last") {
        StripState s;
        s.scene_name = "Figure 2-10";
        s.variant = Variant{Precision::long_double, Quadratic::stable};
        s.view = View::error;
        s.stats.differing_pixels = 42;
        s.render_ms = 12.5;
        s.rays = 360000;
        s.probe = {"probe line"};
        const auto lines = StripLines(s);
        REQUIRE(lines.size() == 4);
        CHECK(lines[0] == "Figure 2-10 | long-double/stable | view error | 12.5 ms, 28.8 Mrays/s");
        StripState timeless = s;
        timeless.times = false; // --no-times
        CHECK(StripLines(timeless)[0] == "Figure 2-10 | long-double/stable | view error");
        CHECK(lines[1] == "42 pixels differ from the exact image (magenta); the rest faded");
        CHECK(lines[2] == "probe line");
        CHECK(lines[3] ==
              "keys: V view  P precision  F formula  G diagram  R reload  S save  Q quit");
        s.error = "s.scene:3:1: error: unknown key 'x'";
        CHECK(StripLines(s)[2] == s.error);
        // What a key did shows after the legend; before the first picture, no numbers.
        s.notice = "S: saved chapter02_basic-1.png";
        CHECK(StripLines(s)[2] == s.notice);
        CHECK(StripLines(s)[3] == s.error);
        // G: the diagram's legend in place of the view's.
        s.diagram = "diagram, side";
        CHECK(StripLines(s)[0] ==
              "Figure 2-10 | long-double/stable | view error, under the diagram | 12.5 ms, 28.8 "
              "Mrays/s");
        CHECK(StripLines(s)[1] == "diagram, side");
        s.shown = false;
        CHECK(StripLines(s)[0] == "Figure 2-10 | nothing shown yet");
        CHECK(StripLines(s).back() ==
              "keys: V view  P precision  F formula  G diagram  R reload  S save  Q quit");
    }
}

TEST_CASE("window strip: its longest text, wrapped, fits the window's strip") {
    // The longest the strip shows: a long path in the name and the error, exact fractions of
    // a thousand digits, a notice and a diagram's legend, in a 600-pixel window (73 columns of
    // DejaVu Sans Mono at 13 points: 8 pixels each, a 6-pixel margin a side).
    const std::size_t columns = (600 - 2 * 6) / 8;
    const std::string path = "/home/reader/" + std::string(3000, 'p') + "/live.scene";
    ProbeReport r = Report(Figure2_10Scene(), 600, 600, 0, -150, Variant{Precision::exact});
    r.spheres[0].a = std::string(1000, '1') + "/" + std::string(1000, '3');
    StripState s;
    s.scene_name = path;
    s.variant = Variant{Precision::exact};
    s.render_ms = 123456.7;
    s.rays = 360000;
    s.probe = StripProbe(r);
    s.error = path + ":10:16: error: radius '1 2': expected one number, found a second at 10:18";
    s.notice = "S: not saved: " + path + ".png: cannot create a file in the folder '" + path +
               "': Permission denied";
    s.diagram = "diagram, side (the y-z plane, z to the right): O the black dot, the viewport "
                "the thick line at d, the FOV dashed, each sphere a tinted circle";
    const auto words = [](const std::string& text) {
        std::vector<std::string> w;
        std::istringstream in(text);
        for (std::string word; in >> word;)
            w.push_back(word);
        return w;
    };
    // Each row fits the width; each of its words is a whole word of the line, or a word too
    // long for any row shortened around "..."; and the strip the window gives them holds all.
    std::vector<std::string> rows;
    for (const std::string& line : StripLines(s)) {
        const std::vector<std::string> whole = words(line);
        for (const std::string& row : WrapText(line, columns, 64)) {
            CHECK(row.size() <= columns);
            for (const std::string& word : words(row))
                CHECK_MESSAGE((std::find(whole.begin(), whole.end(), word) != whole.end() ||
                               word.find("...") != std::string::npos),
                              word);
            rows.push_back(row);
        }
    }
    const int line_height = 17, needed = 2 * 6 + static_cast<int>(rows.size()) * line_height;
    const WindowLayout layout = LayOut(600, 740, 600, 600, needed);
    CHECK(layout.strip.h >= needed);
    CHECK(layout.strip.y + layout.strip.h <= 740);
    CHECK(layout.canvas.h + layout.strip.h == 740);
    CHECK(rows.size() >= 12); // long enough that a fixed 140-pixel strip would lose lines
}
