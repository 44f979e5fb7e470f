// docs/square.md's counts for Figure 2-10, rendered again: the pixels each double/book fill
// paints other than the certified predominant color, the unsettled squares, the rounding line,
// and the walk's sentence that quotes the corner ray's count. Never its timings.

#include "chapter02_basic/square/render_fill.h"

#include <doctest/doctest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

using namespace cgfs;

namespace {

std::string Read(const std::string& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

} // namespace

TEST_CASE("square doc: Figure 2-10's counts still hold, and the walk quotes them") {
    const std::string page = Read(CGFS_SOURCE_DIR "/docs/square.md");
    REQUIRE_MESSAGE(!page.empty(), "docs/square.md is missing; regenerate it (bench/square/)");
    const std::size_t from = page.find("### figure_2_10 (");
    REQUIRE(from != std::string::npos);
    const std::size_t to = page.find("\n### ", from + 1);
    const std::string section = page.substr(from, to - from);
    std::smatch m;
    REQUIRE(std::regex_search(section, m, std::regex(R"(### figure_2_10 \((\d+) x \d+\))")));
    const int C = std::stoi(m[1]);
    const WrittenScene scene(Figure2_10Scene());
    Canvas predominant(C, C), exact(C, C), book(C, C);
    FillStats stats;
    RenderFill({FillKind::predominant}, {}, scene, predominant, {}, &stats);
    RenderVariant({Precision::exact}, scene, exact);
    RenderVariant({}, scene, book);
    int rows = 0;
    const std::regex row(R"(\| (corner|center|\d+x\d+) \| [0-9.]+ \| (\d+) \|)");
    for (auto it = std::sregex_iterator(section.begin(), section.end(), row);
         it != std::sregex_iterator(); ++it) {
        const Fill fill = ParseFill((*it)[1]).value();
        CAPTURE(Name(fill));
        if (fill.kind == FillKind::grid && fill.n > 4)
            continue; // 8x8 and 16x16 take a while; 2x2 and 4x4 check the same code
        Canvas canvas(C, C);
        RenderFill(fill, {}, scene, canvas);
        CHECK(std::to_string(DifferingPixels(canvas, predominant)) == (*it)[2].str());
        ++rows;
    }
    CHECK(rows == 4);
    CHECK(section.find("| certified predominant | ") != std::string::npos);
    CHECK(std::regex_search(
        section, m, std::regex(R"(\| certified predominant \| [0-9.]+ \| (\d+) unsettled)")));
    CHECK(m[1].str() == std::to_string(stats.undecided_squares));
    const long rounding = DifferingPixels(book, exact);
    CHECK(section.find("one-ray image in " + std::to_string(rounding) + " pixel") !=
          std::string::npos);
    // The walk's "Beyond the book" quotes the corner ray's count at 600 x 600.
    if (C == 600) {
        Canvas corner(C, C);
        RenderFill({FillKind::corner}, {}, scene, corner);
        const std::string digits = std::to_string(DifferingPixels(corner, predominant));
        std::string n; // 1,234 as the page writes it
        for (std::size_t i = 0; i < digits.size(); ++i) {
            if (i > 0 && (digits.size() - i) % 3 == 0)
                n += ',';
            n += digits[i];
        }
        const std::string sentence = "paints " + n + " of the 360,000 pixels";
        CHECK_MESSAGE(Read(CGFS_SOURCE_DIR "/docs/chapter02.md").find(sentence) !=
                          std::string::npos,
                      "docs/chapter02.md should say the book's ray " << sentence);
    }
}
