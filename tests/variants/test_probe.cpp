// --probe X,Y: its numbers for known pixels, its option forms, its choices against the listings'.

#include "chapter02_basic/arithmetic/intersect_ray_sphere_stable.h"
#include "chapter02_basic/exact/render_exact.h"
#include "chapter02_basic/program/app.h"
#include "chapter02_basic/program/scene_file.h"
#include "chapter02_basic/square/square_probe.h"
#include "chapter02_basic/trace_ray.h"
#include "chapter02_basic/variants/probe.h"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace cgfs;

namespace {

const Variant kDouble{Precision::double_, Quadratic::book};
const Variant kFloat{Precision::float_, Quadratic::book};
const Variant kLongDouble{Precision::long_double, Quadratic::book};

// The probe's lines as name -> value, "sphere I: name" for a sphere's; every value in one column.
std::map<std::string, std::string> Parse(const std::string& text) {
    std::map<std::string, std::string> values;
    std::istringstream in(text);
    std::string line, sphere;
    std::size_t column = std::string::npos;
    while (std::getline(in, line)) {
        const std::size_t gap = line.find("  ", line.rfind("  ", 0) == 0 ? 2 : 0);
        REQUIRE_MESSAGE(gap != std::string::npos, "no value on line '" << line << "'");
        const std::size_t value_at = line.find_first_not_of(' ', gap);
        if (column == std::string::npos)
            column = value_at;
        CHECK_MESSAGE(value_at == column, "misaligned: '" << line << "'");
        std::string name = line.substr(0, gap);
        const std::string value = line.substr(value_at);
        if (name == "sphere") {
            sphere = "sphere " + value + ": ";
            continue;
        }
        if (name.rfind("  ", 0) == 0)
            name = sphere + name.substr(2);
        CHECK_MESSAGE(values.count(name) == 0, "twice: " << name);
        values[name] = value;
    }
    return values;
}

// The rows --probe adds for the pixel's square (square/square_probe.h).
std::string SquareText(const Scene& scene, int Cw, int Ch, int x, int y, const Variant& variant) {
    std::ostringstream out;
    PrintSquareProbe(out, scene, Cw, Ch, x, y, variant);
    return out.str();
}

std::string ProbeText(const Scene& scene, int Cw, int Ch, int x, int y, const Variant& variant) {
    std::ostringstream out;
    PrintProbe(out, scene, Cw, Ch, x, y, variant);
    return out.str();
}

// A window that must not open: --probe prints and exits.
int NoWindow(const WrittenScene&, const Options&) {
    FAIL("--probe opened the window");
    return 99;
}

struct Run {
    int status;
    std::string out, err;
};

Run RunWith(const std::vector<std::string>& args) {
    std::ostringstream out, err;
    const int status = RunCommandLine(args, out, err, NoWindow);
    return {status, out.str(), err.str()};
}

} // namespace

TEST_CASE("probe: the center pixel (0, 0) of Figure 2-10 at 600 x 600") {
    auto v = Parse(ProbeText(Figure2_10Scene(), 600, 600, 0, 0, kDouble));
    CHECK(v["variant"] == "double/book");
    CHECK(v["C_x"] == "0");
    CHECK(v["C_y"] == "0");
    CHECK(v["S_x"] == "300"); // C_w/2 + C_x
    CHECK(v["S_y"] == "299"); // C_h/2 - C_y - 1, the demo's form
    CHECK(v["V_x = C_x * V_w / C_w"] == "0");
    CHECK(v["V_y = C_y * V_h / C_h"] == "0");
    CHECK(v["V_z = d"] == "1");
    CHECK(v["D = V - O"] == "(0, 0, 1)");
    CHECK(v["t_min"] == "1");
    CHECK(v["t_max"] == "inf");
    // The red sphere's top, (0, 0, 3), lies exactly on this ray: a tangent, disc = 0.
    CHECK(v["sphere 0: CO = O - C"] == "(0, 1, -3)");
    CHECK(v["sphere 0: a = <D, D>"] == "1");
    CHECK(v["sphere 0: b = 2<CO, D>"] == "-6");
    CHECK(v["sphere 0: c = <CO, CO> - r^2"] == "9");
    CHECK(v["sphere 0: discriminant = b^2 - 4ac"] == "0");
    CHECK(v["sphere 0: t1"] == "3");
    CHECK(v["sphere 0: t2"] == "3");
    CHECK(v["sphere 0: t1 in [t_min, t_max]"] == "yes");
    // Blue and green: b = -8, c = 19, disc = 64 - 76 < 0, so Listing 2-5 returns inf, inf.
    for (const char* s : {"sphere 1: ", "sphere 2: "}) {
        CHECK(v[std::string(s) + "b = 2<CO, D>"] == "-8");
        CHECK(v[std::string(s) + "c = <CO, CO> - r^2"] == "19");
        CHECK(v[std::string(s) + "discriminant = b^2 - 4ac"] == "-12");
        CHECK(v[std::string(s) + "t1"] == "inf");
        CHECK(v[std::string(s) + "t2"] == "inf");
    }
    CHECK(v["sphere 1: CO = O - C"] == "(-2, 0, -4)");
    CHECK(v["sphere 2: CO = O - C"] == "(2, 0, -4)");
    CHECK(v["closest_sphere"] == "0");
    CHECK(v["closest_t"] == "3");
    CHECK(v["color"] == "(255, 0, 0)");
}

TEST_CASE("probe: pixel (0, -150) of Figure 2-10 at 600 x 600") {
    auto v = Parse(ProbeText(Figure2_10Scene(), 600, 600, 0, -150, kDouble));
    CHECK(v["S_x"] == "300");
    CHECK(v["S_y"] == "449");
    CHECK(v["V_y = C_y * V_h / C_h"] == "-0.25");
    CHECK(v["D = V - O"] == "(0, -0.25, 1)");
    CHECK(v["sphere 0: center C"] == "(0, -1, 3)");
    CHECK(v["sphere 0: radius r"] == "1");
    CHECK(v["sphere 0: a = <D, D>"] == "1.0625"); // 1/16 + 1
    CHECK(v["sphere 0: b = 2<CO, D>"] == "-6.5"); // 2 (-0.25 - 3)
    CHECK(v["sphere 0: c = <CO, CO> - r^2"] == "9");
    CHECK(v["sphere 0: discriminant = b^2 - 4ac"] == "4"); // 42.25 - 38.25
    CHECK(v["sphere 0: t1"] == "4");                       // (6.5 + 2) / 2.125
    // (6.5 - 2) / 2.125 = 36/17, printed so that it reads back to the same double.
    const double t2 = std::strtod(v["sphere 0: t2"].c_str(), nullptr);
    CHECK(t2 == 4.5 / 2.125);
    CHECK(v["sphere 0: t2"] == "2.1176470588235294");
    CHECK(v["sphere 0: t2 in [t_min, t_max]"] == "yes");
    CHECK(v["sphere 1: discriminant = b^2 - 4ac"] == "-16.75"); // 64 - 4.25 * 19
    CHECK(v["closest_sphere"] == "0");
    CHECK(v["closest_t"] == v["sphere 0: t2"]); // the nearer root of the two
    CHECK(v["color"] == "(255, 0, 0)");
}

TEST_CASE("probe: the background, and roots that Table 2-1 excludes") {
    SUBCASE("a corner pixel misses everything") {
        auto v = Parse(ProbeText(Figure2_10Scene(), 600, 600, -300, 299, kDouble));
        CHECK(v["S_x"] == "0");
        CHECK(v["S_y"] == "0");
        CHECK(v["closest_sphere"] == "NULL (background)");
        CHECK(v["closest_t"] == "inf");
        CHECK(v["color"] == "(255, 255, 255)");
    }
    SUBCASE("a sphere around the projection plane: t2 = 0 is out, t1 = 2 is in") {
        Scene s;
        s.spheres = {{{0, 0, 1}, 1, {9, 8, 7}}};
        auto v = Parse(ProbeText(s, 1, 1, 0, 0, kDouble));
        CHECK(v["sphere 0: t1"] == "2");
        CHECK(v["sphere 0: t1 in [t_min, t_max]"] == "yes");
        CHECK(v["sphere 0: t2"] == "0");
        CHECK(v["sphere 0: t2 in [t_min, t_max]"] == "no");
        CHECK(v["closest_t"] == "2");
        CHECK(v["color"] == "(9, 8, 7)");
    }
}

TEST_CASE("probe: variants print their own arithmetic") {
    const Scene scene = Figure2_10Scene();
    SUBCASE("float: nine digits, the float quotient") {
        auto v = Parse(ProbeText(scene, 600, 600, 0, -150, kFloat));
        CHECK(v["variant"] == "float/book");
        CHECK(v["sphere 0: a = <D, D>"] == "1.0625");
        CHECK(std::strtof(v["sphere 0: t2"].c_str(), nullptr) == 4.5f / 2.125f);
        CHECK(v["sphere 0: t2"] == "2.11764717");
        CHECK(v["closest_t"] == "2.11764717");
    }
    SUBCASE("long double: 21 digits, the long double quotient") {
        auto v = Parse(ProbeText(scene, 600, 600, 0, -150, kLongDouble));
        CHECK(v["variant"] == "long-double/book");
        CHECK(std::strtold(v["sphere 0: t2"].c_str(), nullptr) == 4.5L / 2.125L);
        CHECK(v["sphere 0: t2"].size() > std::string("2.1176470588235294").size());
    }
    SUBCASE("stable: its discriminant 4a(r^2 - <l, l>) and its roots q/a, c/q") {
        const Variant stable{Precision::double_, Quadratic::stable};
        auto v = Parse(ProbeText(scene, 600, 600, 0, -150, stable));
        CHECK(v["variant"] == "double/stable");
        CHECK(v.count("sphere 0: discriminant = b^2 - 4ac") == 0);
        // l = CO + (-b / 2a) D = (0, 1 - 6.5/4.25 * 0.25, -3 + 6.5/4.25): <l, l> = 9 - 42.25/4.25.
        const double disc =
            std::strtod(v["sphere 0: discriminant = 4a(r^2 - <l, l>)"].c_str(), nullptr);
        CHECK(disc == doctest::Approx(4.0).epsilon(1e-15));
        const auto [t1, t2] = IntersectRaySphereStable(Vec3<double>(0, 0, 0),
                                                       Vec3<double>(0, -0.25, 1), scene.spheres[0]);
        CHECK(std::strtod(v["sphere 0: t1"].c_str(), nullptr) == t1);
        CHECK(std::strtod(v["sphere 0: t2"].c_str(), nullptr) == t2);
        CHECK(t2 == doctest::Approx(36.0 / 17).epsilon(1e-15));
        CHECK(v["closest_sphere"] == "0");
    }
}

TEST_CASE("probe: odd canvas sizes and pixels off the canvas") {
    SUBCASE("5 x 3: C_x in [-2, 2], C_y in [-1, 1]; S_y = ceil(C_h/2) - 1 - C_y") {
        auto v = Parse(ProbeText(Figure2_10Scene(), 5, 3, 2, -1, kDouble));
        CHECK(v["S_x"] == "4");
        CHECK(v["S_y"] == "2");
        CHECK(v["V_x = C_x * V_w / C_w"] == "0.40000000000000002"); // 2/5 to nearest
        CHECK(v["V_y = C_y * V_h / C_h"] == "-0.33333333333333331");
    }
    SUBCASE("off the canvas: PixelOffCanvas naming the ranges, nothing printed") {
        for (auto [x, y] : std::vector<std::pair<int, int>>{{3, 0}, {-3, 0}, {0, 2}, {0, -2}}) {
            std::ostringstream out;
            CHECK_THROWS_AS(PrintProbe(out, Figure2_10Scene(), 5, 3, x, y, kDouble),
                            PixelOffCanvas);
            CHECK_THROWS_AS(Probe(Figure2_10Scene(), 5, 3, x, y, kDouble), PixelOffCanvas);
            CHECK(out.str().empty());
        }
        std::ostringstream out;
        CHECK_THROWS_WITH(PrintProbe(out, Figure2_10Scene(), 5, 3, 3, 0, kDouble),
                          "--probe 3,0: not on the 5x3 canvas, where C_x runs -2..2 and C_y -1..1");
    }
}

TEST_CASE("probe: the command line, --probe X,Y, --probe=X,Y, --probe -3,-4") {
    const std::string expected = ProbeText(Figure2_10Scene(), 600, 600, 0, -150, kDouble) +
                                 SquareText(Figure2_10Scene(), 600, 600, 0, -150, kDouble);
    for (const auto& args :
         std::vector<std::vector<std::string>>{{"--probe", "0,-150"}, {"--probe=0,-150"}}) {
        const Run run = RunWith(args);
        CHECK(run.status == 0);
        CHECK(run.err.empty());
        CHECK(run.out == expected);
    }
    SUBCASE("a value that starts with '-' is still the value") {
        const Run run = RunWith({"--probe", "-3,-4"});
        CHECK(run.status == 0);
        auto v = Parse(run.out);
        CHECK(v["C_x"] == "-3");
        CHECK(v["C_y"] == "-4");
        CHECK(v["S_x"] == "297");
        CHECK(v["S_y"] == "303");
        CHECK(std::strtod(v["V_x = C_x * V_w / C_w"].c_str(), nullptr) == -3.0 / 600);
    }
    SUBCASE("with --size and a variant") {
        const Run run = RunWith({"--size", "5x3", "--precision", "float", "--probe=2,-1"});
        CHECK(run.status == 0);
        CHECK(run.out == ProbeText(Figure2_10Scene(), 5, 3, 2, -1, kFloat) +
                             SquareText(Figure2_10Scene(), 5, 3, 2, -1, kFloat));
        CHECK(Parse(run.out)["V_x = C_x * V_w / C_w"] == "0.400000006"); // 2/5 in float
    }
    SUBCASE("off the canvas: exit 2, one message, no output") {
        const Run run = RunWith({"--size", "5x3", "--probe", "0,2"});
        CHECK(run.status == 2);
        CHECK(run.out.empty());
        CHECK(run.err ==
              "chapter02_basic: error: --probe 0,2: not on the 5x3 canvas, where C_x runs -2..2 "
              "and C_y -1..1\n");
    }
}

TEST_CASE("probe: the chosen sphere is TraceRay's, pixel for pixel") {
    // Distinct colors, so that the color names the sphere: Figure 2-10 plus a sphere
    // crossing the projection plane, one behind the camera, and a duplicate at equal t.
    Scene scene = Figure2_10Scene();
    scene.background_color = {1, 2, 3};
    scene.spheres.push_back({{0.3, 0.3, 1.2}, 0.5, {10, 20, 30}});
    scene.spheres.push_back({{0, 0, -3}, 2, {40, 50, 60}});
    scene.spheres.push_back({{2, 0, 4}, 1, {70, 80, 90}}); // blue's twin: blue keeps it
    const int Cw = 61, Ch = 47;
    auto check_all = [&]<typename T, typename Formula>(const Variant& variant) {
        int hits = 0;
        for (int x = -Cw / 2; x < (Cw + 1) / 2; ++x)
            for (int y = -Ch / 2; y < (Ch + 1) / 2; ++y) {
                const Color traced =
                    TraceRay<T, Formula>(Vec3<T>(0, 0, 0), CanvasToViewport<T>(x, y, Cw, Ch, scene),
                                         T(1), std::numeric_limits<T>::infinity(), scene);
                const ProbeResult r = Probe(scene, Cw, Ch, x, y, variant);
                CHECK(r.Cx == x);
                CHECK(r.Cy == y);
                CHECK(r.color == traced);
                if (r.sphere >= 0) {
                    ++hits;
                    CHECK(scene.spheres[static_cast<std::size_t>(r.sphere)].color == traced);
                    CHECK(r.t >= 1);
                } else {
                    CHECK(traced == scene.background_color);
                }
            }
        CHECK(hits > Cw * Ch / 10);
    };
    check_all.operator()<double, BookQuadratic>(kDouble);
    check_all.operator()<float, BookQuadratic>(kFloat);
    check_all.operator()<long double, BookQuadratic>(kLongDouble);
    check_all.operator()<double, StableQuadratic>(Variant{Precision::double_, Quadratic::stable});
    check_all.operator()<float, StableQuadratic>(Variant{Precision::float_, Quadratic::stable});
    check_all.operator()<long double, StableQuadratic>(
        Variant{Precision::long_double, Quadratic::stable});
}

TEST_CASE("probe: the summary the window's title shows") {
    const Scene scene = Figure2_10Scene();
    const ProbeResult r = Probe(scene, 600, 600, 0, -150, kDouble);
    CHECK(r.sphere == 0);
    CHECK(r.t == static_cast<long double>(4.5 / 2.125));
    CHECK(r.color == Color{255, 0, 0});
    CHECK(ProbeSummary(r, kDouble) == "C = (0, -150): sphere 0, t = 2.1176470588235294");
    CHECK(ProbeSummary(Probe(scene, 600, 600, 0, -150, kFloat), kFloat) ==
          "C = (0, -150): sphere 0, t = 2.11764717");
    const ProbeResult corner = Probe(scene, 600, 600, -300, 299, kDouble);
    CHECK(corner.sphere == -1);
    CHECK(corner.color == Color{255, 255, 255});
    CHECK(ProbeSummary(corner, kDouble) == "C = (-300, 299): background");
}

TEST_CASE("probe: --precision exact, rationals and exact decisions") {
    const Variant exact{Precision::exact, Quadratic::book};
    const Scene scene = Figure2_10Scene();
    SUBCASE("pixel (0, -150): the coefficients as fractions, t rounded once") {
        auto v = Parse(ProbeText(scene, 600, 600, 0, -150, exact));
        CHECK(v["variant"] == "exact");
        CHECK(v["S_y"] == "449");
        CHECK(v["V_y = C_y * V_h / C_h"] == "-1/4");
        CHECK(v["D = V - O"] == "(0, -1/4, 1)");
        CHECK(v["sphere 0: a = <D, D>"] == "17/16");
        CHECK(v["sphere 0: b = 2<CO, D>"] == "-13/2");
        CHECK(v["sphere 0: c = <CO, CO> - r^2"] == "9");
        CHECK(v["sphere 0: discriminant = b^2 - 4ac"] == "4");
        CHECK(v["sphere 0: roots"] == "two");
        CHECK(v["sphere 0: t1, rounded"] == "4");
        CHECK(std::strtold(v["sphere 0: t2, rounded"].c_str(), nullptr) == 36.0L / 17.0L);
        CHECK(v["sphere 1: discriminant = b^2 - 4ac"] == "-67/4");
        CHECK(v["sphere 1: roots"] == "none, the ray misses");
        CHECK(v.count("sphere 1: t1, rounded") == 0);
        CHECK(v["closest_sphere"] == "0");
        CHECK(v["closest_t, rounded"] == v["sphere 0: t2, rounded"]);
        CHECK(v["color"] == "(255, 0, 0)");
    }
    SUBCASE("pixel (0, 0): exactly tangent to the red sphere, a hit") {
        auto v = Parse(ProbeText(scene, 600, 600, 0, 0, exact));
        CHECK(v["sphere 0: discriminant = b^2 - 4ac"] == "0");
        CHECK(v["sphere 0: roots"] == "one double root, tangent");
        CHECK(v["sphere 0: t1, rounded"] == "3");
        CHECK(v["sphere 0: t2, rounded"] == "3");
        CHECK(v["closest_sphere"] == "0");
    }
    SUBCASE("roots before the projection plane and behind the camera: out of range") {
        Scene s;
        s.spheres = {{{0, 0, 1}, 1, {9, 8, 7}}, {{0, 0, -5}, 1, {6, 5, 4}}};
        auto v = Parse(ProbeText(s, 1, 1, 0, 0, exact));
        CHECK(v["sphere 0: t1, rounded"] == "2");
        CHECK(v["sphere 0: t2, rounded"] == "0");
        CHECK(v["sphere 0: t2 in [t_min, t_max]"] == "no");
        CHECK(v["sphere 1: t1, rounded"] == "-4");
        CHECK(v["sphere 1: t1 in [t_min, t_max]"] == "no");
        CHECK(v["sphere 1: t2, rounded"] == "-6");
        CHECK(v["sphere 1: t2 in [t_min, t_max]"] == "no");
        CHECK(v["closest_sphere"] == "0");
        CHECK(ProbeSummary(Probe(s, 1, 1, 0, 0, exact), exact) == "C = (0, 0): sphere 0, t = 2");
    }
    SUBCASE("5 x 3: the rays as fractions") {
        auto v = Parse(ProbeText(scene, 5, 3, 2, -1, exact));
        CHECK(v["V_x = C_x * V_w / C_w"] == "2/5");
        CHECK(v["V_y = C_y * V_h / C_h"] == "-1/3");
    }
    SUBCASE("off the canvas") {
        std::ostringstream out;
        CHECK_THROWS_AS(PrintProbe(out, scene, 5, 3, 0, 2, exact), PixelOffCanvas);
        CHECK_THROWS_AS(Probe(scene, 5, 3, 0, 2, exact), PixelOffCanvas);
        CHECK(out.str().empty());
    }
    SUBCASE("its decisions make RenderExact's image, pixel for pixel") {
        Scene s = scene;
        s.background_color = {1, 2, 3};
        s.spheres.push_back({{0.3, 0.3, 1.2}, 0.5, {10, 20, 30}}); // crosses t = 1
        s.spheres.push_back({{0, 0, -3}, 2, {40, 50, 60}});        // behind the camera
        s.spheres.push_back({{2, 0, 4}, 1, {70, 80, 90}});         // blue's twin
        const int Cw = 41, Ch = 31;
        Canvas canvas(Cw, Ch);
        RenderExact(s, canvas);
        for (int x = -Cw / 2; x < (Cw + 1) / 2; ++x)
            for (int y = -Ch / 2; y < (Ch + 1) / 2; ++y) {
                auto v = Parse(ProbeText(s, Cw, Ch, x, y, exact));
                // The nearest root the probe itself finds in [t_min, t_max], earlier sphere on
                // ties; and a bare "yes" on exactly the roots that became closest_t in turn.
                int nearest = -1, last_closer = -1;
                long double nearest_t = std::numeric_limits<long double>::infinity();
                long double closest_t = nearest_t;
                for (std::size_t i = 0; i < s.spheres.size(); ++i)
                    for (const char* root : {"t1", "t2"}) {
                        const std::string key = "sphere " + std::to_string(i) + ": " + root;
                        const std::string in_range = v[key + " in [t_min, t_max]"];
                        if (in_range.rfind("yes", 0) != 0)
                            continue;
                        const long double t = std::strtold(v[key + ", rounded"].c_str(), nullptr);
                        CHECK(t >= 1);
                        if (t < nearest_t) {
                            nearest_t = t;
                            nearest = static_cast<int>(i);
                        }
                        if (in_range == "yes") {
                            CHECK(t <= closest_t); // rounding may make a smaller t equal
                            closest_t = t;
                            last_closer = static_cast<int>(i);
                        } else {
                            CHECK(in_range == "yes, but not < closest_t");
                            CHECK(t >= closest_t);
                        }
                    }
                CHECK(last_closer == nearest);
                CHECK(v["closest_sphere"] ==
                      (nearest < 0 ? std::string("NULL (background)") : std::to_string(nearest)));
                const Color painted = canvas.At(ScreenX(Cw, x), ScreenY(Ch, y));
                const ProbeResult r = Probe(s, Cw, Ch, x, y, exact);
                CHECK(r.color == painted);
                CHECK(r.sphere == nearest);
                CHECK(r.t == nearest_t);
            }
    }
}

TEST_CASE("probe: a root in [t_min, t_max] but not < closest_t says why it does not count") {
    const Variant exact{Precision::exact, Quadratic::book};
    SUBCASE("Figure 2-10, pixel (0, 0): blue and green missed, red's double root") {
        auto v = Parse(ProbeText(Figure2_10Scene(), 600, 600, 0, 0, kDouble));
        // A miss is Listing 2-5's inf, inf: in [1, inf], but inf < closest_t never holds.
        for (const std::string s : {"sphere 1: ", "sphere 2: "})
            for (const std::string t : {"t1", "t2"}) {
                CHECK(v[s + t] == "inf");
                CHECK(v[s + t + " in [t_min, t_max]"] ==
                      "yes, but inf is never < closest_t: no hit");
            }
        // Tangent: t1 = 3 became closest_t; t2 = 3 only ties it.
        CHECK(v["sphere 0: t1 in [t_min, t_max]"] == "yes");
        CHECK(v["sphere 0: t2 in [t_min, t_max]"] == "yes, but not < closest_t");
        CHECK(v["closest_sphere"] == "0");
        auto e = Parse(ProbeText(Figure2_10Scene(), 600, 600, 0, 0, exact));
        CHECK(e["sphere 0: t1 in [t_min, t_max]"] == "yes");
        CHECK(e["sphere 0: t2 in [t_min, t_max]"] == "yes, but not < closest_t");
        CHECK(e.count("sphere 1: t1 in [t_min, t_max]") == 0); // "none, the ray misses"
    }
    SUBCASE("crossing.scene, pixel (158, 0): red hidden inside the gray sphere before it") {
        const Scene scene = LoadSceneFile(CGFS_SOURCE_DIR "/chapter02_basic/scenes/crossing.scene");
        for (const Variant& variant : {kDouble, exact}) {
            CAPTURE(Name(variant));
            auto v = Parse(ProbeText(scene, 600, 600, 158, 0, variant));
            // Gray's far side t1 became closest_t, then its near side t2; red's, between, never.
            CHECK(v["sphere 2: t1 in [t_min, t_max]"] == "yes");
            CHECK(v["sphere 2: t2 in [t_min, t_max]"] == "yes");
            CHECK(v["sphere 3: t1 in [t_min, t_max]"] == "yes, but not < closest_t");
            CHECK(v["sphere 3: t2 in [t_min, t_max]"] == "yes, but not < closest_t");
            CHECK(v["closest_sphere"] == "2");
        }
    }
}

namespace {

// Every scene the repository ships, the built-in one first.
std::vector<std::pair<std::string, Scene>> ShippedScenes() {
    std::vector<std::pair<std::string, Scene>> scenes = {{"built-in", Figure2_10Scene()}};
    for (const char* folder : {"/chapter02_basic/scenes", "/chapter02_basic/scenes/extreme"})
        for (const auto& entry :
             std::filesystem::directory_iterator(CGFS_SOURCE_DIR + std::string(folder)))
            if (entry.path().extension() == ".scene")
                scenes.emplace_back(entry.path().filename().string(),
                                    LoadSceneFile(entry.path().string()));
    return scenes;
}

template <typename T> bool Same(T a, T b) {
    return a == b || (std::isnan(a) && std::isnan(b));
}

// E13 from the probe's own a, b and discriminant, in Listing 2-5's operations: its roots
// come out bit for bit unless QuadraticCoefficients or BookDiscriminant strayed from it.
template <typename T> void CheckBookRoots(const Scene& scene, int Cw, int Ch, int x, int y) {
    const PixelProbe<T> p = ProbePixel<T, BookQuadratic>(scene, Cw, Ch, x, y);
    for (const SphereProbe<T>& s : p.spheres) {
        const T a = s.quadratic.a, b = s.quadratic.b, discriminant = s.discriminant;
        if (discriminant < 0) {
            CHECK((std::isinf(s.t1) && std::isinf(s.t2)));
            continue;
        }
        CHECK(Same(s.t1, (-b + std::sqrt(discriminant)) / (2 * a)));
        CHECK(Same(s.t2, (-b - std::sqrt(discriminant)) / (2 * a)));
    }
}

} // namespace

TEST_CASE("probe: on every shipped scene, Listing 2-5's roots and Render's pixels") {
    const int Cw = 21, Ch = 15;
    int scenes = 0;
    for (const auto& item : ShippedScenes()) {
        const auto& name = std::get<0>(item);
        const auto& scene = std::get<1>(item);
        CAPTURE(name);
        ++scenes;
        for (const Variant& variant : AllVariants()) {
            if (CheckRange(variant, scene))
                continue; // refused: nothing renders
            CAPTURE(Name(variant));
            Canvas canvas(Cw, Ch);
            RenderVariant(variant, scene, canvas);
            ForEachCanvasPixel(Cw, Ch, [&](int x, int y) {
                CHECK(Probe(scene, Cw, Ch, x, y, variant).color ==
                      canvas.At(ScreenX(Cw, x), ScreenY(Ch, y)));
            });
        }
        ForEachCanvasPixel(Cw, Ch, [&](int x, int y) {
            if (!CheckRange(kFloat, scene))
                CheckBookRoots<float>(scene, Cw, Ch, x, y);
            CheckBookRoots<double>(scene, Cw, Ch, x, y);
            CheckBookRoots<long double>(scene, Cw, Ch, x, y);
        });
    }
    CHECK(scenes == 18);
}

TEST_CASE("probe: exact V, a, b, c equal double's where double is exact") {
    // Binary fractions with few bits on a 16 x 16 canvas: every double below is exact, so the
    // exact probe's rationals must be the same numbers unless its copy of the listings strayed.
    Scene scene = Figure2_10Scene();
    scene.spheres.push_back({{-0.375, 0.25, 1.5}, 0.75, {0, 0, 0}});
    const Variant exact{Precision::exact, Quadratic::book};
    auto value = [](const std::string& text) { // "p/q" or "p"
        const std::size_t slash = text.find('/');
        if (slash == std::string::npos)
            return std::strtod(text.c_str(), nullptr);
        return std::strtod(text.substr(0, slash).c_str(), nullptr) /
               std::strtod(text.substr(slash + 1).c_str(), nullptr);
    };
    std::vector<std::string> keys = {"V_x = C_x * V_w / C_w", "V_y = C_y * V_h / C_h", "V_z = d"};
    for (int i = 0; i < 4; ++i)
        for (const char* key :
             {"a = <D, D>", "b = 2<CO, D>", "c = <CO, CO> - r^2", "discriminant = b^2 - 4ac"})
            keys.push_back("sphere " + std::to_string(i) + ": " + key);
    ForEachCanvasPixel(16, 16, [&](int x, int y) {
        auto d = Parse(ProbeText(scene, 16, 16, x, y, kDouble));
        auto e = Parse(ProbeText(scene, 16, 16, x, y, exact));
        for (const std::string& key : keys) {
            CAPTURE(key);
            CHECK(value(e[key]) == std::strtod(d[key].c_str(), nullptr));
        }
    });
}

TEST_CASE("probe: each root's region of Table 2-1") {
    const std::string behind = "t < 0: behind the camera",
                      before = "0 <= t <= 1: between the camera and the projection plane",
                      beyond = "t > 1: in front of the projection plane",
                      on = "t = 1: on the projection plane (0 <= t <= 1; t_min = 1 keeps it)";
    const Scene scenes[] = {
        LoadSceneFile(CGFS_SOURCE_DIR "/chapter02_basic/scenes/behind.scene"),
        LoadSceneFile(CGFS_SOURCE_DIR "/chapter02_basic/scenes/crossing.scene")};
    for (const Variant& variant : AllVariants()) {
        CAPTURE(Name(variant));
        // behind.scene, the middle pixel: the red sphere's roots -1 and -5, the green's 5 and 7.
        auto v = Parse(ProbeText(scenes[0], 600, 600, 0, 0, variant));
        CHECK(v["sphere 0: t1 in Table 2-1"] == behind);
        CHECK(v["sphere 0: t2 in Table 2-1"] == behind);
        CHECK(v["sphere 1: t1 in Table 2-1"] == beyond);
        CHECK(v["sphere 1: t2 in Table 2-1"] == beyond);
        // crossing.scene through the blue sphere at z = 0.6, before the plane z = 1.
        v = Parse(ProbeText(scenes[1], 600, 600, 0, 77, variant));
        CHECK(v["sphere 4: t1 in Table 2-1"] == before);
        CHECK(v["sphere 4: t2 in Table 2-1"] == before);
        // A miss has no region.
        if (variant.precision != Precision::exact)
            CHECK(v["sphere 3: t1 in Table 2-1"] == "none: the line misses");
    }
    // t = 1 exactly is on the plane: a sphere of center (0, 0, 2) and radius 1 seen head on.
    Scene touching;
    touching.spheres = {{{0, 0, 2}, 1, {1, 2, 3}}};
    for (const Variant& variant : AllVariants()) {
        auto v = Parse(ProbeText(touching, 5, 5, 0, 0, variant));
        CHECK(v["sphere 0: t2 in Table 2-1"] == on);
        CHECK(v["sphere 0: t1 in Table 2-1"] == beyond);
    }
}

TEST_CASE("probe: the field of view, 2 atan(V / 2d) along each side") {
    // tan(FOV / 2) is half the side over d: the viewport's edge seen from the camera.
    for (const auto& [side, d] : std::vector<std::pair<double, double>>{{1, 1}, {2, 1}, {1, 4}}) {
        const double fov = FieldOfViewDegrees(side, d);
        CHECK(std::tan(fov / 2 * std::acos(-1.0) / 180) == doctest::Approx(side / (2 * d)));
    }
    CHECK(FieldOfViewDegrees(1, 1) == doctest::Approx(53.130102354156));
    CHECK(FieldOfViewDegrees(2, 1) == doctest::Approx(90));
    // --probe prints both, for the scene's own V_w, V_h and d, in every variant.
    Scene wide = Figure2_10Scene();
    wide.Vw = 2;
    wide.d = 1;
    for (const Variant& variant : AllVariants()) {
        std::ostringstream out;
        PrintProbe(out, wide, 60, 60, 0, 0, variant);
        CHECK(out.str().find("FOV_x = 2 atan(V_w / 2d), degrees   90\n") != std::string::npos);
        CHECK(out.str().find("FOV_y = 2 atan(V_h / 2d), degrees   53.13010235415598\n") !=
              std::string::npos);
    }
}
