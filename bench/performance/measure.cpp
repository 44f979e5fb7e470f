// How fast Chapter 2 can go (docs/performance.md): the ladder from Listing 2-2 in double to
// the fastest exact image, the cost as canvas, spheres and threads grow, whole -o runs of
// the program, and where such a run's time goes besides the render.

#include "bench/bench_common.h"
#include "bench/ladder.h"
#include "chapter02_basic/exact/fast/lanes.h"
#include "chapter02_basic/exact/fast/render_exact_fast.h"
#include "chapter02_basic/program/progress.h"
#include "chapter02_basic/program/scene_file.h"
#include "chapter02_basic/variants/variant.h"
#include "chapter02_basic/variants/views.h"
#include "common/image_file.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace fs = std::filesystem;
using namespace cgfs;

namespace {

constexpr const char* kCommand = "cmake --preset default && cmake --build --preset default && "
                                 "build/default/bench/performance --write-docs docs";

const char* kUsage =
    R"(Usage: performance [--write-docs DIR] [--reps N] [--quick] [--program PATH]

Measures the ladder from Listing 2-2 in double to the fastest exact image, the
cost as canvas, spheres and threads grow, and whole -o runs of the program, and
prints the page; with --write-docs, writes DIR/performance.md and its plots.

  --write-docs DIR   write DIR/performance.md and DIR/images/perf_*.svg
  --reps N           odd number of timed runs of each measurement (default 5)
  --quick            small sizes only, to check the tool (numbers meaningless)
  --program PATH     the chapter's program for whole runs (default: this build's)
)";

struct Options {
    std::optional<std::string> docs;
    int reps = 5;
    bool quick = false;
    std::string program = CGFS_PROGRAM;
};

Options ParseOptions(int argc, char** argv) {
    Options options;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const auto value = [&]() -> std::string {
            if (i + 1 >= argc)
                throw BenchOptionError("option '" + arg + "' needs a value");
            return argv[++i];
        };
        if (arg == "--write-docs")
            options.docs = value();
        else if (arg == "--reps")
            options.reps = ParseInt(arg, value(), 1, 999);
        else if (arg == "--quick")
            options.quick = true;
        else if (arg == "--program")
            options.program = value();
        else if (arg == "-h" || arg == "--help") {
            std::cout << kUsage;
            std::exit(0);
        } else
            throw BenchOptionError("unknown option '" + arg + "'");
    }
    if (options.reps % 2 == 0)
        throw BenchOptionError("--reps " + std::to_string(options.reps) +
                               ": must be odd, for a median");
    return options;
}

// A scene as written, which the exact image takes, and the name the page gives it.
struct Written : WrittenScene {
    std::string name;
};

Written Loaded(const fs::path& file) {
    return {LoadWrittenScene(file.string()), file.stem().string()};
}

// n spheres, none overlapping another, from a fixed seed: radius 0.2 to 1, centers within
// 30 units of the axis in x and y and 40 to 90 away in z, each number with 17 digits.
Written NonOverlapping(int n) {
    std::mt19937_64 random(20261215);
    std::uniform_real_distribution<double> xy(-30, 30), z(40, 90), radius(0.2, 1);
    struct Ball {
        double x, y, z, r;
    };
    std::vector<Ball> balls;
    while (static_cast<int>(balls.size()) < n) {
        const Ball b{xy(random), xy(random), z(random), radius(random)};
        const bool overlaps = std::any_of(balls.begin(), balls.end(), [&](const Ball& o) {
            const double dx = b.x - o.x, dy = b.y - o.y, dz = b.z - o.z;
            return dx * dx + dy * dy + dz * dz <= (b.r + o.r) * (b.r + o.r);
        });
        if (!overlaps)
            balls.push_back(b);
    }
    // Built here rather than parsed: 10,000 spheres exceed a scene file's 1 MiB.
    Written s{
        {Scene{}, SceneDecimals{*ParseDecimal("1"), *ParseDecimal("1"), *ParseDecimal("1"), {}}},
        std::to_string(n) + " spheres"};
    for (std::size_t i = 0; i < balls.size(); ++i) {
        const double values[4] = {balls[i].x, balls[i].y, balls[i].z, balls[i].r};
        std::array<Decimal, 4> written;
        double read[4];
        for (int k = 0; k < 4; ++k) {
            char text[64];
            std::snprintf(text, sizeof text, "%#.17g", values[k]);
            written[k] = *ParseDecimal(text);
            read[k] = std::strtod(text, nullptr); // the double the parser would read
        }
        const auto channel = [](std::size_t v) { return static_cast<std::uint8_t>(v % 256); };
        s.scene.spheres.push_back(
            {{read[0], read[1], read[2]}, read[3], {channel(i * 37), channel(i * 91), 200}});
        s.decimals->spheres.push_back(written);
    }
    return s;
}

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Each contender once per round after one warm-up round, so that the machine's other load
// falls on all of them alike; the median of each, in ms.
std::vector<double> Medians(const std::vector<std::function<void()>>& contenders, int reps) {
    std::vector<std::vector<double>> ms(contenders.size());
    for (int rep = -1; rep < reps; ++rep)
        for (std::size_t i = 0; i < contenders.size(); ++i) {
            const Clock::time_point start = Clock::now();
            contenders[i]();
            if (rep >= 0)
                ms[i].push_back(Since(start));
        }
    std::vector<double> medians;
    for (std::vector<double>& m : ms) {
        std::sort(m.begin(), m.end());
        medians.push_back(m[m.size() / 2]);
    }
    return medians;
}

// The program run whole with these arguments, its output thrown away; the wall time in ms.
double WholeRun(const std::string& program, const std::vector<std::string>& args) {
    std::vector<char*> argv{const_cast<char*>(program.c_str())};
    for (const std::string& a : args)
        argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    const Clock::time_point start = Clock::now();
    pid_t pid = 0;
    const int error = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (error != 0)
        throw BenchOptionError(program + ": cannot run: " + std::strerror(error));
    int status = 0;
    waitpid(pid, &status, 0);
    const double ms = Since(start);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw BenchOptionError(program + " " + args.front() + " ...: failed (status " +
                               std::to_string(status) + ")");
    return ms;
}

const Variant kBook{Precision::double_, Quadratic::book};
const Variant kStable{Precision::double_, Quadratic::stable};

std::function<void()> Renders(const Variant& variant, const Written& s, Canvas& canvas,
                              int threads) {
    return [&variant, &s, &canvas, threads] {
        RenderVariant(variant, s, canvas, RenderControl{threads, nullptr, nullptr});
    };
}

std::function<void()> RendersFast(const Written& s, Canvas& canvas, int threads,
                                  FastExactSteps steps = {}) {
    return [&s, &canvas, threads, steps] {
        RenderExactFast(s, canvas, nullptr, RenderControl{threads, nullptr, nullptr}, steps);
    };
}

std::string Fixed(double v, int digits) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", digits, v);
    return text;
}

// A ratio as the page shows it: 3 significant digits.
std::string Ratio(double v) {
    return Fixed(v, v >= 100 ? 0 : v >= 10 ? 1 : v >= 1 ? 2 : 3) + "x";
}

std::string Ms(double v) {
    return Fixed(v, v >= 1000 ? 0 : v >= 100 ? 1 : v >= 1 ? 2 : 3);
}

// ----- Plots -----

struct Series {
    std::string name;
    std::vector<std::pair<double, double>> points; // (x, y), both > 0
};

// A log-log line plot as an SVG document, decades marked on both axes.
std::string Plot(const std::string& title, const std::string& x_label, const std::string& y_label,
                 const std::vector<Series>& series, bool log_y = true) {
    const double W = 640, H = 400, left = 70, right = 190, top = 40, bottom = 50;
    double x0 = 1e300, x1 = 0, y0 = 1e300, y1 = 0;
    for (const Series& s : series)
        for (auto [x, y] : s.points) {
            if (!std::isfinite(y))
                continue; // a value the page does not show
            x0 = std::min(x0, x), x1 = std::max(x1, x);
            y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
    const double lx0 = std::floor(std::log10(x0)), lx1 = std::ceil(std::log10(x1));
    const double ly0 = log_y ? std::floor(std::log10(y0)) : 0,
                 ly1 = log_y ? std::ceil(std::log10(y1)) : std::ceil(y1);
    const auto X = [&](double x) {
        return left + (std::log10(x) - lx0) / std::max(1.0, lx1 - lx0) * (W - left - right);
    };
    const auto Y = [&](double y) {
        const double v = log_y ? std::log10(y) : y;
        return H - bottom - (v - ly0) / std::max(1.0, ly1 - ly0) * (H - top - bottom);
    };
    std::ostringstream svg;
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
        << "\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"12\">\n"
        << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
        << "<text x=\"" << left << "\" y=\"22\" font-size=\"14\">" << title << "</text>\n";
    for (double e = lx0; e <= lx1; ++e)
        svg << "<line x1=\"" << X(std::pow(10, e)) << "\" y1=\"" << top << "\" x2=\""
            << X(std::pow(10, e)) << "\" y2=\"" << H - bottom << "\" stroke=\"#ddd\"/>\n"
            << "<text x=\"" << X(std::pow(10, e)) << "\" y=\"" << H - bottom + 16
            << "\" text-anchor=\"middle\">"
            << (e < 4 ? Fixed(std::pow(10, e), 0) : "1e" + Fixed(e, 0)) << "</text>\n";
    for (double e = ly0; e <= ly1; ++e) {
        const double v = log_y ? std::pow(10, e) : e;
        svg << "<line x1=\"" << left << "\" y1=\"" << Y(v) << "\" x2=\"" << W - right << "\" y2=\""
            << Y(v) << "\" stroke=\"#ddd\"/>\n"
            << "<text x=\"" << left - 6 << "\" y=\"" << Y(v) + 4 << "\" text-anchor=\"end\">"
            << (log_y ? (e >= 0 ? Fixed(v, 0) : Fixed(v, static_cast<int>(-e))) : Fixed(v, 0))
            << "</text>\n";
    }
    svg << "<text x=\"" << (left + W - right) / 2 << "\" y=\"" << H - 12
        << "\" text-anchor=\"middle\">" << x_label << "</text>\n"
        << "<text transform=\"translate(16," << (top + H - bottom) / 2
        << ") rotate(-90)\" text-anchor=\"middle\">" << y_label << "</text>\n";
    static const char* const kColors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd"};
    for (std::size_t k = 0; k < series.size(); ++k) {
        const char* color = kColors[k % 5];
        svg << "<polyline fill=\"none\" stroke=\"" << color << "\" stroke-width=\"2\" points=\"";
        for (auto [x, y] : series[k].points)
            if (std::isfinite(y))
                svg << X(x) << "," << Y(y) << " ";
        svg << "\"/>\n";
        for (auto [x, y] : series[k].points)
            if (std::isfinite(y))
                svg << "<circle cx=\"" << X(x) << "\" cy=\"" << Y(y) << "\" r=\"3\" fill=\""
                    << color << "\"/>\n";
        svg << "<line x1=\"" << W - right + 12 << "\" y1=\"" << top + 20 * k + 10 << "\" x2=\""
            << W - right + 32 << "\" y2=\"" << top + 20 * k + 10 << "\" stroke=\"" << color
            << "\" stroke-width=\"2\"/>\n<text x=\"" << W - right + 38 << "\" y=\""
            << top + 20 * k + 14 << "\">" << series[k].name << "</text>\n";
    }
    svg << "</svg>\n";
    return svg.str();
}

// ----- The measurements -----

struct LadderRow {
    const LadderStep* step;
    double ms;
};

struct ImageClaim {
    std::string step, scene;
    int Cw, Ch;
    long differing;
};

struct Results {
    Machine machine;
    int lanes = 2;
    std::vector<LadderRow> ladder_figure, ladder_spheres;
    int ladder_size = 600, spheres_ladder_size = 600, claim_size_spheres = 100;
    std::vector<ImageClaim> claims;
    // Two threads against one, in-process at threads_size^2 on Figure 2-10.
    int threads_size = 2400, threads_reps = 0, threads_exact_reps = 0;
    double book_1 = 0, book_2 = 0, exact_1 = 0, exact_2 = 0;
    // Every extreme scene at extreme_size^2, one thread: book, exact.
    int extreme_size = 600;
    std::vector<std::tuple<std::string, double, double>> extremes;
    // The discriminant, regions and depth views of Figure 2-10 at views_size^2, one thread:
    // view, double/book, exact.
    int views_size = 600;
    std::vector<std::tuple<std::string, double, double>> views;
    // Whole -o runs of the 2,000-sphere scene.
    int whole_size = 600;
    double whole_book_1 = 0, whole_book_2 = 0, whole_exact_1 = 0, whole_exact_2 = 0;
    // Growth.
    std::vector<Series> by_pixels, by_spheres, by_threads;
    int spheres_size = 200;
    // The write path: size, format, render, encode, write, fsync, whole run.
    struct Split {
        int size;
        std::string format;
        double render, encode, write, fsync, whole;
    };
    std::vector<Split> splits;
};

void MeasureLadder(const Written& s, int size, int reps, std::vector<LadderRow>& rows,
                   std::vector<ImageClaim>& claims, int claim_size) {
    std::vector<Canvas> canvases(Ladder().size(), Canvas(size, size));
    std::vector<std::function<void()>> contenders;
    for (std::size_t i = 0; i < Ladder().size(); ++i)
        contenders.push_back([&, i] { Ladder()[i].render(s, canvases[i]); });
    const std::vector<double> ms = Medians(contenders, reps);
    for (std::size_t i = 0; i < Ladder().size(); ++i)
        rows.push_back({&Ladder()[i], ms[i]});
    // The images, at the size the page states and the test re-renders.
    for (const LadderStep& step : Ladder()) {
        if (step.name == "double/book" || step.name == "exact: reference")
            continue; // the references themselves
        Canvas reference(claim_size, claim_size), image(claim_size, claim_size);
        RenderReference(step, s, reference);
        step.render(s, image);
        claims.push_back(
            {step.name, s.name, claim_size, claim_size, DifferingPixels(reference, image)});
    }
}

void Measure(Results& r, const Options& options, ProgressLine& progress) {
    const int reps = options.reps;
    const bool quick = options.quick;
    const fs::path root = CGFS_SOURCE_DIR;
    const Written figure = Loaded(root / "chapter02_basic/scenes/figure_2_10.scene");
    const Written spheres = Loaded(root / "bench/scenes/random_2000.scene");
    r.machine = ThisMachine();
    r.threads_reps = 2 * reps + 1, r.threads_exact_reps = 8 * reps + 1;
    r.lanes = LaneWidth();
    if (quick)
        r.ladder_size = r.spheres_ladder_size = r.claim_size_spheres = r.threads_size =
            r.extreme_size = r.whole_size = r.spheres_size = r.views_size = 48;
    double done = 0;
    const auto step = [&](double share) {
        done += share;
        progress.Update(std::min(1.0, done));
    };

    MeasureLadder(figure, r.ladder_size, reps, r.ladder_figure, r.claims, r.ladder_size);
    step(0.05);
    MeasureLadder(spheres, r.spheres_ladder_size, reps, r.ladder_spheres, r.claims,
                  r.claim_size_spheres);
    step(0.25);

    {
        Canvas a(r.threads_size, r.threads_size), b(r.threads_size, r.threads_size);
        Canvas c(r.threads_size, r.threads_size), d(r.threads_size, r.threads_size);
        // Each pair taking turns; the exact frames are short, so more of them.
        const std::vector<double> book =
            Medians({Renders(kBook, figure, a, 1), Renders(kBook, figure, b, 2)}, r.threads_reps);
        const std::vector<double> exact =
            Medians({RendersFast(figure, c, 1), RendersFast(figure, d, 2)}, r.threads_exact_reps);
        r.book_1 = book[0], r.book_2 = book[1], r.exact_1 = exact[0], r.exact_2 = exact[1];
    }
    step(0.05);

    std::vector<fs::path> extreme;
    for (const auto& entry : fs::directory_iterator(root / "chapter02_basic/scenes/extreme"))
        if (entry.path().extension() == ".scene")
            extreme.push_back(entry.path());
    std::sort(extreme.begin(), extreme.end());
    for (const fs::path& file : extreme) {
        const Written s = Loaded(file);
        Canvas a(r.extreme_size, r.extreme_size), b(r.extreme_size, r.extreme_size);
        const std::vector<double> ms =
            Medians({Renders(kBook, s, a, 1), RendersFast(s, b, 1)}, reps);
        r.extremes.emplace_back(s.name, ms[0], ms[1]);
    }
    step(0.05);

    for (View view : {View::discriminant, View::regions, View::depth}) {
        Canvas a(r.views_size, r.views_size), b(r.views_size, r.views_size);
        const auto paints = [&, view](const Variant& variant, Canvas& canvas) {
            return [&, view] { RenderView(view, variant, figure, canvas, nullptr, {}); };
        };
        const std::vector<double> ms = Medians(
            {paints(kBook, a), paints(Variant{Precision::exact, Quadratic::book}, b)}, reps);
        r.views.emplace_back(Name(view), ms[0], ms[1]);
    }
    step(0.05);

    {
        const fs::path out =
            fs::temp_directory_path() / ("cgfs-performance-" + std::to_string(getpid()) + ".ppm");
        // --quick checks the tool, not the numbers: the small scene keeps it quick.
        const std::string scene = (root / (quick ? "chapter02_basic/scenes/figure_2_10.scene"
                                                 : "bench/scenes/random_2000.scene"))
                                      .string();
        const std::string size = std::to_string(r.whole_size) + "x" + std::to_string(r.whole_size);
        const auto run = [&](const std::string& precision, int threads) {
            return [&, precision, threads] {
                WholeRun(options.program, {scene, "-o", out.string(), "--size", size, "--precision",
                                           precision, "--threads", std::to_string(threads)});
            };
        };
        const std::vector<double> ms =
            Medians({run("double", 1), run("double", 2), run("exact", 1), run("exact", 2)}, reps);
        r.whole_book_1 = ms[0], r.whole_book_2 = ms[1], r.whole_exact_1 = ms[2],
        r.whole_exact_2 = ms[3];
        std::error_code ignored;
        fs::remove(out, ignored);
    }
    step(0.2);

    // The cost as the canvas grows, on Figure 2-10, one thread.
    const FastExactSteps no_footprints{false, false, 0};
    std::vector<Series> pixels = {
        {"double/book", {}}, {"double/stable", {}}, {"exact", {}}, {"exact, no footprints", {}}};
    std::vector<int> sizes = {100, 200, 400, 800, 1600, 4096};
    if (quick)
        sizes = {16, 32};
    for (int n : sizes) {
        Canvas a(n, n), b(n, n), c(n, n), d(n, n);
        const std::vector<double> ms =
            Medians({Renders(kBook, figure, a, 1), Renders(kStable, figure, b, 1),
                     RendersFast(figure, c, 1), RendersFast(figure, d, 1, no_footprints)},
                    reps);
        for (std::size_t k = 0; k < ms.size(); ++k)
            pixels[k].points.emplace_back(double(n) * n, ms[k]);
        step(0.1 / sizes.size());
    }
    r.by_pixels = pixels;

    // The cost as spheres are added, at spheres_size^2, one thread.
    std::vector<Series> by_spheres = pixels;
    for (Series& s : by_spheres)
        s.points.clear();
    std::vector<int> counts = {1, 3, 10, 30, 100, 300, 1000, 3000, 10000};
    if (quick)
        counts = {1, 10};
    for (int n : counts) {
        const Written s = NonOverlapping(n);
        const int size = r.spheres_size;
        Canvas a(size, size), b(size, size), c(size, size), d(size, size);
        const std::vector<double> ms =
            Medians({Renders(kBook, s, a, 1), Renders(kStable, s, b, 1), RendersFast(s, c, 1),
                     RendersFast(s, d, 1, no_footprints)},
                    n >= 3000 ? std::min(reps, 3) : reps);
        for (std::size_t k = 0; k < ms.size(); ++k)
            by_spheres[k].points.emplace_back(n, ms[k]);
        step(0.15 / counts.size());
    }
    r.by_spheres = by_spheres;

    // Speedup against threads at threads_size^2.
    std::vector<Series> threads = {
        {"double/book", {}}, {"exact", {}}, {"exact, no footprints", {}}};
    {
        const int n = r.threads_size;
        std::vector<Canvas> canvases(12, Canvas(n, n));
        std::vector<std::function<void()>> contenders;
        for (int t = 1; t <= 4; ++t) {
            contenders.push_back(Renders(kBook, figure, canvases[3 * (t - 1)], t));
            contenders.push_back(RendersFast(figure, canvases[3 * (t - 1) + 1], t));
            contenders.push_back(RendersFast(figure, canvases[3 * (t - 1) + 2], t, no_footprints));
        }
        const std::vector<double> ms = Medians(contenders, reps);
        // A speed-up above the hardware threads' count has a cause this run does not
        // measure: not shown.
        for (int t = 1; t <= 4; ++t)
            for (std::size_t k = 0; k < 3; ++k) {
                const double speedup = ms[k] / ms[3 * (t - 1) + k];
                threads[k].points.emplace_back(t, speedup > r.machine.logical_cpus
                                                      ? std::numeric_limits<double>::quiet_NaN()
                                                      : speedup);
            }
    }
    r.by_threads = threads;
    step(0.05);

    // Where a -o run's time goes, on Figure 2-10 in double/book on every hardware thread.
    for (int n : quick ? std::vector<int>{48} : std::vector<int>{2400, 8192}) {
        for (ImageFormat format : {ImageFormat::ppm, ImageFormat::png}) {
            const std::string ext = format == ImageFormat::png ? "png" : "ppm";
            const fs::path out =
                fs::temp_directory_path() / ("cgfs-split-" + std::to_string(getpid()) + "." + ext);
            Canvas canvas(n, n);
            std::string bytes;
            const int hw = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
            const std::vector<double> ms = Medians(
                {Renders(kBook, figure, canvas, hw), [&] { bytes = EncodeImage(format, canvas); },
                 [&] {
                     const int fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
                     std::size_t at = 0;
                     while (at < bytes.size()) {
                         const ssize_t written = ::write(fd, bytes.data() + at, bytes.size() - at);
                         if (written <= 0)
                             break;
                         at += static_cast<std::size_t>(written);
                     }
                     ::close(fd);
                 },
                 [&] {
                     const int fd = ::open(out.c_str(), O_WRONLY);
                     ::fsync(fd);
                     ::close(fd);
                 },
                 [&] {
                     WholeRun(options.program, {"-o", out.string(), "--size",
                                                std::to_string(n) + "x" + std::to_string(n)});
                 }},
                std::min(reps, 3));
            r.splits.push_back({n, ext, ms[0], ms[1], ms[2], ms[3], ms[4]});
            std::error_code ignored;
            fs::remove(out, ignored);
        }
        step(0.05);
    }
}

// ----- The page -----

double MsOf(const std::vector<LadderRow>& rows, const std::string& name) {
    for (const LadderRow& row : rows)
        if (row.step->name == name)
            return row.ms;
    throw std::logic_error("no ladder step " + name);
}

// What more threads save, "not shown" above the hardware threads' count: two threads cannot do
// more than twice the work of one, and what else made them faster is not measured.
std::string ThreadsRatio(double x, int hardware_threads) {
    return x > hardware_threads ? "not shown" : Ratio(x);
}

// Each step's speed-up against the step it builds on (of the same thread count, but for the
// two-thread steps, which are measured against their one-thread step), and against double/book.
void LadderTable(std::ostream& md, const std::vector<LadderRow>& rows, int hardware_threads) {
    md << "| step | what it adds | threads | ms per frame | measured against | speed-up | "
          "speed-up against double/book |\n|---|---|---:|---:|---|---:|---:|\n";
    const auto speedup = [&](const LadderRow& row, const std::string& base, double base_ms,
                             int base_threads) {
        const double x = base_ms / row.ms;
        if (base == row.step->against && row.step->threads > base_threads)
            return ThreadsRatio(x, hardware_threads);
        return Ratio(x) + (row.step->threads == base_threads
                               ? ""
                               : " (" + std::to_string(row.step->threads) + " threads against " +
                                     std::to_string(base_threads) + ")");
    };
    for (const LadderRow& row : rows) {
        md << "| " << row.step->name << " | " << row.step->summary << " | " << row.step->threads
           << " | " << Ms(row.ms) << " | " << row.step->against << " | ";
        if (!row.step->against.empty())
            md << speedup(row, row.step->against, MsOf(rows, row.step->against),
                          LadderStepNamed(row.step->against).threads);
        md << " | "
           << speedup(row, rows.front().step->name, rows.front().ms, rows.front().step->threads)
           << " |\n";
    }
}

// A line under a ladder whose two-thread exact step is no faster than one thread.
void ThreadsNote(std::ostream& md, const std::vector<LadderRow>& rows) {
    const double one = MsOf(rows, "exact: widest lanes"), two = MsOf(rows, "exact: 2 threads");
    if (two >= one)
        md << "\nHere the exact image on two threads took " << Ms(two) << " ms against " << Ms(one)
           << " ms on one: see \"Speedup against threads\" below.\n";
}

std::string SeriesTable(const std::vector<Series>& series, const std::string& x_name,
                        const std::function<std::string(double)>& x_text, const std::string& unit) {
    std::ostringstream md;
    md << "| " << x_name;
    for (const Series& s : series)
        md << " | " << s.name;
    md << " |\n|---:";
    for (std::size_t k = 0; k < series.size(); ++k)
        md << "|---:";
    md << "|\n";
    for (std::size_t i = 0; i < series.front().points.size(); ++i) {
        md << "| " << x_text(series.front().points[i].first);
        for (const Series& s : series)
            md << " | "
               << (!std::isfinite(s.points[i].second) ? std::string("not shown")
                   : unit == "x"                      ? Ratio(s.points[i].second)
                                                      : Ms(s.points[i].second));
        md << " |\n";
    }
    return md.str();
}

std::string Markdown(const Results& r, const Options& options) {
    std::ostringstream md;
    // --precision exact on one thread is the widest-lanes step.
    const double fig_book = MsOf(r.ladder_figure, "double/book"),
                 fig_exact = MsOf(r.ladder_figure, "exact: widest lanes");
    md << "# How fast Chapter 2 can go\n\n"
       << "<!-- Generated by bench/performance.cpp; do not edit. Regenerate with:\n     "
       << kCommand << " -->\n\n"
       << "The listings render Figure 2-10 in double (double/book) the way the book prints "
          "them. This page measures how much faster the same images come: first on every "
          "core, then the exact image of [exact.md](exact.md), made fast step by step as "
          "[fast_exact.md](fast_exact.md) explains and proves. Every exact step renders "
          "RenderExact's image pixel for pixel, and two threads render Listing 2-2's; the one "
          "double step that leaves spheres out, as the fast exact image does, counts the pixels "
          "where its image is not the listing's (\"The images are the same\", below, "
          "checked by `tests/docs/test_performance_doc.cpp`).\n\n"
       << "Measured in one run of `bench/performance` (" << options.reps
       << " timed runs of each, after one warm-up, the contenders taking turns; medians) on "
       << r.machine.cpu << " (" << r.machine.logical_cpus << " hardware threads), built by "
       << r.machine.compiler << " with `" << r.machine.flags
       << "`. The filter's widest vectors here: " << r.lanes
       << " lanes. The machine is shared, so single numbers can be off by a tenth or more; "
          "ratios from one run are steadier.\n\n";

    md << "## The ladder, Figure 2-10 at " << r.ladder_size << " x " << r.ladder_size
       << "\n\nIn-process, the render alone. Each step's speed-up is against the step it "
          "builds on, named beside it, and against double/book on one thread; a two-thread "
          "step is measured against its one-thread step and says so, and a speed-up above the "
          "machine's hardware threads would have a cause this run does not measure, so it is "
          "not shown. *double/book: tiles and footprints* gives the listings' double "
          "arithmetic the fast exact image's tiles and footprints (`RenderBookTiles` in "
          "`bench/ladder.h`), so that the price of exactness itself can be read apart from the "
          "price of the algorithm (\"The main ratios\").\n\n";
    LadderTable(md, r.ladder_figure, r.machine.logical_cpus);
    ThreadsNote(md, r.ladder_figure);
    md << "\n## The ladder, 2,000 spheres at " << r.spheres_ladder_size << " x "
       << r.spheres_ladder_size << "\n\n"
       << "[`bench/scenes/random_2000.scene`](../bench/scenes/random_2000.scene): 2,000 random "
          "spheres of radius 0.2 to 1, centers within 30 units of the axis in x and y and "
          "40 to 90 away in z, overlaps allowed, every number with 17 significant digits. "
          "Here the listing tests 2,000 spheres per pixel, and the footprints leave a few.\n\n";
    LadderTable(md, r.ladder_spheres, r.machine.logical_cpus);
    ThreadsNote(md, r.ladder_spheres);

    const double whole_ratio = r.whole_exact_1 / r.whole_book_1;
    const double whole_threads = r.whole_book_1 / r.whole_book_2;
    const double book_threads = r.book_1 / r.book_2, exact_threads = r.exact_1 / r.exact_2;
    // The same tiles and footprints in double and in exact: exactness alone.
    const auto same_algorithm = [](const std::vector<LadderRow>& rows) {
        return MsOf(rows, "exact: + footprints") / MsOf(rows, "double/book: tiles and footprints");
    };
    md << "\n## The main ratios\n\n"
       << "What the exact image costs against double/book, each on one thread, with and without "
          "the same tiles and footprints, and what a second thread saves (below 1x, a ratio of "
          "times: the exact image takes that fraction of the other's time; a two-thread ratio "
          "above the hardware threads' count is not shown). This run:\n\n"
       << "| measured | ratio |\n|---|---:|\n"
       << "| exact / double/book, one thread each, Figure 2-10 at " << r.ladder_size
       << ", in-process | " << Ratio(fig_exact / fig_book) << " |\n"
       << "| exact / double/book, one thread each, whole `-o` PPM runs of the 2,000 spheres at "
       << r.whole_size << " (" << Ms(r.whole_exact_1) << " ms / " << Ms(r.whole_book_1) << " ms) | "
       << Ratio(whole_ratio) << " |\n"
       << "| exact: + footprints / double/book: tiles and footprints (the same tiles and "
          "footprints; exactness alone), Figure 2-10 at "
       << r.ladder_size << ", in-process | " << Ratio(same_algorithm(r.ladder_figure)) << " |\n"
       << "| the same, 2,000 spheres at " << r.spheres_ladder_size << ", in-process | "
       << Ratio(same_algorithm(r.ladder_spheres)) << " |\n"
       << "| double/book, two threads against one, Figure 2-10 at " << r.threads_size
       << ", in-process (" << Ms(r.book_1) << " ms / " << Ms(r.book_2) << " ms) | "
       << ThreadsRatio(book_threads, r.machine.logical_cpus) << " |\n"
       << "| exact, two threads against one, Figure 2-10 at " << r.threads_size << ", in-process ("
       << Ms(r.exact_1) << " ms / " << Ms(r.exact_2) << " ms) | "
       << ThreadsRatio(exact_threads, r.machine.logical_cpus) << " |\n"
       << "| double/book, two threads against one, whole `-o` runs of the 2,000 spheres at "
       << r.whole_size << " (" << Ms(r.whole_book_1) << " ms / " << Ms(r.whole_book_2) << " ms) | "
       << ThreadsRatio(whole_threads, r.machine.logical_cpus) << " |\n\n"
       << "Whole runs are the program from start to exit (`chapter02_basic SCENE -o FILE.ppm "
          "--size "
       << r.whole_size << "x" << r.whole_size
       << " --precision P --threads N`), parsing, rendering, writing and syncing the file. "
          "Exact on two threads takes "
       << Ms(r.whole_exact_2) << " ms there. The two-thread rows at " << r.threads_size
       << " are medians of " << r.threads_reps << " runs (double/book) and " << r.threads_exact_reps
       << " runs (exact, whose frames are short), each pair taking turns.\n\n";

    md << "## Exact against double/book\n\n"
       << "One thread each, in-process. At " << r.threads_size << " x " << r.threads_size
       << " on Figure 2-10: double/book " << Ms(r.book_1) << " ms, exact " << Ms(r.exact_1)
       << " ms (" << Ratio(r.exact_1 / r.book_1) << "). On every extreme scene at "
       << r.extreme_size << " x " << r.extreme_size << ":\n\n"
       << "| scene | double/book ms | exact ms | exact / double/book |\n|---|---:|---:|---:|\n";
    int faster = 0;
    for (const auto& [name, book, exact] : r.extremes) {
        md << "| " << name << " | " << Ms(book) << " | " << Ms(exact) << " | "
           << Ratio(exact / book) << " |\n";
        faster += exact < book;
    }
    md << "\nExact is faster on " << faster << " of " << r.extremes.size() << ".\n\n";

    md << "## The exact views\n\n"
       << "The views of [views.md](views.md) on Figure 2-10 at " << r.views_size << " x "
       << r.views_size
       << ", one thread, in-process. Exact lets the image's filter decide the signs and "
          "encloses depth's root in long double, GMP for the rest; the discriminant's levels are "
          "made in GMP for every pixel a sphere covers (views.md, \"Under "
          "`--precision exact`, fast\").\n\n"
       << "| view | double/book ms | exact ms | exact / double/book |\n|---|---:|---:|---:|\n";
    for (const auto& [name, book, exact] : r.views)
        md << "| " << name << " | " << Ms(book) << " | " << Ms(exact) << " | "
           << Ratio(exact / book) << " |\n";
    md << "\n";

    md << "## Cost as the work grows\n\n"
       << "One thread. \"exact, no footprints\" is the fast exact image with every tile testing "
          "every sphere (`FastExactSteps{false, false}`). The listings' series have no "
          "footprints: leaving a sphere out of a double render can change a rounded pixel "
          "(the ladder's *double/book: tiles and footprints* counts how many).\n\n"
       << "![Time against canvas pixels](images/perf_pixels.svg)\n\n"
       << SeriesTable(
              r.by_pixels, "pixels (Figure 2-10)",
              [](double x) {
                  const int n = static_cast<int>(std::lround(std::sqrt(x)));
                  return std::to_string(n) + " x " + std::to_string(n);
              },
              "ms")
       << "\n![Time against spheres](images/perf_spheres.svg)\n\n"
       << "Random spheres that do not overlap, from a fixed seed, in the region of the "
          "2,000-sphere scene, at "
       << r.spheres_size << " x " << r.spheres_size << ".\n\n"
       << SeriesTable(
              r.by_spheres, "spheres", [](double x) { return Fixed(x, 0); }, "ms")
       << "\n![Speedup against threads](images/perf_threads.svg)\n\n"
       << "Figure 2-10 at " << r.threads_size << " x " << r.threads_size << "; the machine has "
       << r.machine.logical_cpus
       << " hardware threads. Each thread count renders into a canvas of its own, and the "
          "threads are kept between renders (`WorkerPool` in `parallel/render_parallel.cpp`). Each "
          "thread takes a contiguous share of the bands (of columns for Listing 2-2, of tile rows "
          "for the exact image) and, its own done, helps another from the far end of that one "
          "(`parallel/work_shares.h`), so that neighbouring bands are written by one core. A "
          "speed-up above the hardware threads' count is not shown: its cause is not measured "
          "here.\n\n"
       << SeriesTable(
              r.by_threads, "threads", [](double x) { return Fixed(x, 0); }, "x");

    md << "\n## Where a `-o` run's time goes\n\n"
       << "Figure 2-10 in double/book on every hardware thread. *render* is the render alone; "
          "*encode* is `EncodeImage` into memory (PNG by libpng at compression level 3); "
          "*write* is write(2) of those bytes; *fsync* is the sync that makes a finished image "
          "survive a crash; *whole run* is `chapter02_basic -o FILE --size NxN` from start to "
          "exit, which streams rows to the file as they are encoded.\n\n"
       << "| size | format | render ms | encode ms | write ms | fsync ms | whole run ms | "
          "render / whole |\n|---:|---|---:|---:|---:|---:|---:|---:|\n";
    for (const Results::Split& s : r.splits)
        md << "| " << s.size << " x " << s.size << " | " << s.format << " | " << Ms(s.render)
           << " | " << Ms(s.encode) << " | " << Ms(s.write) << " | " << Ms(s.fsync) << " | "
           << Ms(s.whole) << " | " << Fixed(s.render / s.whole, 2) << " |\n";

    md << "\n## The images are the same\n\n"
       << "Each step's image against its reference: Listing 2-2 in double/book on one thread "
          "for the double steps, `RenderExact` for the exact ones. *double/book: tiles and "
          "footprints* may differ where rounding gives a sphere a root that its exact footprint "
          "rules out, or takes one away. `tests/docs/test_performance_doc.cpp` renders every "
          "row again and fails when a count changes.\n\n"
       << "| step | scene | size | pixels that differ from the reference |\n|---|---|---|---:|\n";
    for (const ImageClaim& c : r.claims)
        md << "| " << c.step << " | " << c.scene << " | " << c.Cw << " x " << c.Ch << " | "
           << c.differing << " |\n";
    md << "\n## Regenerating this page\n\n```sh\n" << kCommand << "\n```\n";
    return md.str();
}

} // namespace

int main(int argc, char** argv) {
    try {
        const Options options = ParseOptions(argc, argv);
        if (options.docs) { // before measuring, so that a bad folder fails at once
            std::error_code error;
            fs::create_directories(fs::path(*options.docs) / "images", error);
            if (error)
                throw WriteError(*options.docs + "/images: " + error.message());
        }
        Results results;
        {
            ProgressLine progress(std::cerr, ProgressLine::StderrIsTerminal());
            Measure(results, options, progress);
        }
        const std::string page = Markdown(results, options);
        std::cout << page;
        if (options.docs) {
            const fs::path dir = *options.docs;
            WriteText(dir / "images/perf_pixels.svg",
                      Plot("Time against canvas pixels, Figure 2-10, one thread", "pixels",
                           "ms per frame", results.by_pixels));
            WriteText(dir / "images/perf_spheres.svg",
                      Plot("Time against spheres, one thread", "spheres", "ms per frame",
                           results.by_spheres));
            WriteText(dir / "images/perf_threads.svg",
                      Plot("Speedup against threads", "threads", "x faster than one thread",
                           results.by_threads, false));
            WriteText(dir / "performance.md", page);
            std::cerr << "wrote " << (dir / "performance.md").string() << " and its plots\n";
        }
        return 0;
    } catch (const BenchOptionError& e) {
        std::cerr << "performance: error: " << e.what() << "\n";
        return 2;
    } catch (const WriteError& e) {
        std::cerr << "performance: error: " << e.what() << "\n";
        return 1;
    } catch (const SceneError& e) {
        std::cerr << e.what() << "\n";
        return 2;
    }
}
