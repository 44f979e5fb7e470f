// docs/performance.md's image claims, rendered again: every row of "The images are the same"
// with the ladder's own step (bench/performance/ladder.h), against its reference. Never its
// timings.

#include "bench/performance/ladder.h"
#include "chapter02_basic/program/scene_file.h"

#include <doctest/doctest.h>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

using namespace cgfs;

TEST_CASE("performance doc: every image claim still holds") {
    std::ifstream page(CGFS_SOURCE_DIR "/docs/performance.md");
    REQUIRE(page);
    const std::map<std::string, std::string> files = {
        {"figure_2_10", CGFS_SOURCE_DIR "/chapter02_basic/scenes/figure_2_10.scene"},
        {"random_2000", CGFS_SOURCE_DIR "/bench/scenes/random_2000.scene"}};
    const std::regex row(R"(^\| (.+) \| (\w+) \| (\d+) x (\d+) \| (\d+) \|$)");
    std::string line;
    bool in_section = false;
    int claims = 0;
    std::map<std::string, Canvas> references; // by scene, size and kind
    while (std::getline(page, line)) {
        if (line.rfind("## ", 0) == 0)
            in_section = line == "## The images are the same";
        std::smatch m;
        if (!in_section || !std::regex_match(line, m, row))
            continue;
        CAPTURE(line);
        const LadderStep& step = LadderStepNamed(m[1]);
        REQUIRE(files.count(m[2]) == 1);
        const WrittenScene scene = LoadWrittenScene(files.at(m[2]));
        const int Cw = std::stoi(m[3]), Ch = std::stoi(m[4]);
        const std::string key = std::string(m[2]) + " " + std::string(m[3]) + " " +
                                std::string(m[4]) + (step.exact ? " exact" : " double");
        if (references.count(key) == 0) {
            Canvas reference(Cw, Ch);
            RenderReference(step, scene, reference);
            references.emplace(key, reference);
        }
        Canvas image(Cw, Ch);
        step.render(scene, image);
        CHECK(DifferingPixels(references.at(key), image) == std::stol(m[5]));
        ++claims;
    }
    // Every step but the two references, on both scenes.
    CHECK(claims == 2 * (static_cast<int>(Ladder().size()) - 2));
}
