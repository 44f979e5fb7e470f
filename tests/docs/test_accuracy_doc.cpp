// docs/accuracy.md, written by bench/accuracy_study: every pixel count it prints
// must be what the code renders now (its timings are not checked).

#include "chapter02_basic/exact/render_exact.h"
#include "chapter02_basic/program/scene_file.h"
#include "chapter02_basic/variants/variant.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

using namespace cgfs;

namespace {

const std::string kDoc = CGFS_SOURCE_DIR "/docs/accuracy.md";
const std::string kExtremeDir = CGFS_SOURCE_DIR "/chapter02_basic/scenes/extreme";
const std::string kCountColumn = "pixels differing from exact";

// A count as the page prints it: a number of pixels, or "refused".
struct Count {
    std::optional<long> pixels; // empty: refused
    int line;
};

struct Section {
    std::string scene;
    int size = 0;
    std::map<std::string, Count> counts; // by Name(variant)
};

// "input rounding + arithmetic", as the split table prints a count.
struct Split {
    std::optional<long> input, arithmetic; // empty: refused
    int line;
};

struct Page {
    std::vector<Section> sections;                                   // "### scene, N x N" tables
    std::map<std::string, std::map<std::string, Count>> at_a_glance; // scene -> variant -> count
    std::map<std::string, std::map<std::string, Split>> split;       // scene -> variant -> split
    int long_double_digits = 0; // the long double the page was measured with ("N-bit")
};

std::vector<std::string> Cells(const std::string& row) {
    std::vector<std::string> cells;
    std::stringstream in(row);
    std::string cell;
    std::getline(in, cell, '|'); // before the first '|'
    while (std::getline(in, cell, '|')) {
        const auto first = cell.find_first_not_of(' ');
        const auto last = cell.find_last_not_of(' ');
        cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
    }
    return cells;
}

// Parsed by hand: std::regex draws GCC 12 -Wmaybe-uninitialized under the sanitizers.
bool IsDigits(const std::string& s) {
    return !s.empty() && s.size() < 10 && s.find_first_not_of("0123456789") == std::string::npos;
}

// "### scene, N x N": the scene and N, or nothing.
std::optional<std::pair<std::string, int>> Heading(const std::string& line) {
    if (line.rfind("### ", 0) != 0)
        return std::nullopt;
    const std::size_t comma = line.find(", ", 4);
    const std::size_t x = line.find(" x ", comma == std::string::npos ? 0 : comma);
    if (comma == std::string::npos || x == std::string::npos)
        return std::nullopt;
    const std::string w = line.substr(comma + 2, x - comma - 2), h = line.substr(x + 3);
    if (!IsDigits(w) || w != h)
        return std::nullopt;
    return std::pair{line.substr(4, comma - 4), std::stoi(w)};
}

// "| [scene](#anchor) | ...": the scene, or nothing.
std::optional<std::string> GlanceScene(const std::string& line) {
    if (line.rfind("| [", 0) != 0)
        return std::nullopt;
    const std::size_t end = line.find("](#");
    if (end == std::string::npos)
        return std::nullopt;
    return line.substr(3, end - 3);
}

Count ParseCount(const std::string& cell, int line) {
    if (cell == "refused")
        return {std::nullopt, line};
    REQUIRE_MESSAGE(IsDigits(cell),
                    "docs/accuracy.md:" << line << ": not a pixel count: '" << cell << "'");
    return {std::stol(cell), line};
}

Split ParseSplit(const std::string& cell, int line) {
    if (cell == "refused")
        return {std::nullopt, std::nullopt, line};
    const std::size_t plus = cell.find(" + ");
    REQUIRE_MESSAGE(plus != std::string::npos,
                    "docs/accuracy.md:" << line << ": not 'input + arithmetic': '" << cell << "'");
    return {ParseCount(cell.substr(0, plus), line).pixels,
            ParseCount(cell.substr(plus + 3), line).pixels, line};
}

bool IsVariantName(const std::string& name) {
    for (const Variant& v : AllVariants())
        if (Name(v) == name)
            return true;
    return false;
}

Page ParsePage() {
    std::ifstream in(kDoc);
    REQUIRE_MESSAGE(in, kDoc << " is missing; regenerate it (see bench/accuracy/)");
    Page page;
    std::vector<std::string> glance_columns;
    bool in_split = false; // inside "Input rounding and arithmetic, at a glance"
    std::size_t count_column = 0, columns = 0; // of the current section's table
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        number++;
        if (line.rfind("## ", 0) == 0)
            in_split = line == "## Input rounding and arithmetic, at a glance";
        if (line.rfind("- **long double** (", 0) == 0) {
            const std::size_t bit = line.find("-bit significand");
            REQUIRE(bit != std::string::npos);
            const std::size_t digits = line.find_last_not_of("0123456789", bit - 1) + 1;
            page.long_double_digits = std::stoi(line.substr(digits, bit - digits));
        }
        if (const auto heading = Heading(line)) {
            page.sections.push_back({heading->first, heading->second, {}});
        } else if (line.rfind("| scene |", 0) == 0) {
            glance_columns = Cells(line);
        } else if (in_split && line.rfind("| ", 0) == 0 && line.rfind("|---", 0) != 0) {
            const std::vector<std::string> cells = Cells(line);
            REQUIRE(cells.size() == glance_columns.size());
            for (std::size_t i = 1; i < cells.size(); i++)
                page.split[cells[0]][glance_columns[i]] = ParseSplit(cells[i], number);
        } else if (const auto scene = GlanceScene(line)) {
            const std::vector<std::string> cells = Cells(line);
            REQUIRE(cells.size() == glance_columns.size());
            for (std::size_t i = 1; i < cells.size(); i++)
                page.at_a_glance[*scene][glance_columns[i]] = ParseCount(cells[i], number);
        } else if (!page.sections.empty() && line.rfind("| variant |", 0) == 0) {
            const std::vector<std::string> header = Cells(line);
            const auto column = std::find(header.begin(), header.end(), kCountColumn);
            // Other tables (the conclusions' costs) have no counts; the coverage test
            // notices a section whose counts went missing.
            count_column = std::size_t(column - header.begin());
            columns = column == header.end() ? 0 : header.size();
        } else if (!page.sections.empty() && line.rfind("| ", 0) == 0) {
            const std::vector<std::string> cells = Cells(line);
            if (cells.size() == columns && IsVariantName(cells[0]))
                page.sections.back().counts[cells[0]] = ParseCount(cells[count_column], number);
        }
    }
    return page;
}

// A scene of the page as written (the built-in one has no text).
WrittenScene SceneNamed(const std::string& name) {
    if (name == "figure_2_10")
        return Figure2_10Scene();
    return LoadWrittenScene(kExtremeDir + "/" + name + ".scene");
}

// The scene with every number rounded to float, as the float variants compute with it.
Scene RoundedToFloat(Scene scene) {
    const auto to_float = [](double& v) { v = static_cast<double>(static_cast<float>(v)); };
    for (double* v : {&scene.Vw, &scene.Vh, &scene.d})
        to_float(*v);
    for (Sphere& s : scene.spheres) {
        for (int k = 0; k < 3; ++k)
            to_float(s.center[k]);
        to_float(s.radius);
    }
    return scene;
}

// Of the pixels where image differs from exact, those where used (the exact image of the
// numbers the variant computes with) differs from exact too: the input's rounding.
long InputRounding(const Canvas& image, const Canvas& exact, const Canvas& used) {
    long count = 0;
    for (int Sy = 0; Sy < exact.Ch(); Sy++)
        for (int Sx = 0; Sx < exact.Cw(); Sx++)
            count +=
                !(image.At(Sx, Sy) == exact.At(Sx, Sy)) && !(used.At(Sx, Sy) == exact.At(Sx, Sy));
    return count;
}

std::string Show(const std::optional<long>& pixels) {
    return pixels ? std::to_string(*pixels) : "refused";
}

} // namespace

TEST_CASE("docs/accuracy.md covers every scene and every variant") {
    const Page page = ParsePage();
    std::vector<std::string> expected = {"figure_2_10"};
    for (const auto& entry : std::filesystem::directory_iterator(kExtremeDir))
        if (entry.path().extension() == ".scene")
            expected.push_back(entry.path().stem().string());
    for (const std::string& scene : expected) {
        CAPTURE(scene);
        const Section* section = nullptr;
        for (const Section& s : page.sections)
            if (s.scene == scene)
                section = &s;
        REQUIRE(section != nullptr);
        CHECK(page.at_a_glance.count(scene) == 1);
        for (const Variant& v : AllVariants()) {
            CAPTURE(Name(v));
            CHECK(section->counts.count(Name(v)) == 1);
            REQUIRE(page.at_a_glance.count(scene) == 1);
            CHECK(page.at_a_glance.at(scene).count(Name(v)) == 1);
            REQUIRE(page.split.count(scene) == 1);
            CHECK(page.split.at(scene).count(Name(v)) == 1);
        }
    }
    CHECK(page.sections.size() == expected.size());
}

TEST_SUITE("slow") {
    TEST_CASE("docs/accuracy.md: every pixel count is what the code renders now") {
        const Page page = ParsePage();
        REQUIRE(!page.sections.empty());
        REQUIRE(page.long_double_digits > 0); // the page says which long double it measured
        for (const Section& section : page.sections) {
            CAPTURE(section.scene);
            CAPTURE(section.size);
            const WrittenScene s = SceneNamed(section.scene);
            const Scene& scene = s.scene;
            Canvas exact(section.size, section.size), of_doubles(section.size, section.size),
                of_floats(section.size, section.size);
            RenderExact(s, exact);
            RenderExact(scene, of_doubles);
            if (!CheckRange({Precision::float_, Quadratic::book}, scene))
                RenderExact(RoundedToFloat(scene), of_floats);
            for (const Variant& variant : AllVariants()) {
                CAPTURE(Name(variant));
                const auto row = section.counts.find(Name(variant));
                REQUIRE(row != section.counts.end());
                // Another long double renders other pixels: its rows hold where it was measured.
                if (variant.precision == Precision::long_double &&
                    page.long_double_digits != std::numeric_limits<long double>::digits) {
                    MESSAGE("long double here has a " << std::numeric_limits<long double>::digits
                                                      << "-bit significand, the page's "
                                                      << page.long_double_digits
                                                      << ": its long-double rows are not checked");
                    continue;
                }
                CAPTURE(row->second.line);
                std::optional<long> now, input;
                if (!CheckRange(variant, scene)) {
                    Canvas canvas(section.size, section.size);
                    RenderVariant(variant, s, canvas);
                    now = DifferingPixels(canvas, exact);
                    input = InputRounding(canvas, exact,
                                          variant.precision == Precision::exact    ? exact
                                          : variant.precision == Precision::float_ ? of_floats
                                                                                   : of_doubles);
                }
                CHECK(Show(row->second.pixels) == Show(now));
                // The table at a glance prints the same count, and the split adds up to it.
                CHECK(Show(page.at_a_glance.at(section.scene).at(Name(variant)).pixels) ==
                      Show(now));
                const Split& split = page.split.at(section.scene).at(Name(variant));
                CAPTURE(split.line);
                CHECK(Show(split.input) == Show(input));
                if (now && input && split.arithmetic)
                    CHECK(*split.arithmetic == *now - *input);
            }
        }
    }
}
