// The program in-process: usage errors, scene errors and write failures give
// their message and status and leave no file; a scene file renders as it parses.

#include "chapter02_basic/program/app.h"
#include "chapter02_basic/program/scene_file.h"
#include "chapter02_basic/render.h"
#include "chapter02_basic/square/render_fill.h"
#include "common/image_file.h"

#include "tests/file_text.h"
#include "tests/fresh_folder.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace cgfs;
namespace fs = std::filesystem;

namespace {

struct Run {
    int status;
    std::string out, err;
    bool window_shown;
    std::optional<Canvas> window_canvas;
};

Run RunWith(const std::vector<std::string>& args) {
    std::ostringstream out, err;
    Run run{0, "", "", false, std::nullopt};
    run.status =
        RunCommandLine(args, out, err, [&](const WrittenScene& scene, const Options& options) {
            run.window_shown = true;
            Canvas canvas(options.Cw, options.Ch);
            RenderVariant(options.variant, scene, canvas);
            run.window_canvas = canvas;
            return 0;
        });
    run.out = out.str();
    run.err = err.str();
    return run;
}

std::vector<std::string> Listing(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

void WriteFile(const fs::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

const std::string kTry = " (see --help)\n";

const char* const kScene = "viewport_size = 2 x 1\nprojection_plane_d = 1\n"
                           "background_color = (10, 20, 30)\n"
                           "sphere { center = (1, 0, 3) radius = 1 color = (200, 100, 0) }\n"
                           "sphere { center = (-1.5, 0.25, 5) radius = 2 color = (0, 90, 250) }\n";

// Lowers the file-size limit, so that a write fails part way with EFBIG.
class FileSizeLimit {
  public:
    explicit FileSizeLimit(rlim_t bytes) {
        ::getrlimit(RLIMIT_FSIZE, &saved_);
        previous_ = std::signal(SIGXFSZ, SIG_IGN);
        rlimit lower = saved_;
        lower.rlim_cur = bytes;
        ::setrlimit(RLIMIT_FSIZE, &lower);
    }
    ~FileSizeLimit() {
        ::setrlimit(RLIMIT_FSIZE, &saved_);
        std::signal(SIGXFSZ, previous_);
    }
    FileSizeLimit(const FileSizeLimit&) = delete;
    FileSizeLimit& operator=(const FileSizeLimit&) = delete;

  private:
    rlimit saved_{};
    void (*previous_)(int) = nullptr;
};

} // namespace

TEST_CASE("command line: usage errors exit 2 and write nothing") {
    const fs::path dir = FreshFolder("usage");
    const std::string out = (dir / "out.png").string();
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{"--size", "0x600", "-o", out}, "--size '0x600': each side must be 1..16384"},
        {{"--size", "600x0", "-o", out}, "--size '600x0': each side must be 1..16384"},
        {{"--size", "-5x5", "-o", out},
         "--size '-5x5': expected WxH, two whole numbers such as 600x600"},
        {{"--size=600x-1", "-o", out},
         "--size '600x-1': expected WxH, two whole numbers such as 600x600"},
        {{"--size", "600", "-o", out},
         "--size '600': expected WxH, two whole numbers such as 600x600"},
        {{"--size", "600*600", "-o", out},
         "--size '600*600': expected WxH, two whole numbers such as 600x600"},
        {{"--size", "6.5x600", "-o", out},
         "--size '6.5x600': expected WxH, two whole numbers such as 600x600"},
        {{"--size", " 600x600", "-o", out},
         "--size ' 600x600': expected WxH, two whole numbers such as 600x600"},
        {{"--size", "16385x1", "-o", out}, "--size '16385x1': each side must be 1..16384"},
        {{"--size", "1x99999999999", "-o", out},
         "--size '1x99999999999': each side must be 1..16384"},
        {{"-o", (dir / "out.jpg").string()},
         "-o '" + (dir / "out.jpg").string() +
             "': the file must end in .png or .ppm (.svg for a --diagram)"},
        {{"-o", (dir / "out").string()},
         "-o '" + (dir / "out").string() +
             "': the file must end in .png or .ppm (.svg for a --diagram)"},
        {{"-o", (dir / ".png").string()},
         "-o '" + (dir / ".png").string() + "': the file's name is empty before its extension"},
        {{"-o", ".PPM"}, "-o '.PPM': the file's name is empty before its extension"},
        {{"-o"}, "option '-o' needs a value"},
        {{"-", "-o", out},
         "'-': a scene is read from a file, not standard input; give the file's "
         "name"},
        {{"--frobnicate", "-o", out}, "unknown option '--frobnicate'"},
        {{"-x", "-o", out}, "unknown option '-x'"},
        {{"--precision", "exact", "--quadratic", "stable", "-o", out},
         "--quadratic does not apply to --precision exact, which uses no formula"},
        {{"--quadratic", "book", "--precision", "exact", "-o", out},
         "--quadratic does not apply to --precision exact, which uses no formula"},
        {{"--precision", "quad", "-o", out},
         "--precision 'quad': expected float, double, long-double or exact"},
        {{"--probe", "1"}, "--probe '1': expected X,Y, canvas coordinates such as 0,-150"},
        {{"--probe", "1,y"}, "--probe '1,y': expected X,Y, canvas coordinates such as 0,-150"},
        {{"--probe=,2"}, "--probe ',2': expected X,Y, canvas coordinates such as 0,-150"},
        {{"a.scene", "b.scene", "-o", out}, "more than one scene file: 'a.scene' and 'b.scene'"},
        {{"--output=", "--size", "8x8"},
         "--output '': the file must end in .png or .ppm (.svg for a --diagram)"},
        {{"--size", "0000000x600", "-o", out}, "--size '0000000x600': each side must be 1..16384"},
        {{"--size", "8x8", "--size=9x9", "-o", out},
         "option --size given twice: --size '8x8' and --size '9x9'"},
        {{"-o", out, "--output", out},
         "option -o/--output given twice: -o '" + out + "' and --output '" + out + "'"},
        {{"--precision", "float", "--precision", "float", "-o", out},
         "option --precision given twice: --precision 'float' and --precision 'float'"},
        {{"--probe", "0,0", "--probe", "1,1"},
         "option --probe given twice: --probe '0,0' and --probe '1,1'"},
        {{"-o", out, "--", "a.scene", "--size", "8x8"},
         "more than one scene file: 'a.scene' and '--size'"},
        {{"--threads", "0", "-o", out}, "--threads '0': expected a whole number 1..256"},
        {{"--threads", "-2", "-o", out}, "--threads '-2': expected a whole number 1..256"},
        {{"--threads=two", "-o", out}, "--threads 'two': expected a whole number 1..256"},
        {{"--threads", "257", "-o", out}, "--threads '257': expected a whole number 1..256"},
        {{"--view", "depth-map", "-o", out},
         "--view 'depth-map': expected one of image, viewport, discriminant, depth, regions or "
         "error"},
        {{"--view", "depth", "--probe", "0,0"},
         "--probe prints text; it cannot be combined with --view"},
        {{"--size", "8x8\n", "-o", out},
         "--size '8x8\\n': expected WxH, two whole numbers such as 600x600"},
        {{"--fill", "4x5", "-o", out},
         "--fill '4x5': expected corner, center, NxN (N from 1 to 64, as 4x4), predominant or "
         "average"},
        {{"--fill", "65x65", "-o", out},
         "--fill '65x65': expected corner, center, NxN (N from 1 to 64, as 4x4), predominant or "
         "average"},
        {{"--fill", "center", "--precision", "exact", "-o", out},
         "--fill center traces rays in float, double or long-double; with --precision exact, use "
         "--fill corner (the exact one-ray image) or the certified predominant and average"},
        {{"--fill", "average", "--view", "depth", "-o", out},
         "--fill fills the image's squares; of the views, only --view error takes it (where the "
         "fill misses the square's certified color)"},
        {{"--fill", "corner", "--fill", "center", "-o", out},
         "option --fill given twice: --fill 'corner' and --fill 'center'"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.message);
        const Run run = RunWith(c.args);
        CHECK(run.status == 2);
        CHECK(run.err == "chapter02_basic: error: " + c.message + kTry);
        CHECK(run.out.empty());
        CHECK_FALSE(run.window_shown);
        CHECK(Listing(dir).empty());
    }
}

TEST_CASE("command line: scene errors exit 2 with the parser's message and write nothing") {
    const fs::path dir = FreshFolder("scene-errors");
    const std::string out = (dir / "out.png").string();
    struct Case {
        const char* name;
        std::string text, message; // message after "PATH"
    };
    const std::vector<Case> cases = {
        {"misspelt.scene", "viewport_size = 1 x 1\nprojection_plane_d = 1\nsphere {\n  radus = 1\n",
         ":4:3: error: unknown sphere field 'radus'; did you mean 'radius'?"},
        {"missing-key.scene", "viewport_size = 1 x 1\n",
         ":2:1: error: missing required key 'projection_plane_d'"},
        {"color.scene",
         "viewport_size = 1 x 1\nprojection_plane_d = 1\nbackground_color = (1, 2.5, 3)\n",
         ":3:24: error: a component of 'background_color' is an integer 0..255 written with "
         "digits only, found '2.5'"},
        {"empty.scene", "",
         ": error: the file is empty; a scene needs at least viewport_size and "
         "projection_plane_d"},
        {"nul.scene", std::string("viewport_size\0", 14),
         ":1:14: error: the file holds a NUL byte; a scene is text"},
        {"latin1.scene", "# caf\xE9\n", ":1:6: error: the file is not valid UTF-8 here"},
        {"utf16.scene", std::string("\xFF\xFEv\0i\0e\0", 8),
         ": error: the file looks like UTF-16; a scene file is UTF-8 text (save it as UTF-8, or "
         "convert it: iconv -f UTF-16 -t UTF-8)"},
        {"utf16-no-mark.scene", std::string("v\0i\0e\0w\0", 8),
         ": error: the file looks like UTF-16; a scene file is UTF-8 text (save it as UTF-8, or "
         "convert it: iconv -f UTF-16 -t UTF-8)"},
        {"big.scene", std::string(kMaxSceneFileBytes + 10, '\n'),
         ": error: the file is larger than 1 MiB (1048586 bytes); a scene file holds at most "
         "1048576 bytes"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.name);
        const fs::path scene = dir / c.name;
        WriteFile(scene, c.text);
        const Run run = RunWith({scene.string(), "-o", out});
        CHECK(run.status == 2);
        CHECK(run.err == scene.string() + c.message + "\n");
        CHECK_FALSE(run.window_shown);
        fs::remove(scene);
        CHECK(Listing(dir).empty());
    }
    SUBCASE("a missing scene file") {
        const std::string missing = (dir / "missing.scene").string();
        const Run run = RunWith({missing, "-o", out});
        CHECK(run.status == 2);
        CHECK(run.err ==
              missing + ": error: cannot open the scene file: No such file or directory\n");
        CHECK(Listing(dir).empty());
    }
    SUBCASE("a folder given as the scene") {
        const fs::path folder = dir / "folder.scene";
        fs::create_directory(folder);
        const Run run = RunWith({folder.string(), "-o", out});
        CHECK(run.status == 2);
        CHECK(run.err == folder.string() + ": error: is a folder, not a scene file\n");
        CHECK(Listing(dir) == std::vector<std::string>{"folder.scene"});
    }
}

TEST_CASE("command line: write failures exit 1 with the path and the system's reason") {
    const fs::path dir = FreshFolder("write");
    SUBCASE("a missing folder") {
        const std::string out = (dir / "no" / "such" / "out.png").string();
        const Run run = RunWith({"--size", "8x8", "-o", out});
        CHECK(run.status == 1);
        CHECK(run.err == "chapter02_basic: error: " + out + ": cannot open the folder '" +
                             (dir / "no" / "such").string() + "': No such file or directory\n");
        CHECK(Listing(dir).empty());
    }
    SUBCASE("a file used as a folder") {
        WriteFile(dir / "file", "x");
        const std::string out = (dir / "file" / "out.png").string();
        const Run run = RunWith({"--size", "8x8", "-o", out});
        CHECK(run.status == 1);
        CHECK(run.err == "chapter02_basic: error: " + out + ": cannot open the folder '" +
                             (dir / "file").string() + "': Not a directory\n");
        CHECK(Listing(dir) == std::vector<std::string>{"file"});
    }
    SUBCASE("a write-protected file: exit 1 and unchanged, as the shell's > does; --force") {
        const fs::path out = dir / "kept.png";
        WriteFile(out, "old");
        fs::permissions(out, fs::perms::owner_read);
        Run run = RunWith({"--size", "8x8", "-o", out.string()});
        CHECK(run.status == 1);
        CHECK(run.err == "chapter02_basic: error: " + out.string() +
                             ": the file is write-protected (--force replaces it); it is left as "
                             "it is\n");
        CHECK(Slurp(out) == "old");
        run = RunWith({"--size", "8x8", "-o", out.string(), "--force"});
        CHECK(run.status == 0);
        CHECK(ReadPNG(out.string()).Cw() == 8);
        CHECK(Listing(dir) == std::vector<std::string>{"kept.png"});
        CHECK(RunWith({"--force"}).err ==
              "chapter02_basic: error: --force replaces the file of -o; give -o FILE (see "
              "--help)\n");
    }
    SUBCASE("permission denied: sysfs lets no one, root included, create a file") {
        const std::vector<std::string> before = Listing("/sys");
        const Run run = RunWith({"--size", "8x8", "-o", "/sys/out.png"});
        CHECK(run.status == 1);
        // "Read-only file system" where /sys is mounted read-only.
        const bool denied =
            run.err == "chapter02_basic: error: /sys/out.png: cannot create a file in the folder "
                       "'/sys': Permission denied\n" ||
            run.err == "chapter02_basic: error: /sys/out.png: cannot create a file in the folder "
                       "'/sys': Read-only file system\n";
        CHECK_MESSAGE(denied, run.err);
        CHECK(Listing("/sys") == before);
    }
    SUBCASE("the write fails part way: the half-written file is removed") {
        // RLIMIT_FSIZE stands in for a full disk: write() fails after 4096 bytes.
        const std::string out = (dir / "out.ppm").string();
        Run run;
        {
            FileSizeLimit limit(4096);
            run = RunWith({"--size", "64x64", "-o", out});
        }
        CHECK(run.status == 1);
        CHECK(run.err == "chapter02_basic: error: " + out + ": File too large\n");
        CHECK(Listing(dir).empty());
    }
}

TEST_CASE("command line: leading zeros and '--'") {
    const fs::path dir = FreshFolder("zeros");
    const std::string out = (dir / "out.ppm").string();
    const Run run = RunWith({"--size", "000600x0000000000060", "-o", out});
    CHECK(run.status == 0);
    CHECK(Slurp(out).rfind("P6\n600 60\n255\n", 0) == 0);
    // After "--" a name that starts with '-' is a scene file.
    WriteFile(dir / "-s.scene", kScene);
    const Run dashed = RunWith({"--size", "8x4", "-o", out, "--", (dir / "-s.scene").string()});
    CHECK(dashed.status == 0);
    CHECK(dashed.err.empty());
}

TEST_CASE("command line: --view writes the view's pixels, and error prints its count") {
    const fs::path dir = FreshFolder("view");
    const std::string scene = CGFS_SOURCE_DIR "/chapter02_basic/scenes/extreme/telephoto_1e8.scene";
    const std::string out = (dir / "error.ppm").string();
    const Run run = RunWith({scene, "--size", "200x200", "--view", "error", "-o", out});
    CHECK(run.status == 0);
    Canvas book(200, 200), exact(200, 200);
    RenderVariant(Variant{}, LoadSceneFile(scene), book);
    RenderVariant(Variant{Precision::exact}, LoadSceneFile(scene), exact);
    CHECK(run.err ==
          std::to_string(DifferingPixels(book, exact)) + " pixels differ from the exact image\n");
    Canvas view(200, 200);
    RenderView(View::error, Variant{}, LoadSceneFile(scene), view);
    CHECK(Slurp(out) == EncodeImage(ImageFormat::ppm, view));
}

TEST_CASE("command line: --fill writes the fill's image, and --view error what it misses") {
    const fs::path dir = FreshFolder("fill");
    const std::string out = (dir / "fill.ppm").string();
    const WrittenScene scene(Figure2_10Scene());
    for (const char* name : {"center", "3x3", "predominant", "average"}) {
        CAPTURE(name);
        const Run run = RunWith({"--size", "90x90", "--fill", name, "-o", out});
        CHECK(run.status == 0);
        CHECK(run.err.empty());
        Canvas want(90, 90);
        RenderFill(*ParseFill(name), {}, scene, want);
        CHECK(Slurp(out) == EncodeImage(ImageFormat::ppm, want));
    }
    // The book's corner ray against the predominant color: the stairs of the silhouettes.
    const Run run = RunWith({"--size", "90x90", "--fill", "corner", "--view", "error", "-o", out});
    CHECK(run.status == 0);
    Canvas corner(90, 90), predominant(90, 90), view(90, 90);
    RenderVariant({}, scene, corner);
    RenderFill({FillKind::predominant}, {}, scene, predominant);
    const long wrong = DifferingPixels(corner, predominant);
    CHECK(wrong > 50);
    CHECK(run.err == std::to_string(wrong) + " pixels are not the certified predominant color\n");
    CHECK(RenderFillError({FillKind::corner}, {}, scene, view) == wrong);
    CHECK(Slurp(out) == EncodeImage(ImageFormat::ppm, view));
    for (int Sx = 0; Sx < 90; ++Sx)
        for (int Sy = 0; Sy < 90; ++Sy)
            CHECK((view.At(Sx, Sy) == view_colors::kWrong) ==
                  !(corner.At(Sx, Sy) == predominant.At(Sx, Sy)));
    // 4 x 4 rays against the average: the pixels more than one level off.
    const Run grid = RunWith({"--size", "90x90", "--fill", "4x4", "--view", "error", "-o", out});
    CHECK(grid.err.find(" pixels are more than one level off the certified average\n") !=
          std::string::npos);
}

TEST_CASE("command line: a range error names the number's line and column") {
    const fs::path dir = FreshFolder("range");
    const std::string scene = (dir / "far.scene").string();
    WriteFile(scene, "viewport_size = 1 x 1\nprojection_plane_d = 1\nsphere {\n"
                     "    center = (0, 0, 3)\n    radius = 1e30\n    color = (1, 2, 3)\n}\n");
    const Run run = RunWith({scene, "--precision", "float", "-o", (dir / "out.png").string()});
    CHECK(run.status == 2);
    CHECK(run.err.rfind(scene + ":5:14: error: sphere 0 radius 1e+30 is outside the range of "
                                "--precision float",
                        0) == 0);
    CHECK(Listing(dir) == std::vector<std::string>{"far.scene"});
}

TEST_CASE("command line: files that already exist") {
    const fs::path dir = FreshFolder("existing");
    const std::string out = (dir / "out.ppm").string();
    SUBCASE("a replaced file keeps its permission bits") {
        WriteFile(out, "old");
        ::chmod(out.c_str(), 0600);
        CHECK(RunWith({"--size", "2x2", "-o", out}).status == 0);
        struct stat info {};
        REQUIRE(::stat(out.c_str(), &info) == 0);
        CHECK((info.st_mode & 07777) == 0600);
        CHECK(Slurp(out).rfind("P6\n2 2\n", 0) == 0);
    }
    SUBCASE("a symlink is followed: its target is replaced, the link stays a link") {
        fs::create_directory(dir / "real");
        WriteFile(dir / "real" / "image.ppm", "old");
        fs::create_symlink("real/image.ppm", dir / "link.ppm");
        CHECK(RunWith({"--size", "2x2", "-o", (dir / "link.ppm").string()}).status == 0);
        CHECK(fs::is_symlink(dir / "link.ppm"));
        CHECK(Slurp(dir / "real" / "image.ppm").rfind("P6\n2 2\n", 0) == 0);
        CHECK(Listing(dir / "real") == std::vector<std::string>{"image.ppm"});
        // A dangling link gets its target created.
        fs::create_symlink("real/new.ppm", dir / "dangling.ppm");
        CHECK(RunWith({"--size", "2x2", "-o", (dir / "dangling.ppm").string()}).status == 0);
        CHECK(fs::is_symlink(dir / "dangling.ppm"));
        CHECK(fs::is_regular_file(dir / "real" / "new.ppm"));
    }
    SUBCASE("a FIFO, a device or a folder is refused, never opened or replaced") {
        REQUIRE(::mkfifo((dir / "fifo.ppm").c_str(), 0644) == 0);
        fs::create_directory(dir / "folder.ppm");
        struct Case {
            std::string path, kind;
        };
        for (const Case& c :
             {Case{(dir / "fifo.ppm").string(), "a FIFO"},
              Case{(dir / "folder.ppm").string(), "a folder"}, Case{"/dev/null.ppm", ""}}) {
            if (c.kind.empty())
                continue;
            CAPTURE(c.path);
            const Run run = RunWith({"--size", "2x2", "-o", c.path});
            CHECK(run.status == 1);
            CHECK(run.err == "chapter02_basic: error: " + c.path + ": is " + c.kind +
                                 ", not a regular file; it is left as it is\n");
        }
        CHECK(fs::is_fifo(dir / "fifo.ppm"));
        CHECK(fs::is_directory(dir / "folder.ppm"));
        // A device, through a link with the right extension.
        fs::create_symlink("/dev/null", dir / "null.ppm");
        const Run device = RunWith({"--size", "2x2", "-o", (dir / "null.ppm").string()});
        CHECK(device.status == 1);
        CHECK(device.err == "chapter02_basic: error: " + (dir / "null.ppm").string() +
                                ": is a device, not a regular file; it is left as it is\n");
        CHECK(Listing(dir) == std::vector<std::string>{"fifo.ppm", "folder.ppm", "null.ppm"});
    }
    SUBCASE("the scene file being read is refused as output, before rendering") {
        const std::string scene = (dir / "s.ppm").string();
        WriteFile(scene, kScene);
        fs::create_symlink("s.ppm", dir / "alias.ppm");
        for (const std::string& o :
             {scene, (dir / "." / "s.ppm").string(), (dir / "alias.ppm").string()}) {
            CAPTURE(o);
            const Run run = RunWith({scene, "-o", o});
            CHECK(run.status == 2);
            CHECK(run.err == "chapter02_basic: error: -o '" + o +
                                 "' is the scene file being read; writing it would destroy the "
                                 "scene\n");
            CHECK(Slurp(scene) == kScene);
        }
    }
    SUBCASE("the temporary fits wherever the output's name fits") {
        const std::string name = std::string(251, 'a') + ".ppm"; // 255 bytes, the limit
        CHECK(RunWith({"--size", "2x2", "-o", (dir / name).string()}).status == 0);
        CHECK(Listing(dir) == std::vector<std::string>{name});
    }
}

TEST_CASE("command line: a scene file renders as it parses") {
    const fs::path dir = FreshFolder("render");
    const fs::path scene = dir / "two.scene";
    WriteFile(scene, kScene);
    Canvas expected(64, 32);
    Render(ParseScene(kScene, "two.scene"), expected);

    SUBCASE("to a PNG file") {
        const std::string out = (dir / "out.png").string();
        const Run run = RunWith({scene.string(), "--size", "64x32", "-o", out});
        CHECK(run.status == 0);
        CHECK(run.err.empty());
        CHECK_FALSE(run.window_shown);
        CHECK(ReadPNG(out).Pixels() == expected.Pixels());
        CHECK(Listing(dir) == std::vector<std::string>{"out.png", "two.scene"});
        // Background and both spheres are in the picture, so the file was not ignored.
        const auto& pixels = expected.Pixels();
        for (Color c : {Color{10, 20, 30}, Color{200, 100, 0}, Color{0, 90, 250}})
            CHECK(std::count(pixels.begin(), pixels.end(), c) > 0);
    }
    SUBCASE("to a PPM file") {
        const std::string out = (dir / "out.ppm").string();
        CHECK(RunWith({"-o", out, "--size=64x32", scene.string()}).status == 0);
        std::ifstream in(out, std::ios::binary);
        std::ostringstream bytes;
        bytes << in.rdbuf();
        CHECK(bytes.str() == EncodeImage(ImageFormat::ppm, expected));
    }
    SUBCASE("in the window") {
        const Run run = RunWith({scene.string(), "--size", "64x32"});
        CHECK(run.status == 0);
        REQUIRE(run.window_shown);
        CHECK(run.window_canvas->Pixels() == expected.Pixels());
        CHECK(Listing(dir) == std::vector<std::string>{"two.scene"});
    }
}

TEST_CASE("command line: figure_2_10.scene renders like the built-in scene") {
    const fs::path dir = FreshFolder("figure");
    const std::string from_file = (dir / "file.png").string(),
                      built_in = (dir / "built-in.png").string();
    CHECK(RunWith({CGFS_SOURCE_DIR "/chapter02_basic/scenes/figure_2_10.scene", "-o", from_file})
              .status == 0);
    CHECK(RunWith({"-o", built_in}).status == 0);
    const Canvas a = ReadPNG(from_file), b = ReadPNG(built_in);
    CHECK(a.Cw() == 600);
    CHECK(a.Ch() == 600);
    CHECK(a.Pixels() == b.Pixels());
    CHECK(a.Pixels() == ReadPNG(CGFS_SOURCE_DIR "/tests/data/golden/fig2_11_600x600.png").Pixels());
}

TEST_CASE("command line: text that cannot be written exits 1") {
    // A stream whose every write fails, as standard output on a full disk does.
    struct FullDisk : std::streambuf {
        int overflow(int) override { return traits_type::eof(); }
    } full;
    std::ostream out(&full);
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"--help"}, std::vector<std::string>{"--probe", "0,0"}}) {
        out.clear();
        std::ostringstream err;
        const int status = RunCommandLine(args, out, err, [](auto&&...) { return 0; });
        CHECK(status == 1);
        CHECK(err.str() == "chapter02_basic: error: cannot write to standard output\n");
    }
}

TEST_CASE("command line: numbers as people type them, and --version") {
    // --size takes x or X, as 800x600 or 800X600; --threads leading zeros, as --size does.
    Options o = ParseCommandLine({"--size", "800X600", "--threads", "00002"});
    CHECK(o.Cw == 800);
    CHECK(o.Ch == 600);
    CHECK(o.threads == 2);
    CHECK(ParseCommandLine({"--threads", "0000000000000000000001"}).threads == 1);
    CHECK_THROWS_WITH_AS(ParseCommandLine({"--threads", "000257"}),
                         "--threads '000257': expected a whole number 1..256", UsageError);
    std::ostringstream out, err;
    CHECK(RunCommandLine({"--version"}, out, err, [](auto&&...) { return 1; }) == 0);
    CHECK(out.str() == "chapter02_basic " CGFS_VERSION
                       " (Computer Graphics from Scratch, Chapter 2: Basic Raytracing)\n");
    CHECK(err.str().empty());
}

TEST_CASE("command line: a canvas not the viewport's shape gets a warning, and renders") {
    const fs::path dir = FreshFolder("aspect");
    const std::string out = (dir / "out.png").string();
    const Run wide = RunWith({"--size", "800x600", "-o", out});
    CHECK(wide.status == 0);
    CHECK(wide.err == "chapter02_basic: warning: the 800x600 canvas is not the shape of the 1 x 1 "
                      "viewport, so pixels are not square and spheres come out as ellipses; give "
                      "them the same proportions (C_w / C_h = V_w / V_h)\n");
    CHECK(ReadPNG(out).Cw() == 800);
    CHECK(RunWith({"--size", "800x600"}).err == wide.err); // the window too
    // Within 1%: 601 x 600 is the viewport's shape to 0.17%.
    CHECK(RunWith({"--size", "601x600", "-o", out}).err.empty());
    CHECK(RunWith({"--size", "800x600", "--probe", "0,0"}).err.empty()); // no picture, no warning
    CHECK_FALSE(AspectsDiffer(1200, 600, [] {
        Scene s = Figure2_10Scene();
        s.Vw = 2;
        return s;
    }()));
}
