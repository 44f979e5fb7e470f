// PNG and PPM files: the bytes written, the round trip, and failures that leave nothing.

#include "common/image_file.h"

#include "tests/file_text.h"
#include "tests/fresh_folder.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace cgfs;
namespace fs = std::filesystem;

namespace {

Canvas TwoByOne() {
    Canvas c(2, 1);
    c.PutPixel(-1, 0, {255, 0, 0});
    c.PutPixel(0, 0, {0, 10, 200});
    return c;
}

} // namespace

TEST_CASE("image files") {
    SUBCASE("the format follows the extension") {
        CHECK(ImageFormatOf("a.png") == ImageFormat::png);
        CHECK(ImageFormatOf("dir/B.PPM") == ImageFormat::ppm);
        CHECK_FALSE(ImageFormatOf("a.jpg"));
        CHECK_FALSE(ImageFormatOf(".png"));
        CHECK_FALSE(ImageFormatOf("png"));
    }
    SUBCASE("binary PPM: header, then RGB rows from the top") {
        const fs::path dir = FreshFolder("ppm");
        WriteImage((dir / "x.ppm").string(), TwoByOne());
        CHECK(Slurp(dir / "x.ppm") == std::string("P6\n2 1\n255\n\xff\x00\x00\x00\x0a\xc8", 17));
    }
    SUBCASE("PNG round trip") {
        const fs::path dir = FreshFolder("png");
        WriteImage((dir / "x.png").string(), TwoByOne());
        const Canvas back = ReadPNG((dir / "x.png").string());
        CHECK(back.Pixels() == TwoByOne().Pixels());
        CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}) == 1);
        // A file that is no PNG: libpng's reason, after the file's name.
        std::ofstream(dir / "not.png") << "P6\n1 1\n255\nabc";
        CHECK_THROWS_AS(ReadPNG((dir / "not.png").string()), ImageFileError);
        try {
            ReadPNG((dir / "not.png").string());
        } catch (const ImageFileError& e) {
            CHECK(std::string(e.what()).rfind((dir / "not.png").string() + ": ", 0) == 0);
            CHECK(std::string(e.what()).size() > (dir / "not.png").string().size() + 2);
        }
    }
    SUBCASE("a missing folder: the path and the system's reason, no file") {
        const fs::path dir = FreshFolder("missing");
        const std::string path = (dir / "no" / "x.png").string();
        CHECK_THROWS_WITH_AS(WriteImage(path, TwoByOne()),
                             (path + ": No such file or directory").c_str(), ImageFileError);
        CHECK(fs::is_empty(dir));
    }
}
