#include "chapter02_basic/program/command_line.h"

#include "chapter02_basic/square/render_fill.h"
#include "common/image_file.h"
#include "common/printable.h"

#include <algorithm>
#include <limits>
#include <map>
#include <thread>

namespace cgfs {

namespace {

// A whole number written with digits only, leading zeros allowed however many; past them,
// more than `most` allows reads as most + 1 (stoi would overflow). Nothing for other text.
std::optional<int> WholeNumber(const std::string& text, int most) {
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
        return std::nullopt;
    const std::string significant =
        text.substr(std::min(text.find_first_not_of('0'), text.size() - 1));
    return significant.size() > std::to_string(most).size() ? most + 1 : std::stoi(significant);
}

// One side of --size: 1..kMaxCanvasSide.
int ParseSide(const std::string& text, const std::string& whole) {
    const std::optional<int> n = WholeNumber(text, kMaxCanvasSide);
    if (!n)
        throw UsageError("--size '" + PrintableName(whole) +
                         "': expected WxH, two whole numbers such as 600x600");
    const int side = *n;
    if (side < 1 || side > kMaxCanvasSide)
        throw UsageError("--size '" + PrintableName(whole) + "': each side must be 1.." +
                         std::to_string(kMaxCanvasSide));
    return side;
}

void ParseSize(const std::string& text, Options& options) {
    const std::size_t x = text.find_first_of("xX");
    if (x == std::string::npos)
        throw UsageError("--size '" + PrintableName(text) +
                         "': expected WxH, two whole numbers such as 600x600");
    options.Cw = ParseSide(text.substr(0, x), text);
    options.Ch = ParseSide(text.substr(x + 1), text);
}

void ParseOutput(const std::string& name, const std::string& path, Options& options) {
    const std::string file = path.substr(path.find_last_of('/') + 1);
    if (file.size() == 4 && ImageFormatOf("x" + file))
        throw UsageError(name + " '" + PrintableName(path) +
                         "': the file's name is empty before its extension");
    if (!ImageFormatOf(path))
        throw UsageError(name + " '" + PrintableName(path) +
                         "': the file must end in .png or .ppm (.svg for a --diagram)");
    options.output = path;
}

// X,Y: two whole numbers, each with an optional sign.
std::pair<int, int> ParseProbe(const std::string& text) {
    const std::string what =
        "--probe '" + PrintableName(text) + "': expected X,Y, canvas coordinates such as 0,-150";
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

// "image, viewport, discriminant, depth, regions or error".
std::string ViewNames() {
    std::string names;
    const std::vector<View>& views = AllViews();
    for (std::size_t i = 0; i < views.size(); ++i)
        names += (i == 0 ? "" : i + 1 == views.size() ? " or " : ", ") + Name(views[i]);
    return names;
}

} // namespace

int DefaultThreads() {
    const unsigned n = std::thread::hardware_concurrency();
    return n == 0 ? 1 : static_cast<int>(std::min<unsigned>(n, kMaxThreads));
}

Options ParseCommandLine(const std::vector<std::string>& args) {
    Options options;
    bool quadratic_given = false, options_end = false;
    // Each option at most once: its first spelling and value, for the message.
    std::map<std::string, std::string> given;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        // "--name=value" or "--name value": the value is the next argument
        // even when it starts with '-'. `option` names -o and --output alike.
        auto value = [&](const std::string& name,
                         const std::string& option) -> std::optional<std::string> {
            std::optional<std::string> v;
            if (arg == name) {
                if (i + 1 >= args.size())
                    throw UsageError("option '" + name + "' needs a value");
                v = args[++i];
            } else if (arg.rfind(name + "=", 0) == 0) {
                v = arg.substr(name.size() + 1);
            } else {
                return std::nullopt;
            }
            const std::string shown = name + " '" + PrintableName(*v) + "'";
            if (const auto [first, fresh] = given.emplace(option, shown); !fresh)
                throw UsageError("option " + option + " given twice: " + first->second + " and " +
                                 shown);
            return v;
        };
        auto value1 = [&](const std::string& name) { return value(name, name); };
        if (options_end) {
            if (options.scene_path)
                throw UsageError("more than one scene file: '" +
                                 PrintableName(*options.scene_path) + "' and '" +
                                 PrintableName(arg) + "'");
            options.scene_path = arg;
        } else if (arg == "--") {
            options_end = true;
        } else if (arg == "-h" || arg == "--help") {
            options.help = true;
        } else if (arg == "--force") {
            options.force = true;
        } else if (arg == "--time") {
            options.time = true;
        } else if (arg == "--no-times") {
            options.no_times = true;
        } else if (arg == "--version") {
            options.version = true;
        } else if (auto v = value("-o", "-o/--output")) {
            ParseOutput("-o", *v, options);
        } else if (auto v = value("--output", "-o/--output")) {
            ParseOutput("--output", *v, options);
        } else if (auto v = value1("--size")) {
            ParseSize(*v, options);
        } else if (auto v = value1("--precision")) {
            const auto precision = ParsePrecision(*v);
            if (!precision)
                throw UsageError("--precision '" + PrintableName(*v) +
                                 "': expected float, double, long-double or exact");
            options.variant.precision = *precision;
        } else if (auto v = value1("--quadratic")) {
            const auto quadratic = ParseQuadratic(*v);
            if (!quadratic)
                throw UsageError("--quadratic '" + PrintableName(*v) +
                                 "': expected book or stable");
            options.variant.quadratic = *quadratic;
            quadratic_given = true;
        } else if (auto v = value1("--view")) {
            const auto view = ParseView(*v);
            if (!view)
                throw UsageError("--view '" + PrintableName(*v) + "': expected one of " +
                                 ViewNames());
            options.view = *view;
        } else if (auto v = value1("--fill")) {
            const auto fill = ParseFill(*v);
            if (!fill)
                throw UsageError("--fill '" + PrintableName(*v) +
                                 "': expected corner, center, NxN (N from 1 to " +
                                 std::to_string(kMaxGridSide) +
                                 ", as 4x4), predominant or average");
            options.fill = *fill;
            options.fill_given = true;
        } else if (auto v = value1("--threads")) {
            const std::string& t = *v;
            const int n = WholeNumber(t, kMaxThreads).value_or(0);
            if (n < 1 || n > kMaxThreads)
                throw UsageError("--threads '" + PrintableName(t) +
                                 "': expected a whole number 1.." + std::to_string(kMaxThreads));
            options.threads = n;
        } else if (auto v = value1("--probe")) {
            options.probe = ParseProbe(*v);
        } else if (auto v = value1("--diagram")) {
            options.diagram = ParseDiagramPlane(*v);
            if (!options.diagram)
                throw UsageError("--diagram '" + PrintableName(*v) + "': expected side or top");
        } else if (!arg.empty() && arg[0] == '-' && arg != "-") {
            throw UsageError("unknown option '" + PrintableName(arg) + "'");
        } else if (options.scene_path) {
            throw UsageError("more than one scene file: '" + PrintableName(*options.scene_path) +
                             "' and '" + PrintableName(arg) + "'");
        } else if (arg == "-") {
            throw UsageError("'-': a scene is read from a file, not standard input; give the "
                             "file's name");
        } else {
            options.scene_path = arg;
        }
    }
    if (quadratic_given && options.variant.precision == Precision::exact)
        throw UsageError("--quadratic does not apply to --precision exact, which uses no formula");
    const bool svg = options.output && ImageFormatOf(*options.output) == ImageFormat::svg;
    if (options.diagram && !options.output)
        throw UsageError("--diagram draws into a file: give it -o FILE.svg (or FILE.png, a "
                         "picture of --size; in the window, G shows the diagram)");
    if (svg && !options.diagram)
        throw UsageError("-o '" + PrintableName(*options.output) +
                         "': an .svg file holds a --diagram (side or top); write the image as "
                         ".png or .ppm");
    if (options.diagram && options.view != View::image)
        throw UsageError("--diagram draws the scene's geometry; it cannot be combined with --view");
    if (options.force && !options.output)
        throw UsageError("--force replaces the file of -o; give -o FILE");
    if (options.no_times && options.output)
        throw UsageError("--no-times hides the window's times; -o shows none unless --time");
    if (options.time && !options.output)
        throw UsageError("--time prints the time of a render to -o FILE; the window shows its own");
    if (options.probe && options.output && !options.diagram)
        throw UsageError("--probe prints text; it cannot be combined with -o");
    if (options.probe && options.view != View::image)
        throw UsageError("--probe prints text; it cannot be combined with --view");
    if (options.fill_given && options.view != View::image && options.view != View::error)
        throw UsageError("--fill fills the image's squares; of the views, only --view error "
                         "takes it (where the fill misses the square's certified color)");
    if (options.fill != Fill{} && options.diagram)
        throw UsageError("--fill fills the image's squares; it cannot be combined with --diagram");
    if (const std::optional<std::string> why = CheckFill(options.fill, options.variant))
        throw UsageError(*why);
    return options;
}

namespace {

// What --precision long-double is on this machine; where it is double, P skips it.
std::string LongDoubleHere() {
    const bool is_double =
        std::numeric_limits<long double>::digits == std::numeric_limits<double>::digits;
    return "\nHere long double is " + LongDoubleKind() +
           (is_double ? ": long-double renders as double does, and P skips it.\n" : ".\n");
}

} // namespace

std::string Usage() {
    return R"(Usage: chapter02_basic [SCENE] [-o FILE.png|FILE.ppm [--force] [--time]] [--size WxH]
                       [--precision P] [--quadratic Q] [--view V] [--fill F]
                       [--threads N] [--probe X,Y] [--diagram side|top]

Renders a scene the way Chapter 2 of Computer Graphics from Scratch does
(the built-in Figure 2-10 scene when no SCENE file is given), in a window
or, with -o, into an image file.

Options:
  -o, --output FILE   write a .png or .ppm image and exit; no window
  --force             with -o, replace FILE even if it is write-protected
  --time              with -o, print the render's own time (as the window does)
  --no-times          in the window, show no render times (for screenshots that
                      stay the same from run to run)
  --size WxH          canvas size in pixels, each side 1..16384 (default 600x600);
                      give it the viewport's proportions, or spheres come out
                      as ellipses (a warning says so)
  --precision P       arithmetic of CanvasToViewport through TraceRay: float,
                      double (default), long-double, or exact (the true image
                      of the scene as written, each decimal taken exactly)
  --quadratic Q       roots of Listing 2-5: book (default, as printed) or
                      stable (no cancellation); not with exact
  --view V            what the picture shows (docs/views.md):
                        image         the chapter's image (default)
                        viewport      V of each pixel (E1..E3) as a color ramp
                        discriminant  E13's b^2 - 4ac as 1 - (h/r)^2, h the line's
                                      distance from the nearest sphere's center
                        depth         closest_t, near light, far dark
                        regions       Table 2-1's region of the smallest root
                        error         pixels unlike the exact image, in magenta
                                      (the count is printed on stderr); with
                                      --fill, unlike the square's certified color
  --fill F            how each pixel's square is filled (docs/square.md):
                        corner        the book's one ray, through the square's
                                      corner V of E1..E3 (default)
                        center        one ray through the square's center
                        NxN           N x N rays (1 <= N <= 64, as 4x4) through
                                      its sub-squares' centers, averaged
                        predominant   the color seen over most of the square,
                        average       or the area-weighted mean of the colors
                                      seen through it, both certified
  --threads N         render on N threads, 1..256 (default: the machine's
                      hardware threads); the image is the same for every N
  --probe X,Y         print every value computed for canvas pixel (X, Y), in
                      the book's centered coordinates, and exit
  --diagram PLANE     with -o FILE.svg, draw the scene's geometry instead of
                      its image: side (the y-z plane) or top (the x-z plane),
                      with the camera, the viewport at d, the field of view and
                      the spheres; with --probe X,Y, also that pixel's ray and
                      its points at t = 1, t1 and t2 (-o FILE.png draws the
                      same shapes, without their labels, at --size)
  --                  every argument after it is a scene file
  --version           print the program's version
  -h, --help          print this help

Window keys:
  V                   next view: image, viewport, discriminant, depth,
                      regions, error
  P                   next precision: float, double, long-double, exact
                      (skipping those whose range cannot hold the scene)
  F                   next formula for the roots: book, stable
  A                   next fill of the pixel's square: corner, center, 4x4,
                      predominant, average (in the image and error views)
  R                   reload the scene file (it also reloads when it changes)
  G                   the diagram of the scene (side, then top, then the
                      picture again) with the last clicked pixel's ray
  S                   save the picture shown as a PNG in the working folder
  Esc, Q              quit
The strip under the picture shows the scene, the variant, the view and its
legend, the last render's time, and the probe of the pixel under the mouse;
a click prints that pixel's --probe on standard output. The window can be
resized: the picture is shown scaled, by a whole factor when one fits.

Exit status: 0 on success, 1 when the image cannot be written or no display
is available, 2 for a bad command line or scene file.
)" + LongDoubleHere();
}

// The command that writes what the window would have shown, for a machine without a display.
std::string FileCommand(const Options& options) {
    std::string command = "chapter02_basic";
    if (options.scene_path) {
        const std::string path = PrintableName(*options.scene_path);
        const bool plain =
            path.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                   "0123456789._/-+") == std::string::npos;
        command.append(" ").append(plain ? path : "'" + path + "'");
    }
    if (options.Cw != 600 || options.Ch != 600)
        command.append(" --size ")
            .append(std::to_string(options.Cw))
            .append("x")
            .append(std::to_string(options.Ch));
    if (options.variant.precision != Precision::double_)
        command.append(" --precision ").append(Name(options.variant.precision));
    if (options.variant.quadratic != Quadratic::book &&
        options.variant.precision != Precision::exact)
        command.append(" --quadratic ").append(Name(options.variant.quadratic));
    if (options.view != View::image)
        command.append(" --view ").append(Name(options.view));
    if (options.fill_given)
        command.append(" --fill ").append(Name(options.fill));
    return command.append(" -o picture.png");
}

} // namespace cgfs
