#include "command_line.h"

#include "image_file.h"

namespace cgfs {

namespace {

// One side of --size: digits only, 1..kMaxCanvasSide.
int ParseSide(const std::string& text, const std::string& whole) {
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
        throw UsageError("--size '" + whole + "': expected WxH, two whole numbers such as 600x600");
    // More than five digits is out of range however many there are; stoi would overflow.
    const int side = text.size() > 5 ? kMaxCanvasSide + 1 : std::stoi(text);
    if (side < 1 || side > kMaxCanvasSide)
        throw UsageError("--size '" + whole + "': each side must be 1.." +
                         std::to_string(kMaxCanvasSide));
    return side;
}

void ParseSize(const std::string& text, Options& options) {
    const std::size_t x = text.find('x');
    if (x == std::string::npos)
        throw UsageError("--size '" + text + "': expected WxH, two whole numbers such as 600x600");
    options.Cw = ParseSide(text.substr(0, x), text);
    options.Ch = ParseSide(text.substr(x + 1), text);
}

void ParseOutput(const std::string& path, Options& options) {
    if (!ImageFormatOf(path))
        throw UsageError("-o '" + path + "': the file must end in .png or .ppm");
    options.output = path;
}

// X,Y: two whole numbers, each with an optional sign.
std::pair<int, int> ParseProbe(const std::string& text) {
    const std::string what =
        "--probe '" + text + "': expected X,Y, canvas coordinates such as 0,-150";
    const std::size_t comma = text.find(',');
    if (comma == std::string::npos)
        throw UsageError(what);
    auto coordinate = [&](const std::string& part) {
        const std::size_t digits = (!part.empty() && (part[0] == '-' || part[0] == '+')) ? 1 : 0;
        if (part.size() == digits || part.size() > digits + 5 ||
            part.find_first_not_of("0123456789", digits) != std::string::npos)
            throw UsageError(what);
        return std::stoi(part);
    };
    return {coordinate(text.substr(0, comma)), coordinate(text.substr(comma + 1))};
}

} // namespace

Options ParseCommandLine(const std::vector<std::string>& args) {
    Options options;
    bool quadratic_given = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        // "--name=value" or "--name value": the value is the next argument
        // even when it starts with '-'.
        auto value = [&](const std::string& name) -> std::optional<std::string> {
            if (arg == name) {
                if (i + 1 >= args.size())
                    throw UsageError("option '" + name + "' needs a value");
                return args[++i];
            }
            if (arg.rfind(name + "=", 0) == 0)
                return arg.substr(name.size() + 1);
            return std::nullopt;
        };
        if (arg == "-h" || arg == "--help") {
            options.help = true;
        } else if (auto v = value("-o")) {
            ParseOutput(*v, options);
        } else if (auto v = value("--output")) {
            ParseOutput(*v, options);
        } else if (auto v = value("--size")) {
            ParseSize(*v, options);
        } else if (auto v = value("--precision")) {
            const auto precision = ParsePrecision(*v);
            if (!precision)
                throw UsageError("--precision '" + *v +
                                 "': expected float, double, long-double or exact");
            options.variant.precision = *precision;
        } else if (auto v = value("--quadratic")) {
            const auto quadratic = ParseQuadratic(*v);
            if (!quadratic)
                throw UsageError("--quadratic '" + *v + "': expected book or stable");
            options.variant.quadratic = *quadratic;
            quadratic_given = true;
        } else if (auto v = value("--probe")) {
            options.probe = ParseProbe(*v);
        } else if (!arg.empty() && arg[0] == '-' && arg != "-") {
            throw UsageError("unknown option '" + arg + "'");
        } else if (options.scene_path) {
            throw UsageError("more than one scene file: '" + *options.scene_path + "' and '" + arg +
                             "'");
        } else {
            options.scene_path = arg;
        }
    }
    if (quadratic_given && options.variant.precision == Precision::exact)
        throw UsageError("--quadratic does not apply to --precision exact, which uses no formula");
    if (options.probe && options.output)
        throw UsageError("--probe prints text; it cannot be combined with -o");
    return options;
}

std::string Usage() {
    return R"(Usage: chapter02_basic [SCENE] [-o FILE.png|FILE.ppm] [--size WxH]
                       [--precision P] [--quadratic Q] [--probe X,Y]

Renders a scene the way Chapter 2 of Computer Graphics from Scratch does
(the built-in Figure 2-10 scene when no SCENE file is given), in a window
or, with -o, into an image file.

Options:
  -o, --output FILE   write a .png or .ppm image and exit; no window
  --size WxH          canvas size in pixels, each side 1..16384 (default 600x600)
  --precision P       arithmetic of CanvasToViewport through TraceRay: float,
                      double (default), long-double, or exact (the true image)
  --quadratic Q       roots of Listing 2-5: book (default, as printed) or
                      stable (no cancellation); not with exact
  --probe X,Y         print every value computed for canvas pixel (X, Y), in
                      the book's centered coordinates, and exit
  -h, --help          print this help

Window keys:
  P                   next precision: float, double, long-double, exact
                      (skipping those whose range cannot hold the scene)
  F                   next formula for the roots: book, stable
  S                   save the image as a PNG in the working folder
  Esc, Q              quit
The title shows the variant, the last render's time, and the probe of the
pixel under the mouse: C_x, C_y, the sphere hit and its t.

Exit status: 0 on success, 1 when the image cannot be written or no display
is available, 2 for a bad command line or scene file.
)";
}

} // namespace cgfs
