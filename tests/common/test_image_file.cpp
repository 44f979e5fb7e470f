// PNG and PPM files: the bytes written, the round trip, and failures that leave nothing.

#include "common/image_file.h"

#include "tests/file_text.h"
#include "tests/fresh_folder.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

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
    SUBCASE("a missing folder: the path, the folder and the system's reason, no file") {
        const fs::path dir = FreshFolder("missing");
        const std::string path = (dir / "no" / "x.png").string();
        CHECK_THROWS_WITH_AS(WriteImage(path, TwoByOne()),
                             (path + ": cannot open the folder '" + (dir / "no").string() +
                              "': No such file or directory")
                                 .c_str(),
                             ImageFileError);
        CHECK(fs::is_empty(dir));
    }
}

namespace {

std::vector<std::string> Names(const fs::path& dir) {
    std::vector<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

struct stat StatOf(const fs::path& path) {
    struct stat info {};
    REQUIRE(::stat(path.c_str(), &info) == 0);
    return info;
}

} // namespace

TEST_CASE("image files: the folder is opened once") {
    // Moved while the image is written: the image lands in the moved folder, under its name,
    // and no temporary is left in either folder.
    const fs::path dir = FreshFolder("moved");
    fs::create_directory(dir / "out");
    {
        ImageFileWriter writer((dir / "out" / "x.png").string());
        fs::rename(dir / "out", dir / "out.moved");
        fs::create_directory(dir / "out");
        writer.Write(TwoByOne());
        writer.Commit();
    }
    CHECK(Names(dir / "out.moved") == std::vector<std::string>{"x.png"});
    CHECK(fs::is_empty(dir / "out"));
    CHECK(ReadPNG((dir / "out.moved" / "x.png").string()).Pixels() == TwoByOne().Pixels());
    SUBCASE("a writer given up removes its temporary from the moved folder too") {
        {
            ImageFileWriter writer((dir / "out" / "y.png").string());
            fs::rename(dir / "out", dir / "out.gone");
        }
        CHECK(fs::is_empty(dir / "out.gone"));
    }
}

TEST_CASE("image files: what replacing a file keeps and refuses") {
    const fs::path dir = FreshFolder("replace");
    const fs::path file = dir / "x.ppm";
    const std::string old_bytes = "old image";
    const auto reset = [&](fs::perms perms) {
        fs::remove(file);
        std::ofstream(file) << old_bytes;
        fs::permissions(file, perms);
    };
    SUBCASE("a write-protected file is refused, as the shell refuses it; --force replaces it") {
        reset(fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
        CHECK_THROWS_WITH_AS(WriteImage(file.string(), TwoByOne()),
                             (file.string() + ": the file is write-protected (--force replaces "
                                              "it); it is left as it is")
                                 .c_str(),
                             ImageFileError);
        CHECK(Slurp(file) == old_bytes);
        CHECK(Names(dir) == std::vector<std::string>{"x.ppm"});
        WriteImage(file.string(), TwoByOne(), Replace::any);
        CHECK(Slurp(file).rfind("P6\n2 1\n", 0) == 0);
        CHECK((StatOf(file).st_mode & 07777) == 0444);
    }
    SUBCASE("the permissions are kept, without setuid, setgid or sticky bits") {
        reset(fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
              fs::perms::set_uid | fs::perms::set_gid | fs::perms::sticky_bit);
        REQUIRE((StatOf(file).st_mode & 07000) != 0);
        WriteImage(file.string(), TwoByOne());
        CHECK((StatOf(file).st_mode & 07777) == 0750);
    }
    SUBCASE("the owner is kept where the process may set it") {
        reset(fs::perms::owner_read | fs::perms::owner_write);
        if (::geteuid() != 0) {
            MESSAGE("not root: only root may give a file to another user");
            return;
        }
        REQUIRE(::chown(file.c_str(), 65534, 65534) == 0);
        WriteImage(file.string(), TwoByOne());
        CHECK(StatOf(file).st_uid == 65534);
        CHECK(StatOf(file).st_gid == 65534);
    }
    SUBCASE("a hard link keeps the old image: the name is replaced, not the file") {
        reset(fs::perms::owner_read | fs::perms::owner_write);
        fs::create_hard_link(file, dir / "link.ppm");
        WriteImage(file.string(), TwoByOne());
        CHECK(Slurp(dir / "link.ppm") == old_bytes);
        CHECK(Slurp(file) != old_bytes);
    }
}
