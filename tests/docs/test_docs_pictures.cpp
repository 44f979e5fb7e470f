// Every picture docs/tools/pictures.txt lists is still what chapter02_basic renders
// with its arguments (docs/tools/make_pictures.sh makes them).

#include "chapter02_basic/program/app.h"
#include "common/image_file.h"

#include "tests/file_text.h"
#include "tests/fresh_folder.h"

#include <doctest/doctest.h>

#include <fstream>
#include <sstream>

using namespace cgfs;

TEST_CASE("docs pictures: each is what its arguments render") {
    std::ifstream list(CGFS_SOURCE_DIR "/docs/tools/pictures.txt");
    REQUIRE(list);
    const auto dir = FreshFolder("pictures");
    int checked = 0;
    for (std::string line; std::getline(list, line);) {
        std::istringstream words(line);
        std::string file;
        if (!(words >> file) || file[0] == '#')
            continue;
        CAPTURE(file);
        std::vector<std::string> args;
        std::optional<std::pair<int, int>> mark;
        for (std::string w; words >> w;) {
            if (w == "mark") {
                std::string xy;
                words >> xy;
                mark = std::pair{std::stoi(xy.substr(0, xy.find(','))),
                                 std::stoi(xy.substr(xy.find(',') + 1))};
                continue;
            }
            // Scene paths are relative to the repository.
            args.push_back(w.find(".scene") != std::string::npos ? CGFS_SOURCE_DIR "/" + w : w);
        }
        const bool svg = file.size() > 4 && file.compare(file.size() - 4, 4, ".svg") == 0;
        const std::string rendered = (dir / (svg ? "rendered.svg" : "rendered.png")).string();
        args.insert(args.end(), {"-o", rendered});
        std::ostringstream out, err;
        REQUIRE(RunCommandLine(args, out, err,
                               [](const WrittenScene&, const Options&) { return 1; }) == 0);
        if (svg) { // a diagram: the same document, byte for byte
            CHECK(Slurp(rendered) == Slurp(CGFS_SOURCE_DIR "/docs/images/" + file));
            ++checked;
            continue;
        }
        const Canvas want = ReadPNG(rendered);
        const Canvas shown = ReadPNG(CGFS_SOURCE_DIR "/docs/images/" + file);
        REQUIRE(shown.Cw() == want.Cw());
        REQUIRE(shown.Ch() == want.Ch());
        long differing = 0, ring = 0;
        for (int Sy = 0; Sy < want.Ch(); ++Sy)
            for (int Sx = 0; Sx < want.Cw(); ++Sx) {
                // The ring around the marked pixel lies within 15 pixels of it.
                const bool near_mark = mark &&
                                       std::abs(Sx - ScreenX(want.Cw(), mark->first)) <= 15 &&
                                       std::abs(Sy - ScreenY(want.Ch(), mark->second)) <= 15;
                if (near_mark)
                    ring += shown.At(Sx, Sy) == Color{255, 0, 255};
                else
                    differing += !(shown.At(Sx, Sy) == want.At(Sx, Sy));
            }
        CHECK(differing == 0);
        if (mark) {
            CHECK(ring > 20);
            // The marked pixel itself is inside the ring, untouched.
            CHECK(shown.At(ScreenX(want.Cw(), mark->first), ScreenY(want.Ch(), mark->second)) ==
                  want.At(ScreenX(want.Cw(), mark->first), ScreenY(want.Ch(), mark->second)));
        }
        ++checked;
    }
    CHECK(checked >= 11);
}
