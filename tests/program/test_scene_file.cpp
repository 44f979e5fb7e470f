// Scene files (docs/scenes.md): what parses, and the exact message for every bad input.

#include "chapter02_basic/program/scene_file.h"
#include "chapter02_basic/render.h"
#include "common/image_file.h"

#include "tests/fresh_folder.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

using namespace cgfs;
namespace fs = std::filesystem;

namespace {

const char* const kHeader = "viewport_size = 1 x 1\nprojection_plane_d = 1\n";

// A header and one sphere whose body is `body`, one field a line from line 4.
std::string SphereWith(const std::string& body) {
    return kHeader + ("sphere {\n" + body + "}\n");
}

std::string MessageOf(std::string_view text) {
    try {
        ParseScene(text, "t.scene");
    } catch (const SceneError& e) {
        return e.what();
    }
    return "(no error)";
}

struct Bad {
    const char* what;
    std::string text;
    std::string message; // after "t.scene:"
};

void WriteFile(const fs::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

bool SameSphere(const Sphere& a, const Sphere& b) {
    return a.center == b.center && a.radius == b.radius && a.color == b.color;
}

bool SameScene(const Scene& a, const Scene& b) {
    return a.Vw == b.Vw && a.Vh == b.Vh && a.d == b.d && a.background_color == b.background_color &&
           std::equal(a.spheres.begin(), a.spheres.end(), b.spheres.begin(), b.spheres.end(),
                      SameSphere);
}

} // namespace

TEST_CASE("scene file: every bad input names its line, column and text") {
    const std::string center = "    center = (0, -1, 3)\n", radius = "    radius = 1\n",
                      color = "    color = (255, 0, 0)\n";
    const std::vector<Bad> cases = {
        // keys and fields
        {"unknown key", std::string(kHeader) + "shininess = 5\n",
         "3:1: error: unknown key 'shininess'"},
        {"misspelt key", "viewport_size = 1 x 1\nprojection_plane = 1\n",
         "2:1: error: unknown key 'projection_plane'; did you mean 'projection_plane_d'?"},
        {"misspelt key, other case", "Viewport_Size = 1 x 1\n",
         "1:1: error: unknown key 'Viewport_Size'; did you mean 'viewport_size'?"},
        {"misspelt sphere keyword", std::string(kHeader) + "spere {\n",
         "3:1: error: unknown key 'spere'; did you mean 'sphere'?"},
        {"misspelt field", SphereWith(center + "    radus = 1\n" + color),
         "5:5: error: unknown sphere field 'radus'; did you mean 'radius'?"},
        {"British spelling", SphereWith(center + radius + "    colour = (1, 2, 3)\n"),
         "6:5: error: unknown sphere field 'colour'; did you mean 'color'?"},
        {"unknown field", SphereWith(center + radius + color + "    shininess = 5\n"),
         "7:5: error: unknown sphere field 'shininess'"},
        {"duplicate key", "viewport_size = 1 x 1\nviewport_size = 2 x 2\n",
         "2:1: error: duplicate key 'viewport_size' (first given at 1:1)"},
        {"duplicate field", SphereWith(center + radius + "  radius = 2\n" + color),
         "6:3: error: duplicate field 'radius' in this sphere (first given at 5:5)"},
        {"a field outside a sphere", std::string(kHeader) + "radius = 1\n",
         "3:1: error: 'radius' is a sphere field; it belongs inside sphere { ... }"},
        {"missing viewport_size", "projection_plane_d = 1\n",
         "2:1: error: missing required key 'viewport_size'"},
        {"missing projection_plane_d, no final newline", "viewport_size = 1 x 1",
         "1:22: error: missing required key 'projection_plane_d'"},
        {"missing field, at the closing brace", SphereWith(center + color),
         "6:1: error: this sphere has no 'radius'; a sphere needs center, radius and color"},
        {"empty sphere", std::string(kHeader) + "sphere { }\n",
         "3:10: error: this sphere has no 'center', 'radius', 'color'; a sphere needs center, "
         "radius and color"},
        {"missing '='", SphereWith("    center (0, -1, 3)\n"),
         "4:12: error: expected '=' after 'center', found '('"},
        // braces, parentheses, commas
        {"missing '{'", std::string(kHeader) + "sphere\n    center = (0, 0, 0)\n",
         "4:5: error: expected '{' after 'sphere', found 'center'"},
        {"missing '}' at the end", std::string(kHeader) + "sphere {\n" + center + radius + color,
         "7:1: error: expected '}' to close the sphere opened at 3:8, found end of file"},
        {"missing '}' before the next sphere",
         std::string(kHeader) + "sphere {\n" + center + radius + color + "sphere {\n",
         "7:1: error: 'sphere' cannot appear inside a sphere; is the '}' of the sphere opened at "
         "3:8 missing?"},
        {"extra '}'", SphereWith(center + radius + color) + "}\n",
         "8:1: error: unexpected '}': no sphere block is open"},
        {"missing '('", SphereWith("    center = 0, -1, 3)\n"),
         "4:14: error: expected '(' to open the three components of 'center', found '0'"},
        {"missing ')'", SphereWith("    center = (0, -1, 3\n" + radius),
         "5:5: error: expected ')' to close 'center', found 'radius'"},
        {"extra '('", SphereWith("    center = ((0, -1, 3)\n"),
         "4:15: error: expected a number for 'center', found '('"},
        {"extra ')'", SphereWith("    radius = 1)\n"),
         "4:15: error: expected a sphere field (center, radius or color) or '}', found ')'"},
        {"missing ','", SphereWith("    center = (0 -1, 3)\n"),
         "4:17: error: expected ',' after component 1 of 'center', found '-1'"},
        {"doubled ','", SphereWith("    center = (0,, -1, 3)\n"),
         "4:17: error: expected a number for 'center', found ','"},
        {"trailing ','", SphereWith("    center = (0, -1, 3,)\n"),
         "4:23: error: 'center' needs 3 components, found more"},
        // components
        {"two components", SphereWith("    center = (0, -1)\n"),
         "4:20: error: 'center' needs 3 components, found 2"},
        {"four components", SphereWith("    center = (0, -1, 3, 4)\n"),
         "4:23: error: 'center' needs 3 components, found more"},
        {"one color component", std::string(kHeader) + "background_color = (255)\n",
         "3:24: error: 'background_color' needs 3 components, found 1"},
        // trailing text
        {"trailing number", "viewport_size = 1 x 1\nprojection_plane_d = 1 2\n",
         "2:24: error: expected a key (viewport_size, projection_plane_d, background_color or "
         "sphere), found '2'"},
        {"trailing number in a sphere", SphereWith("    radius = 1 1\n"),
         "4:16: error: expected a sphere field (center, radius or color) or '}', found '1'"},
        {"a third viewport side", "viewport_size = 1 x 1 x 1\n", "1:23: error: unknown key 'x'"},
        {"trailing symbol", std::string(kHeader) + ";\n",
         "3:1: error: expected a key (viewport_size, projection_plane_d, background_color or "
         "sphere), found ';'"},
        {"trailing control character", std::string(kHeader) + "\x01\n",
         "3:1: error: expected a key (viewport_size, projection_plane_d, background_color or "
         "sphere), found U+0001 (control character)"},
        {"trailing non-ASCII text", std::string(kHeader) + "\xC3\xA9\n",
         "3:1: error: expected a key (viewport_size, projection_plane_d, background_color or "
         "sphere), found U+00E9"},
        // not numbers, not finite
        {"a word for a number", SphereWith("    radius = one\n"),
         "4:14: error: expected a number for 'radius', found 'one'"},
        {"nothing for a number", "viewport_size = \n",
         "2:1: error: expected a number for 'viewport_size', found end of file"},
        {"nan", SphereWith("    radius = nan\n"),
         "4:14: error: 'nan' is not a finite number; 'radius' takes a decimal number such as 1.5"},
        {"inf", "viewport_size = 1 x 1\nprojection_plane_d = inf\n",
         "2:22: error: 'inf' is not a finite number; 'projection_plane_d' takes a decimal number "
         "such as 1.5"},
        {"-Infinity", SphereWith("    center = (-Infinity, 0, 0)\n"),
         "4:15: error: '-Infinity' is not a finite number; 'center' takes a decimal number such "
         "as 1.5"},
        {"hexadecimal", SphereWith("    radius = 0x1p3\n"),
         "4:14: error: '0x1p3' is hexadecimal; numbers here are decimal, such as 1.5 or 3e-8"},
        {"two points", SphereWith("    radius = 1.2.3\n"),
         "4:14: error: '1.2.3' is not a number; numbers are decimal, such as -1.5, .5 or 3e-8"},
        {"exponent without digits", SphereWith("    radius = 1e\n"),
         "4:14: error: '1e' is not a number; numbers are decimal, such as -1.5, .5 or 3e-8"},
        {"a sign alone", SphereWith("    center = (-, 0, 0)\n"),
         "4:15: error: expected a number for 'center', found '-'"},
        {"overflows a double", SphereWith("    radius = 1e309\n"),
         "4:14: error: '1e309' is out of range: a number must be 0 or of magnitude 1e-30 to 1e30"},
        {"underflows a double", SphereWith("    center = (1e-400, 0, 0)\n"),
         "4:15: error: '1e-400' is out of range: a number must be 0 or of magnitude 1e-30 to "
         "1e30"},
        {"above 1e30", SphereWith("    center = (0, -1.000001e30, 0)\n"),
         "4:18: error: '-1.000001e30' is out of range: a number must be 0 or of magnitude 1e-30 "
         "to 1e30"},
        {"below 1e-30", SphereWith("    radius = 9.99999e-31\n"),
         "4:14: error: '9.99999e-31' is out of range: a number must be 0 or of magnitude 1e-30 to "
         "1e30"},
        // values that must be > 0
        {"radius 0", SphereWith("    radius = 0\n"),
         "4:14: error: the radius must be > 0, found '0'"},
        {"radius negative", SphereWith("    radius = -1\n"),
         "4:14: error: the radius must be > 0, found '-1'"},
        {"radius -0", SphereWith("    radius = -0.0\n"),
         "4:14: error: the radius must be > 0, found '-0.0'"},
        {"decimal comma", SphereWith("    radius = 0,6\n"),
         "4:14: error: '0,6' has a decimal comma; numbers here take a point, '0.6'"},
        {"decimal comma in d", "viewport_size = 1 x 1\nprojection_plane_d = 1,25\n",
         "2:22: error: '1,25' has a decimal comma; numbers here take a point, '1.25'"},
        {"viewport width 0", "viewport_size = 0 x 1\n",
         "1:17: error: the viewport width must be > 0, found '0'"},
        {"viewport height negative", "viewport_size = 1x-2\n",
         "1:19: error: the viewport height must be > 0, found '-2'"},
        {"viewport without x", "viewport_size = 1 * 1\n",
         "1:19: error: expected 'x' between the viewport's width and height, found '*'"},
        {"d 0", "viewport_size = 1 x 1\nprojection_plane_d = 0\n",
         "2:22: error: d must be > 0, found '0'"},
        {"d negative", "viewport_size = 1 x 1\nprojection_plane_d = -.5\n",
         "2:22: error: d must be > 0, found '-.5'"},
        // color components
        {"fractional component", SphereWith("    color = (255, 0.5, 0)\n"),
         "4:19: error: a component of 'color' is an integer 0..255 written with digits only, "
         "found '0.5'"},
        {"exponent in a component", SphereWith("    color = (1e2, 0, 0)\n"),
         "4:14: error: a component of 'color' is an integer 0..255 written with digits only, "
         "found '1e2'"},
        {"signed component", SphereWith("    color = (+5, 0, 0)\n"),
         "4:14: error: a component of 'color' is an integer 0..255 written with digits only, "
         "found '+5'"},
        {"negative component", SphereWith("    color = (0, 0, -1)\n"),
         "4:20: error: a component of 'color' is an integer 0..255; '-1' is negative"},
        {"component over 255", std::string(kHeader) + "background_color = (256, 0, 0)\n",
         "3:21: error: a component of 'background_color' is an integer 0..255; '256' is over 255"},
        {"huge component",
         std::string(kHeader) + "background_color = (0, 99999999999999999999, 0)\n",
         "3:24: error: a component of 'background_color' is an integer 0..255; "
         "'99999999999999999999' is over 255"},
        {"a word for a component", SphereWith("    color = (red, 0, 0)\n"),
         "4:14: error: a component of 'color' is an integer 0..255 written with digits only, "
         "found 'red'"},
        // CRLF line ends count lines the same, and columns in bytes
        {"CRLF", "viewport_size = 1 x 1\r\nprojection_plane_d = 1\r\n\tfoo = 1\r\n",
         "3:2: error: unknown key 'foo'"},
    };
    for (const Bad& bad : cases) {
        CAPTURE(bad.what);
        CHECK(MessageOf(bad.text) == "t.scene:" + bad.message);
    }
}

TEST_CASE("scene file: errors without a position") {
    CHECK(MessageOf("") ==
          "t.scene: error: the file is empty; a scene needs at least viewport_size and "
          "projection_plane_d");
    CHECK(MessageOf(std::string(kHeader) + std::string("# a\0b\n", 6)) ==
          "t.scene:3:4: error: the file holds a NUL byte; a scene is text");
    CHECK(MessageOf(std::string("viewport_size = 1 x 1 # \xff\n", 25)) ==
          "t.scene:1:25: error: the file is not valid UTF-8 here");
    // An overlong encoding of '/', a lone continuation byte, a truncated sequence,
    // a UTF-16 surrogate and a code point above U+10FFFF.
    for (const char* bytes : {"\xC0\xAF", "\x80", "\xE4\xB8", "\xED\xA0\x80", "\xF4\x90\x80\x80"}) {
        CAPTURE(bytes);
        CHECK(MessageOf(std::string("# ") + bytes + "\n") ==
              "t.scene:1:3: error: the file is not valid UTF-8 here");
    }
    CHECK(MessageOf(std::string(kMaxSceneFileBytes + 1, ' ')) ==
          "t.scene: error: the file is larger than 1 MiB (1048577 bytes); a scene file holds at "
          "most 1048576 bytes");
}

TEST_CASE("scene file: a number has at most kMaxSignificantDigits significant digits") {
    const auto with_radius = [](const std::string& r) {
        return std::string(kHeader) + "sphere {\n    center = (0, 0, 3)\n    radius = " + r +
               "\n    color = (1, 2, 3)\n}\n";
    };
    // 150: leading zeros, the point, trailing zeros and the exponent are not counted.
    const std::string most = "0.0001" + std::string(148, '0') + "1000e2";
    CHECK(ParseScene(with_radius(most), "t.scene").spheres.size() == 1);
    const std::string one_more = "1" + std::string(148, '2') + "3.5e-140";
    CHECK(MessageOf(with_radius(one_more)) ==
          "t.scene:5:14: error: this number has 151 significant digits; a number here has at most "
          "150, enough for any double exactly (exact arithmetic slows with every digit)");
    // The red team's radius: 1. with a thousand zeros and a 1.
    CHECK(
        MessageOf(with_radius("1." + std::string(1000, '0') + "1")).find("has 1002 significant") !=
        std::string::npos);
}

TEST_CASE("scene file: at most kMaxSpheres spheres") {
    std::string text = kHeader;
    for (std::size_t i = 0; i < kMaxSpheres; ++i)
        text += "sphere{center=(0,0," + std::to_string(i + 2) + ")radius=1 color=(1,2,3)}\n";
    CHECK(ParseScene(text, "t.scene").spheres.size() == kMaxSpheres);
    text += "sphere{center=(0,0,1)radius=1 color=(1,2,3)}\n";
    CHECK(MessageOf(text) == "t.scene:" + std::to_string(kMaxSpheres + 3) +
                                 ":1: error: too many spheres: a scene holds at most 10000");
}

TEST_CASE("scene file: good input") {
    SUBCASE("the book's Figure 2-10 text is the built-in scene") {
        const Scene scene =
            LoadSceneFile(CGFS_SOURCE_DIR "/chapter02_basic/scenes/figure_2_10.scene");
        CHECK(SameScene(scene, Figure2_10Scene()));
    }
    SUBCASE("every number form, read to the nearest double") {
        const Scene scene = ParseScene("viewport_size = +2E6 x .5\nprojection_plane_d = 3.\n"
                                       "sphere { center = (-1.5, 3e-8, 0.1) radius = 1e30 "
                                       "color = (0, 007, 255) }\n"
                                       "sphere { center = (-0, 1E+3, 0.30000000000000004) "
                                       "radius = 1e-30 color = (000, 1, 2) }\n",
                                       "t.scene");
        CHECK(scene.Vw == 2e6);
        CHECK(scene.Vh == 0.5);
        CHECK(scene.d == 3.0);
        REQUIRE(scene.spheres.size() == 2);
        CHECK(scene.spheres[0].center == glm::dvec3(-1.5, 3e-8, 0.1));
        CHECK(scene.spheres[0].radius == 1e30);
        CHECK(scene.spheres[0].color == Color{0, 7, 255});
        CHECK(scene.spheres[1].center == glm::dvec3(0, 1000, 0.30000000000000004));
        CHECK(std::signbit(scene.spheres[1].center.x));
        CHECK(scene.spheres[1].radius == 1e-30);
        CHECK(scene.spheres[1].color == Color{0, 1, 2});
        // More digits than a double holds: rounded to the nearest double.
        CHECK(
            ParseScene("viewport_size=1x1 projection_plane_d=0.1000000000000000055511151231257827",
                       "t.scene")
                .d == 0.1);
    }
    SUBCASE("1x1 equals 1 x 1; whitespace and comments are free between tokens") {
        const Scene tight = ParseScene("viewport_size=2x3 projection_plane_d=1", "t.scene");
        const Scene loose = ParseScene("# a scene\n\tviewport_size # width x height\n=\n 2\n x # "
                                       "中文\n3\nprojection_plane_d=1 # the end",
                                       "t.scene");
        CHECK(tight.Vw == 2);
        CHECK(tight.Vh == 3);
        CHECK(SameScene(tight, loose));
        CHECK(SameScene(tight, ParseScene("viewport_size = 2 x3 projection_plane_d = 1", "t")));
        CHECK(SameScene(tight, ParseScene("viewport_size = 2x 3 projection_plane_d = 1", "t")));
    }
    SUBCASE("CRLF line ends and a byte-order mark") {
        std::ifstream in(CGFS_SOURCE_DIR "/chapter02_basic/scenes/figure_2_10.scene");
        std::string crlf = "\xEF\xBB\xBF", line;
        while (std::getline(in, line))
            crlf += line + "\r\n";
        CHECK(SameScene(ParseScene(crlf, "t.scene"), Figure2_10Scene()));
    }
    SUBCASE("fields in any order; keys in any order") {
        const Scene scene =
            ParseScene("sphere { color = (1, 2, 3) radius = 2 center = (4, 5, 6) }\n"
                       "projection_plane_d = 1 sphere { radius = 3 center = (0, 0, 9) color = "
                       "(9, 8, 7) } viewport_size = 1 x 1",
                       "t.scene");
        REQUIRE(scene.spheres.size() == 2);
        CHECK(SameSphere(scene.spheres[0], Sphere{{4, 5, 6}, 2, {1, 2, 3}}));
        CHECK(SameSphere(scene.spheres[1], Sphere{{0, 0, 9}, 3, {9, 8, 7}}));
    }
    SUBCASE("zero spheres, and the optional background") {
        const Scene empty = ParseScene(kHeader, "t.scene");
        CHECK(empty.spheres.empty());
        CHECK(empty.background_color == Color{255, 255, 255});
        const Scene black =
            ParseScene(std::string(kHeader) + "background_color = (0, 0, 0)", "t.scene");
        CHECK(black.background_color == Color{0, 0, 0});
    }
}

TEST_CASE("scene file: reading the file") {
    const fs::path dir = FreshFolder("load");
    SUBCASE("a missing file") {
        const std::string path = (dir / "nope.scene").string();
        CHECK_THROWS_WITH_AS(LoadSceneFile(path),
                             (path + ": error: cannot open the scene file: No such file or "
                                     "directory")
                                 .c_str(),
                             SceneError);
    }
    SUBCASE("a folder") {
        CHECK_THROWS_WITH_AS(LoadSceneFile(dir.string()),
                             (dir.string() + ": error: is a folder, not a scene file").c_str(),
                             SceneError);
    }
    SUBCASE("a FIFO without a writer is refused, not waited on") {
        const fs::path fifo = dir / "fifo.scene";
        REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
        CHECK_THROWS_WITH_AS(
            LoadSceneFile(fifo.string()),
            (fifo.string() + ": error: is not a regular file, not a scene file").c_str(),
            SceneError);
    }
    SUBCASE("an unreadable file: reading fails after the open succeeds") {
        // /proc/self/mem opens, but reading address 0 fails, even for root.
        CHECK_THROWS_WITH_AS(
            LoadSceneFile("/proc/self/mem"),
            "/proc/self/mem: error: cannot read the scene file: Input/output error", SceneError);
    }
    SUBCASE("a file over 1 MiB is refused after reading one byte past the limit") {
        const fs::path big = dir / "big.scene";
        WriteFile(big, std::string(3 * kMaxSceneFileBytes, '#'));
        CHECK_THROWS_WITH_AS(LoadSceneFile(big.string()),
                             (big.string() + ": error: the file is larger than 1 MiB (3145728 "
                                             "bytes); a scene file holds at most 1048576 bytes")
                                 .c_str(),
                             SceneError);
    }
    SUBCASE("the file's name begins every message") {
        const fs::path bad = dir / "bad.scene";
        WriteFile(bad, "viewport_size = 1 x 1\nprojection_plane_d = 1\nsphere {\n");
        CHECK_THROWS_WITH_AS(LoadSceneFile(bad.string()),
                             (bad.string() + ":4:1: error: expected '}' to close the sphere "
                                             "opened at 3:8, found end of file")
                                 .c_str(),
                             SceneError);
    }
}

TEST_CASE("scene file: every shipped scene parses") {
    int count = 0;
    for (const char* folder : {"/chapter02_basic/scenes", "/chapter02_basic/scenes/extreme"}) {
        const fs::path dir = fs::path(CGFS_SOURCE_DIR) / fs::path(folder).relative_path();
        if (!fs::is_directory(dir))
            continue;
        for (const auto& entry : fs::directory_iterator(dir))
            if (entry.path().extension() == ".scene") {
                CAPTURE(entry.path().string());
                CHECK_NOTHROW(LoadSceneFile(entry.path().string()));
                ++count;
            }
    }
    CHECK(count >= 1);
}

namespace {

Canvas RenderFile(const char* name, int size) {
    Canvas canvas(size, size);
    Render(LoadSceneFile(std::string(CGFS_SOURCE_DIR "/chapter02_basic/scenes/") + name), canvas);
    return canvas;
}

long Count(const Canvas& canvas, Color color, int Sx_begin = 0, int Sx_end = -1) {
    long n = 0;
    for (int Sy = 0; Sy < canvas.Ch(); ++Sy)
        for (int Sx = Sx_begin; Sx < (Sx_end < 0 ? canvas.Cw() : Sx_end); ++Sx)
            n += canvas.At(Sx, Sy) == color;
    return n;
}

const Color kRed{255, 0, 0}, kGreen{0, 255, 0}, kBlue{0, 0, 255}, kGray{128, 128, 128};

} // namespace

TEST_CASE("scene file: the shipped scenes show what their comments say") {
    SUBCASE("only Vw / d sets the field of view: telephoto and telephoto_d are one picture") {
        const Canvas a = RenderFile("telephoto.scene", 120),
                     b = RenderFile("telephoto_d.scene", 120);
        CHECK(a.Pixels() == b.Pixels());
        CHECK(Count(a, kRed) > Count(RenderFile("figure_2_10.scene", 120), kRed));
    }
    SUBCASE(
        "wide: 90 degrees shows the spheres smaller (the red one, cut by the frame at 53, whole)") {
        CHECK(Count(RenderFile("wide.scene", 120), kRed) * 2 <
              Count(RenderFile("figure_2_10.scene", 120), kRed));
    }
    SUBCASE("crossing: red shows through the cut on the left only; blue, before the plane, never") {
        const Canvas c = RenderFile("crossing.scene", 120);
        CHECK(Count(c, kRed, 0, 60) > 0);
        CHECK(Count(c, kRed, 60, 120) == 0);
        CHECK(Count(c, kGray, 60, 120) > 0);
        CHECK(Count(c, kBlue) == 0);
        // The ray through the red sphere's pixels does meet the gray one first, at t < 1.
        const Scene scene = LoadSceneFile(CGFS_SOURCE_DIR "/chapter02_basic/scenes/crossing.scene");
        const Vec3<double> O(0, 0, 0), D(-1.3 / 1.9, 0, 1); // towards the red center
        const auto [t1, t2] = IntersectRaySphere(O, D, scene.spheres[0]);
        CHECK(t2 < 1);
        CHECK(t1 > 1);
        CHECK(TraceRay(O, D, 1.0, std::numeric_limits<double>::infinity(), scene) == kRed);
        CHECK(TraceRay(O, D, 0.0, std::numeric_limits<double>::infinity(), scene) == kGray);
    }
    SUBCASE("behind: the sphere at t < 0 is never drawn, though the equation meets it") {
        const Canvas c = RenderFile("behind.scene", 120);
        CHECK(Count(c, kRed) == 0);
        CHECK(Count(c, kGreen) > 0);
        const Scene scene = LoadSceneFile(CGFS_SOURCE_DIR "/chapter02_basic/scenes/behind.scene");
        const double inf = std::numeric_limits<double>::infinity();
        CHECK(TraceRay(Vec3<double>(0, 0, 0), Vec3<double>(0, 0, 1), -inf, inf, scene) == kRed);
    }
}

TEST_CASE("scene file: docs/scenes.md shows each scene's text and its render") {
    std::ifstream in(CGFS_SOURCE_DIR "/docs/scenes.md");
    std::ostringstream doc;
    doc << in.rdbuf();
    int count = 0;
    for (const auto& entry :
         fs::directory_iterator(fs::path(CGFS_SOURCE_DIR) / "chapter02_basic" / "scenes")) {
        if (entry.path().extension() != ".scene")
            continue;
        const std::string name = entry.path().stem().string();
        CAPTURE(name);
        std::ifstream file(entry.path(), std::ios::binary);
        std::ostringstream text;
        text << file.rdbuf();
        CHECK(doc.str().find("```\n" + text.str() + "```\n") != std::string::npos);
        const std::string image = "images/scene_" + name + ".png";
        CHECK(doc.str().find("<img src=\"" + image + "\"") != std::string::npos);
        const Canvas shown = ReadPNG(CGFS_SOURCE_DIR "/docs/" + image);
        Canvas rendered(300, 300);
        Render(LoadSceneFile(entry.path().string()), rendered);
        CHECK(shown.Pixels() == rendered.Pixels());
        ++count;
    }
    CHECK(count == 6);
}

TEST_CASE("scene file: LF, CRLF and a lone CR each end a line") {
    const std::string lines[] = {"viewport_size = 1 x 1", "# a comment on line 2",
                                 "projection_plane_d = 1",
                                 "sphere { center = (0, 0, 3) radius = 1 color = (1, 2, 3) }"};
    for (const char* end : {"\n", "\r\n", "\r"}) {
        CAPTURE(std::string(end) == "\r" ? "CR" : std::string(end) == "\n" ? "LF" : "CRLF");
        std::string text;
        for (const std::string& line : lines)
            text += line + end;
        // The comment ends at the line's end, so the sphere after it is read.
        const Scene scene = ParseScene(text, "t.scene");
        REQUIRE(scene.spheres.size() == 1);
        CHECK(scene.d == 1);
        // Positions count the same lines: an error on line 5 is on line 5.
        CHECK(MessageOf(text + "radius = 2" + end) ==
              "t.scene:5:1: error: 'radius' is a sphere field; it belongs inside sphere { ... }");
    }
    // A file that mixes them reads the same way.
    const std::string mixed = "viewport_size = 1 x 1\r# one\nprojection_plane_d = 1\r\n# two\r"
                              "sphere { center = (0, 0, 3) radius = 1 color = (1, 2, 3) }\n!";
    CHECK(MessageOf(mixed) == "t.scene:6:1: error: expected a key (viewport_size, "
                              "projection_plane_d, background_color or sphere), found '!'");
    // The text checks (NUL, UTF-8) count lines alike.
    CHECK(MessageOf(std::string("# a\r# b\r\n# c\0", 13)) ==
          "t.scene:3:4: error: the file holds a NUL byte; a scene is text");
}

TEST_CASE("scene file: invisible and look-alike characters are named by code point") {
    const std::string expected_key = "error: expected a key (viewport_size, projection_plane_d, "
                                     "background_color or sphere), found ";
    struct Case {
        std::string bytes, shown;
    };
    const Case cases[] = {
        {"\xC2\xA0", "U+00A0 (no-break space)"},
        {"\xEF\xBB\xBF", "U+FEFF (BOM, zero width no-break space)"},
        {"\xC2\x85", "U+0085 (NEL, next line)"},
        {"\xE2\x80\xA8", "U+2028 (line separator)"},
        {"\xC2\x9B", "U+009B (C1 control, CSI)"},
        {"\xE2\x80\xAE", "U+202E (right-to-left override)"},
        {"\x1B", "U+001B (control character)"},
        {"\xE4\xB8\x80 ", "U+4E00"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.shown);
        const std::string message = MessageOf(std::string(kHeader) + c.bytes + "sphere\n");
        CHECK(message == "t.scene:3:1: " + expected_key + c.shown);
        // Nothing but printable ASCII reaches the terminal.
        CHECK(std::all_of(message.begin(), message.end(),
                          [](char ch) { return ch >= 0x20 && ch < 0x7F; }));
    }
    // A Cyrillic 'е' inside a key is named, not taken for the end of the word.
    CHECK(MessageOf(std::string(kHeader) + "sph\xD0\xB5re {\n") ==
          "t.scene:3:1: error: 'sph\\u0435re' contains U+0435 (Cyrillic small letter ie)");
    CHECK(MessageOf(SphereWith("    r\xCE\xB1"
                               "dius = 1\n")) ==
          "t.scene:4:5: error: 'r\\u03b1dius' contains U+03B1 (Greek small letter alpha)");
    // A no-break space pasted between '=' and a number.
    CHECK(MessageOf("viewport_size =\xC2\xA0"
                    "1 x 1\n") ==
          "t.scene:1:16: error: expected a number for 'viewport_size', found U+00A0 (no-break "
          "space)");
}

TEST_CASE("scene file: a file name with a control character is written escaped") {
    auto message = [](const std::string& name) {
        try {
            ParseScene("", name);
        } catch (const SceneError& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    const std::string rest = ": error: the file is empty; a scene needs at least viewport_size "
                             "and projection_plane_d";
    CHECK(message("a\nb.scene") == "a\\nb.scene" + rest);
    CHECK(message("a\x1b[31m.scene") == "a\\x1b[31m.scene" + rest);
    CHECK(message("\xff.scene") == "\\xff.scene" + rest);
    CHECK(message("caf\xC3\xA9 scene") == "caf\xC3\xA9 scene" + rest); // valid text as it is
}

TEST_CASE("scene file: each number's place and text are kept beside the scene") {
    ScenePlaces places;
    const Scene scene = ParseScene("viewport_size = 2 x 1.5\nprojection_plane_d = 1e-3\n"
                                   "sphere {\n  center = (0.1, -2, 3)\n  radius = 0.30\n"
                                   "  color = (1, 2, 3)\n}\n",
                                   "t.scene", &places);
    CHECK(scene.d == 1e-3);
    CHECK(places.Vw.line == 1);
    CHECK(places.Vw.col == 17);
    CHECK(places.Vh.col == 21);
    CHECK(places.Vh.text == "1.5");
    CHECK(places.d.line == 2);
    CHECK(places.d.text == "1e-3");
    REQUIRE(places.spheres.size() == 1);
    CHECK(places.spheres[0][0].text == "0.1");
    CHECK(places.spheres[0][1].col == 18);
    CHECK(places.spheres[0][3].line == 5);
    CHECK(places.spheres[0][3].col == 12);
    CHECK(places.spheres[0][3].text == "0.30");
}
