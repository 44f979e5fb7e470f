// WrapText: the strip's lines break at spaces, in time linear in the text.

#include "common/wrap.h"

#include <doctest/doctest.h>

#include <string>
#include <vector>

using namespace cgfs;
using Lines = std::vector<std::string>;

TEST_CASE("wrap: at spaces, never inside a word that fits a line") {
    CHECK(WrapText("white 0, light blue 1, blue 2", 12, 10) ==
          Lines{"white 0,", "light blue", "1, blue 2"});
    CHECK(WrapText("color (255, 0, 0)", 11, 10) == Lines{"color (255,", "0, 0)"});
    CHECK(WrapText("short", 80, 10) == Lines{"short"});
    CHECK(WrapText("", 80, 10).empty());
    CHECK(WrapText("a b", 0, 10).empty());
}

TEST_CASE("wrap: a word longer than a line keeps its ends around \"...\", UTF-8 kept whole") {
    CHECK(WrapText("abcdefghij", 7, 10) == Lines{"ab...ij"});
    CHECK(WrapText("abcdefghij", 8, 10) == Lines{"ab...hij"});
    CHECK(WrapText("x abcdefghij y", 8, 10) == Lines{"x", "ab...hij", "y"});
    // A long path keeps its file name and its place: the error's words stay whole.
    const std::string path = "/home/reader/" + std::string(300, 'd') + "/live.scene:10:16:";
    const Lines lines = WrapText(path + " error: expected a number", 40, 10);
    CHECK(lines == Lines{"/home/reader/ddddd...d/live.scene:10:16:", "error: expected a number"});
    // Each of these is one character of two bytes.
    CHECK(WrapText("\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9", 5, 10) ==
          Lines{"\u00e9...\u00e9"});
}

TEST_CASE("wrap: linear in the text, and stops at max_lines") {
    // A rational of four million digits, as a hostile scene's probe can print.
    const std::string digits(4'000'000, '7');
    const Lines lines = WrapText("a = " + digits + "/3", 80, 6);
    REQUIRE(lines.size() == 2);
    CHECK(lines[0] == "a =");
    CHECK(lines[1] == std::string(38, '7') + "..." + std::string(37, '7') + "/3");
    CHECK(WrapText(std::string(100, 'x') + " y z", 80, 1).size() == 1);
}
