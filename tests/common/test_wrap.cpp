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

TEST_CASE("wrap: a word longer than a line is cut between characters, UTF-8 kept whole") {
    CHECK(WrapText("abcdefghij", 4, 10) == Lines{"abcd", "efgh", "ij"});
    CHECK(WrapText("x abcdefgh", 4, 10) == Lines{"x", "abcd", "efgh"});
    // Each of these is one character of two bytes: a line holds three of them.
    CHECK(WrapText("\u00e9\u00e9\u00e9\u00e9", 3, 10) == Lines{"\u00e9\u00e9\u00e9", "\u00e9"});
}

TEST_CASE("wrap: stops at max_lines, however long the text") {
    // A rational of four million digits, as a hostile scene's probe can print.
    const std::string digits(4'000'000, '7');
    const Lines lines = WrapText("a = " + digits + "/3", 80, 6);
    REQUIRE(lines.size() == 6);
    CHECK(lines[0] == "a =");
    CHECK(lines[1] == std::string(80, '7'));
    CHECK(lines[5] == std::string(80, '7'));
}
