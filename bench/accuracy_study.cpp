// The accuracy study (docs/accuracy.md): every variant of the chapter's arithmetic
// on the Figure 2-10 scene and on every extreme scene, timed, and compared pixel
// for pixel with the exact image.

#include "bench/bench_common.h"
#include "chapter02_basic/exact/fast/render_exact_fast.h"
#include "chapter02_basic/exact/rational.h"
#include "chapter02_basic/program/progress.h"
#include "chapter02_basic/program/scene_file.h"
#include "chapter02_basic/variants/variant.h"
#include "common/image_file.h"

#include <gmpxx.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace cgfs;

namespace {

constexpr const char* kCommand =
    "cmake --preset default && cmake --build --preset default --target accuracy_study && "
    "build/default/bench/accuracy_study --write-docs docs";

struct StudyOptions {
    std::optional<std::string> docs; // --write-docs DIR
    int reps = 9;
    int default_size = 600, extreme_size = 400;
    std::string scenes_dir = CGFS_SOURCE_DIR "/chapter02_basic/scenes/extreme";
    std::vector<std::string> only; // --scene NAME, repeatable
    int threads = 1;               // --threads N: 1 keeps Listing 2-2's own loop
};

using StudyError = BenchOptionError; // bad input: exit 2

const char* kUsage =
    R"(Usage: accuracy_study [--write-docs DIR] [--reps N] [--size N] [--scenes DIR]
                      [--scene NAME]... [--threads N]

Renders the Figure 2-10 scene at 600 x 600 and every extreme scene at N x N
(default 400) with every variant, and prints per variant and scene the median
milliseconds per frame, millions of rays per second, and the pixels that differ
from the exact image.

  --write-docs DIR   also write DIR/accuracy.md and the error maps DIR/images/error_*.png
  --reps N           timed renders per variant and scene after one warm-up, odd, 1..99 (default 9)
  --size N           side of the extreme scenes' canvas, 1..4096 (default 400)
  --scenes DIR       the extreme scenes (default: the source tree's chapter02_basic/scenes/extreme)
  --scene NAME       only this scene (figure_2_10 or an extreme scene's name); repeatable
  --threads N        render each image on N threads, 1..256 (default 1, Listing 2-2 itself)
)";

StudyOptions ParseOptions(int argc, char** argv) {
    StudyOptions options;
    for (int i = 1; i < argc; i++) {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc)
                throw StudyError("option '" + arg + "' needs a value");
            return argv[++i];
        };
        if (arg == "-h" || arg == "--help") {
            std::cout << kUsage;
            std::exit(0);
        } else if (arg == "--write-docs") {
            options.docs = value();
        } else if (arg == "--reps") {
            options.reps = ParseInt(arg, value(), 1, 99);
            if (options.reps % 2 == 0)
                throw StudyError("--reps " + std::to_string(options.reps) +
                                 ": must be odd, so that the median is one of the timings");
        } else if (arg == "--size") {
            options.extreme_size = ParseInt(arg, value(), 1, 4096);
        } else if (arg == "--scenes") {
            options.scenes_dir = value();
        } else if (arg == "--scene") {
            options.only.push_back(value());
        } else if (arg == "--threads") {
            options.threads = ParseInt(arg, value(), 1, 256);
        } else {
            throw StudyError("unknown option '" + arg + "'");
        }
    }
    if (options.docs && !options.only.empty())
        throw StudyError(
            "--scene cannot be combined with --write-docs: the page covers every scene");
    return options;
}

struct StudyScene {
    std::string name;     // the file's stem, or figure_2_10
    std::string source;   // the file, relative to the repository, for links
    std::string header;   // the file's leading comment: what it stresses, what to look for
    WrittenScene written; // the file's numbers as written; the built-in scene's doubles
    int size;
};

std::string HeaderComment(const fs::path& path);

// A scene file, its doubles and its numbers as written.
StudyScene LoadStudyScene(const fs::path& file, int size) {
    return {file.stem().string(), "chapter02_basic/scenes/extreme/" + file.filename().string(),
            HeaderComment(file), LoadWrittenScene(file.string()), size};
}

// The leading '#' lines of a scene file, without the '#'.
std::string HeaderComment(const fs::path& path) {
    std::ifstream in(path);
    std::string line, header;
    while (std::getline(in, line) && line.rfind('#', 0) == 0) {
        line.erase(0, line.size() > 1 && line[1] == ' ' ? 2 : 1);
        header += line + "\n";
    }
    return header;
}

std::vector<StudyScene> LoadScenes(const StudyOptions& options) {
    std::vector<StudyScene> scenes;
    scenes.push_back({"figure_2_10", "chapter02_basic/scene.h",
                      "The scene of Figure 2-10, built in: the book's image, Figure 2-11.\n",
                      Figure2_10Scene(), options.default_size});
    std::error_code error;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(options.scenes_dir, error))
        if (entry.path().extension() == ".scene")
            files.push_back(entry.path());
    if (error)
        throw StudyError(options.scenes_dir + ": " + error.message());
    if (files.empty())
        throw StudyError(options.scenes_dir + ": no .scene files");
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files)
        scenes.push_back(LoadStudyScene(file, options.extreme_size));
    if (!options.only.empty()) {
        for (const std::string& name : options.only)
            if (std::none_of(scenes.begin(), scenes.end(),
                             [&](const StudyScene& s) { return s.name == name; }))
                throw StudyError("--scene '" + name + "': no such scene in " + options.scenes_dir);
        std::erase_if(scenes, [&](const StudyScene& s) {
            return std::find(options.only.begin(), options.only.end(), s.name) ==
                   options.only.end();
        });
    }
    return scenes;
}

struct Measurement {
    Variant variant;
    std::optional<std::string> refused; // CheckRange's message
    double median_ms = 0, fastest_ms = 0, mrays_per_s = 0;
    long differing = 0;
    // Of those, the pixels where the exact image of the numbers the variant computes with
    // already differs from that of the scene as written; the rest are the arithmetic's.
    long input_rounding = 0;
    long Arithmetic() const { return differing - input_rounding; }
    std::vector<std::pair<int, int>> wrong; // canvas coordinates of the first few wrong pixels
    std::optional<Canvas> image;
};

const Variant kBookDouble{Precision::double_, Quadratic::book};
const Variant kStableDouble{Precision::double_, Quadratic::stable};
const Variant kExact{Precision::exact, Quadratic::book};

struct SceneResult {
    StudyScene scene;
    std::vector<Measurement> measurements; // in AllVariants() order
    ExactStats exact_stats, fast_stats;    // RenderExact's, and RenderExactFast's for one image
    // The exact images: of the scene as written, of its doubles, of those rounded to float.
    std::optional<Canvas> exact, exact_of_doubles, exact_of_floats;
    // The exact image of the numbers the variant computes with.
    const Canvas& UsedExact(const Variant& variant) const {
        return variant == kExact                        ? *exact
               : variant.precision == Precision::float_ ? *exact_of_floats
                                                        : *exact_of_doubles;
    }
    const Measurement& Of(const Variant& variant) const {
        for (const Measurement& m : measurements)
            if (m.variant == variant)
                return m;
        throw std::logic_error("no measurement of " + Name(variant));
    }
};

constexpr std::size_t kWrongListed = 8;

double Milliseconds(const Variant& variant, const StudyScene& study, Canvas& canvas, int threads) {
    const auto start = std::chrono::steady_clock::now();
    RenderVariant(variant, study.written, canvas, RenderControl{threads, nullptr, nullptr});
    const auto stop = std::chrono::steady_clock::now();
    return std::chrono::duration<double, std::milli>(stop - start).count();
}

// The scene with every number rounded to float, as the float variants compute with it.
Scene RoundedToFloat(Scene scene) {
    const auto to_float = [](double& v) { v = static_cast<double>(static_cast<float>(v)); };
    to_float(scene.Vw);
    to_float(scene.Vh);
    to_float(scene.d);
    for (Sphere& s : scene.spheres) {
        for (int k = 0; k < 3; ++k)
            to_float(s.center[k]);
        to_float(s.radius);
    }
    return scene;
}

// The exact images each variant is judged by: the scene as written, and the numbers the
// variant uses (the doubles; for float, those rounded to float), which the split needs.
void RenderExactImages(SceneResult& result) {
    const StudyScene& study = result.scene;
    result.exact.emplace(study.size, study.size);
    RenderExact(study.written, *result.exact, &result.exact_stats, {});
    Canvas fast(study.size, study.size);
    RenderExactFast(study.written, fast, &result.fast_stats, {});
    if (DifferingPixels(fast, *result.exact) != 0)
        throw std::logic_error(study.name + ": the fast exact image is not the exact image");
    result.exact_of_doubles.emplace(study.size, study.size);
    RenderExact(study.written.scene, *result.exact_of_doubles);
    if (!CheckRange({Precision::float_, Quadratic::book}, study.written.scene)) {
        result.exact_of_floats.emplace(study.size, study.size);
        RenderExact(RoundedToFloat(study.written.scene), *result.exact_of_floats);
    }
}

SceneResult Measure(const StudyScene& study, int reps, int threads, ProgressLine& progress,
                    double done, double share) {
    SceneResult result{study, {}, {}, {}, {}, {}, {}};
    for (const Variant& variant : AllVariants())
        result.measurements.push_back(
            {variant, CheckRange(variant, study.written.scene), 0, 0, 0, 0, 0, {}, {}});

    // One warm-up each, then the variants take turns, so that the machine's other load
    // falls on all of them alike and their ratios stay fair.
    std::vector<std::vector<double>> ms(result.measurements.size());
    for (int rep = -1; rep < reps; rep++)
        for (std::size_t i = 0; i < result.measurements.size(); i++) {
            Measurement& m = result.measurements[i];
            if (m.refused)
                continue;
            if (!m.image)
                m.image.emplace(study.size, study.size);
            const double t = Milliseconds(m.variant, study, *m.image, threads);
            if (rep >= 0)
                ms[i].push_back(t);
            progress.Update(done + share * (rep + 1 + double(i + 1) / result.measurements.size()) /
                                       (reps + 1));
        }
    for (std::size_t i = 0; i < result.measurements.size(); i++) {
        Measurement& m = result.measurements[i];
        if (m.refused)
            continue;
        std::sort(ms[i].begin(), ms[i].end());
        m.median_ms = ms[i][ms[i].size() / 2];
        m.fastest_ms = ms[i].front();
        m.mrays_per_s = double(study.size) * study.size / (m.median_ms * 1e3);
    }

    RenderExactImages(result);
    const Canvas& exact = *result.exact;
    for (Measurement& m : result.measurements) {
        if (!m.image)
            continue;
        const Canvas& used_exact = result.UsedExact(m.variant);
        for (int Sy = 0; Sy < study.size; Sy++)
            for (int Sx = 0; Sx < study.size; Sx++) {
                if (m.image->At(Sx, Sy) == exact.At(Sx, Sy))
                    continue;
                m.input_rounding += !(used_exact.At(Sx, Sy) == exact.At(Sx, Sy));
                if (m.differing++ < long(kWrongListed))
                    m.wrong.push_back({CanvasX(study.size, Sx), CanvasY(study.size, Sy)});
            }
    }
    std::fprintf(stderr, "  measured %s\n", study.name.c_str());
    return result;
}

// How near the ray of canvas (x, y) comes to an exact tie of TraceRay's rules, in
// rationals: a sphere met at exactly t = t_min = 1 (a + b + c = 0) or touched
// (b^2 - 4ac = 0). The gap is relative: |a + b + c| / (|a| + |b| + |c|) or
// |b^2 - 4ac| / (b^2 + |4ac|); 0 is an exact tie.
struct NearestTie {
    double gap = 1;
    std::string what; // "sphere 2 at $t = 1$", "sphere 1 tangent"
};

// Of the scene as written, which the exact image renders.
NearestTie Nearest(const StudyScene& study, int x, int y) {
    const ExactNumbers n = NumbersOf(study.written);
    const int Cw = study.size, Ch = study.size;
    const mpq_class D[3] = {mpq_class(x) * n.Vw / Cw, mpq_class(y) * n.Vh / Ch, n.d};
    NearestTie nearest;
    for (std::size_t i = 0; i < n.spheres.size(); i++) {
        const auto& [Cx, Cy, Cz, r] = n.spheres[i];
        const mpq_class CO[3] = {-Cx, -Cy, -Cz};
        const mpq_class a = D[0] * D[0] + D[1] * D[1] + D[2] * D[2];
        const mpq_class b = 2 * (CO[0] * D[0] + CO[1] * D[1] + CO[2] * D[2]);
        const mpq_class c = CO[0] * CO[0] + CO[1] * CO[1] + CO[2] * CO[2] - r * r;
        const std::string sphere = "sphere " + std::to_string(i); // from 0, as the probe counts
        const double at_t_min = mpq_class(abs(a + b + c) / (abs(a) + abs(b) + abs(c))).get_d();
        const double touch = mpq_class(abs(b * b - 4 * a * c) / (b * b + abs(4 * a * c))).get_d();
        if (at_t_min < nearest.gap)
            nearest = {at_t_min, sphere + " at $t = 1$"};
        if (touch < nearest.gap)
            nearest = {touch, sphere + " tangent"};
    }
    return nearest;
}

// Closer than double's resolution: no rounding of the book's quantities can decide it.
constexpr double kNearTie = std::numeric_limits<double>::epsilon();

// "exact tie: ...", "near-tie: ... within 3e-17", or nothing when no tie is near.
std::string TieNote(const NearestTie& tie) {
    if (tie.gap == 0)
        return "exact tie: " + tie.what;
    if (tie.gap < kNearTie) {
        char gap[32];
        std::snprintf(gap, sizeof gap, "%.1g", tie.gap);
        return "near-tie: " + tie.what + " within " + gap;
    }
    return "";
}

std::string Format(const char* format, double v) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, format, v);
    return buffer;
}

// The share of wrong pixels with enough digits that one pixel in 360000 shows.
std::string Share(long differing, int size) {
    if (differing == 0)
        return "0%";
    const double percent = 100.0 * double(differing) / (double(size) * size);
    return Format(percent >= 1 ? "%.1f%%" : "%.2g%%", percent);
}

// "double/book" -> "double-book", for file names.
std::string FileName(const Variant& variant) {
    std::string name = Name(variant);
    std::replace(name.begin(), name.end(), '/', '-');
    return name;
}

std::string ErrorMapPath(const std::string& scene, const Variant& variant) {
    return "images/error_" + scene + "_" + FileName(variant) + ".png";
}

// The marks of the error maps: a pixel the arithmetic gets wrong, and one the input's
// rounding does (the exact image of the variant's own numbers is wrong there too).
constexpr Color kArithmetic{255, 0, 255}, kInputRounding{255, 140, 0};

// The variant's image faded toward white, each pixel that differs from exact marked by a
// square 5 pixels wide in its cause's color, so that a single one still shows when the page
// shrinks it; input rounding is drawn last, on top.
Canvas ErrorMap(const Canvas& image, const Canvas& exact, const Canvas& used_exact) {
    const int Cw = image.Cw(), Ch = image.Ch();
    Canvas map(Cw, Ch);
    const auto fade = [](std::uint8_t v) { return std::uint8_t(v / 3 + 170); };
    for (int Sy = 0; Sy < Ch; Sy++)
        for (int Sx = 0; Sx < Cw; Sx++) {
            const Color c = image.At(Sx, Sy);
            map.PutPixel(Sx - Cw / 2, Ch - Ch / 2 - 1 - Sy, {fade(c.r), fade(c.g), fade(c.b)});
        }
    for (const bool input : {false, true})
        for (int Sy = 0; Sy < Ch; Sy++)
            for (int Sx = 0; Sx < Cw; Sx++)
                if (!(image.At(Sx, Sy) == exact.At(Sx, Sy)) &&
                    input == !(used_exact.At(Sx, Sy) == exact.At(Sx, Sy)))
                    for (int dy = -2; dy <= 2; dy++)
                        for (int dx = -2; dx <= 2; dx++) // PutPixel ignores what falls off
                            map.PutPixel(Sx + dx - Cw / 2, Ch - Ch / 2 - 1 - (Sy + dy),
                                         input ? kInputRounding : kArithmetic);
    return map;
}

void PrintTable(std::ostream& out, const SceneResult& r) {
    out << r.scene.name << ", " << r.scene.size << " x " << r.scene.size << "\n";
    const double base = r.Of(kBookDouble).median_ms;
    for (const Measurement& m : r.measurements) {
        char line[200];
        if (m.refused)
            std::snprintf(line, sizeof line, "  %-20s refused: %s\n", Name(m.variant).c_str(),
                          m.refused->c_str());
        else
            std::snprintf(line, sizeof line,
                          "  %-20s %10.3f ms %9.2f Mrays/s %7.2fx %8ld differ (%s)\n",
                          Name(m.variant).c_str(), m.median_ms, m.mrays_per_s, m.median_ms / base,
                          m.differing, Share(m.differing, r.scene.size).c_str());
        out << line;
    }
}

// Markdown for one scene: its header comment, the table, and the error maps.
void SceneSection(std::ostream& md, const SceneResult& r, bool extreme) {
    const int size = r.scene.size;
    md << "### " << r.scene.name << ", " << size << " x " << size << "\n\n";
    md << "[`" << r.scene.source << "`](../" << r.scene.source << ")";
    md << (extreme ? ", from its header:\n\n" : ":\n\n");
    std::istringstream header(r.scene.header);
    for (std::string line; std::getline(header, line);)
        md << "> " << line << "\n";
    md << "\n| variant | ms per frame | fastest ms | Mrays/s | time / double/book | pixels "
          "differing from exact | input rounding | arithmetic | share |\n"
          "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    const double base = r.Of(kBookDouble).median_ms;
    for (const Measurement& m : r.measurements) {
        if (m.refused) {
            md << "| " << Name(m.variant) << " | refused | | | | refused | | | |\n";
            continue;
        }
        md << "| " << Name(m.variant) << " | " << Format("%.3f", m.median_ms) << " | "
           << Format("%.3f", m.fastest_ms) << " | " << Format("%.2f", m.mrays_per_s) << " | "
           << Format("%.2fx", m.median_ms / base) << " | " << m.differing << " | "
           << m.input_rounding << " | " << m.Arithmetic() << " | " << Share(m.differing, size)
           << " |\n";
    }
    for (const Measurement& m : r.measurements)
        if (m.refused)
            md << "\n" << Name(m.variant) << " refuses the scene: \"" << *m.refused << "\"\n";
    const ExactStats& s = r.exact_stats;
    md << "\nThe exact image's filter decided " << (s.pixels - s.pixels_settled_exactly) << " of "
       << s.pixels << " pixels; GMP rationals settled " << s.pixels_settled_exactly << ".\n";
    for (const Measurement& m : r.measurements)
        if (m.differing > 0 && std::size_t(m.differing) <= kWrongListed) {
            md << "\n" << Name(m.variant) << " is wrong at canvas";
            for (std::size_t i = 0; i < m.wrong.size(); i++) {
                const auto [x, y] = m.wrong[i];
                const std::string ties = TieNote(Nearest(r.scene, x, y));
                md << (i == 0 ? " " : ", ") << "(" << x << ", " << y << ")"
                   << (ties.empty() ? "" : " [" + ties + "]");
            }
            md << ".\n";
        }
    if (extreme) {
        md << "\nError maps: each variant's image faded, its pixels that differ from the exact "
              "image marked by 5 x 5 squares, magenta for the arithmetic and orange for the "
              "input's rounding; the last is the exact image itself.\n";
        const std::size_t columns = 4;
        for (std::size_t row = 0; row < r.measurements.size(); row += columns) {
            const std::size_t end = std::min(row + columns, r.measurements.size());
            md << "\n|";
            for (std::size_t i = row; i < end; i++)
                md << " " << Name(r.measurements[i].variant) << " |";
            md << "\n|";
            for (std::size_t i = row; i < end; i++)
                md << "---|";
            md << "\n|";
            for (std::size_t i = row; i < end; i++) {
                const Measurement& m = r.measurements[i];
                if (m.refused)
                    md << " refused |";
                else
                    md << " <img src=\"" << ErrorMapPath(r.scene.name, m.variant)
                       << "\" width=\"180\" alt=\"" << Name(m.variant) << "\"> |";
            }
            md << "\n";
        }
    }
    md << "\n";
}

double GeometricMean(const std::vector<double>& v) {
    double log_sum = 0;
    for (double x : v)
        log_sum += std::log(x);
    return v.empty() ? 0 : std::exp(log_sum / double(v.size()));
}

std::string Join(const std::vector<std::string>& items) {
    if (items.empty())
        return "none";
    std::string s;
    for (std::size_t i = 0; i < items.size(); i++)
        s += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + items[i];
    return s;
}

// What one variant did over all the scenes.
struct Summary {
    Variant variant;
    double cost = 0, cost_figure = 0, worst_cost = 0; // time / double/book
    std::string worst_cost_scene;                     // where worst_cost was measured
    long worst = 0;                                   // most pixels wrong on one scene
    std::string worst_scene;                          // that scene, when worst > 0
    std::vector<std::string> wrong_on, refuses;
};

// ", all input rounding", ", 3 of them input rounding", or nothing.
std::string InputRoundingNote(const Measurement& m) {
    if (m.input_rounding == 0)
        return "";
    return m.input_rounding == m.differing
               ? ", all input rounding"
               : ", " + std::to_string(m.input_rounding) + " of them input rounding";
}

Summary Summarize(const Variant& v, const std::vector<SceneResult>& results) {
    Summary s{v, 0, 0, 0, "", 0, "", {}, {}};
    std::vector<double> ratios;
    for (const SceneResult& r : results) {
        const Measurement& m = r.Of(v);
        if (m.refused) {
            s.refuses.push_back(r.scene.name);
            continue;
        }
        const double ratio = m.median_ms / r.Of(kBookDouble).median_ms;
        ratios.push_back(ratio);
        if (s.worst_cost_scene.empty() || ratio > s.worst_cost) {
            s.worst_cost = ratio;
            s.worst_cost_scene = r.scene.name;
        }
        if (r.scene.name == "figure_2_10")
            s.cost_figure = ratio;
        if (m.differing > 0)
            s.wrong_on.push_back(r.scene.name + " (" + std::to_string(m.differing) +
                                 InputRoundingNote(m) + ")");
        if (m.differing > s.worst) {
            s.worst = m.differing;
            s.worst_scene = r.scene.name;
        }
    }
    s.cost = GeometricMean(ratios);
    return s;
}

bool Contains(const std::vector<std::string>& items, const std::string& prefix) {
    return std::any_of(items.begin(), items.end(),
                       [&](const std::string& i) { return i.rfind(prefix + " ", 0) == 0; });
}

std::string Times(double ratio) {
    return Format("%.2fx", ratio);
}

std::string Plural(long n, const std::string& one, const std::string& many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

// Which of double/stable and exact costs more, as the page prints the two ratios:
// "exact", "double/stable", or "" when they print alike.
std::string Dearer(double stable, double exact) {
    if (Times(stable) == Times(exact))
        return "";
    return exact > stable ? "exact" : "double/stable";
}

// Scene by scene, which of double/stable and exact is the dearer.
struct CostComparison {
    std::vector<std::string> exact_dearer, stable_dearer, alike; // scene names
};

CostComparison CompareCosts(const std::vector<SceneResult>& results) {
    CostComparison c;
    for (const SceneResult& r : results) {
        const double base = r.Of(kBookDouble).median_ms;
        const std::string dearer =
            Dearer(r.Of(kStableDouble).median_ms / base, r.Of(kExact).median_ms / base);
        (dearer == "exact"           ? c.exact_dearer
         : dearer == "double/stable" ? c.stable_dearer
                                     : c.alike)
            .push_back(r.scene.name);
    }
    return c;
}

// "exact is the dearer on A and B (2 of 10 scenes), double/stable on the other 8": the
// per-scene comparison in words.
std::string DearerSentence(const CostComparison& c, std::size_t scenes) {
    std::ostringstream s;
    s << "exact is the dearer of the two on ";
    if (c.exact_dearer.empty())
        s << "none of the " << scenes << " scenes";
    else
        s << Join(c.exact_dearer) << " (" << c.exact_dearer.size() << " of " << scenes
          << " scenes)";
    s << ", double/stable on ";
    if (c.stable_dearer.empty())
        s << "none";
    else if (c.alike.empty() && c.exact_dearer.empty())
        s << "all of them";
    else if (c.alike.empty())
        s << (c.stable_dearer.size() == 1 ? "the other one, " + Join(c.stable_dearer)
                                          : "the other " + std::to_string(c.stable_dearer.size()));
    else
        s << Join(c.stable_dearer);
    if (!c.alike.empty())
        s << "; the two print alike on " << Join(c.alike);
    return s.str();
}

// What a better image than the book's costs, scene by scene: double/stable and exact
// against double/book.
void PriceOfBetterImages(std::ostream& md, const std::vector<SceneResult>& results) {
    const Summary stable = Summarize(kStableDouble, results);
    const Summary exact = Summarize(kExact, results);
    md << "## What a better image costs\n\n"
          "double/book, the book's own arithmetic, is the baseline. double/stable removes the "
          "two cancellations of Listing 2-5, and exact makes every decision as real numbers "
          "would; which pixels either gets wrong is in the next table. What either costs "
          "is its time per frame divided by double/book's on the same scene (the tables' "
          "medians):\n\n"
          "| scene | double/stable | exact | the dearer |\n|---|---:|---:|---|\n";
    for (const SceneResult& r : results) {
        const double base = r.Of(kBookDouble).median_ms;
        const double s = r.Of(kStableDouble).median_ms / base, e = r.Of(kExact).median_ms / base;
        const std::string dearer = Dearer(s, e);
        md << "| " << r.scene.name << " | " << Times(s) << " | " << Times(e) << " | "
           << (dearer.empty() ? "alike" : dearer) << " |\n";
    }
    const std::string mean = Dearer(stable.cost, exact.cost);
    const std::string worst = Dearer(stable.worst_cost, exact.worst_cost);
    md << "| geometric mean | " << Times(stable.cost) << " | " << Times(exact.cost) << " | "
       << (mean.empty() ? "alike" : mean) << " |\n"
       << "| worst | " << Times(stable.worst_cost) << " (" << stable.worst_cost_scene << ") | "
       << Times(exact.worst_cost) << " (" << exact.worst_cost_scene << ") | "
       << (worst.empty() ? "alike" : worst) << " |\n\n";
    const CostComparison c = CompareCosts(results);
    std::string sentence = DearerSentence(c, results.size());
    sentence[0] = 'E';
    md << sentence << ". The geometric mean over the " << results.size() << " scenes is "
       << Times(stable.cost) << " for double/stable and " << Times(exact.cost)
       << " for exact; the worst scene costs " << Times(stable.worst_cost) << " ("
       << stable.worst_cost_scene << ") and " << Times(exact.worst_cost) << " ("
       << exact.worst_cost_scene << ")";
    if (!c.exact_dearer.empty() && !c.stable_dearer.empty())
        md << ": neither is the cheaper on every scene, and a mean hides which one costs less "
              "on a given scene";
    md << ". The timings are medians on a machine shared with other "
          "work, so a difference of a few hundredths between two ratios may reverse from one "
          "run to the next; the tests check this page's pixel counts, not its timings.\n\n";
}

// What each variant costs, where it breaks, which to use when: sentences from the numbers.
void Conclusions(std::ostream& md, const std::vector<SceneResult>& results) {
    std::map<std::string, Summary> by;
    for (const Variant& v : AllVariants())
        by.emplace(Name(v), Summarize(v, results));
    const Summary& book = by.at("double/book");
    const Summary& stable = by.at("double/stable");
    const Summary& exact = by.at("exact");
    std::uint64_t settled = 0, pixels = 0, most_settled = 0;
    std::string most_settled_scene;
    for (const SceneResult& r : results) {
        settled += r.exact_stats.pixels_settled_exactly;
        pixels += r.exact_stats.pixels;
        if (r.exact_stats.pixels_settled_exactly > most_settled) {
            most_settled = r.exact_stats.pixels_settled_exactly;
            most_settled_scene = r.scene.name;
        }
    }

    md << "## Conclusions\n\nDrawn from the tables above (generated with them). The timings "
          "are medians on a shared machine: read the ratios, not the milliseconds.\n\n";

    md << "**What each variant costs.** Time per frame relative to double/book: the geometric "
          "mean over the scenes the variant renders, on Figure 2-10 alone, and the worst "
          "scene.\n\n| variant | mean | Figure 2-10 | worst |\n|---|---:|---:|---:|\n";
    for (const Variant& v : AllVariants()) {
        const Summary& s = by.at(Name(v));
        md << "| " << Name(v) << " | " << Times(s.cost) << " | " << Times(s.cost_figure) << " | "
           << Times(s.worst_cost) << " |\n";
    }

    md << "\n**Where each breaks.** The scenes on which the variant's image differs from the "
          "exact one (pixels wrong at the scene's size) and the scenes it refuses:\n\n";
    for (const Variant& v : AllVariants()) {
        const Summary& s = by.at(Name(v));
        if (v == kExact)
            continue;
        md << "- " << Name(v) << ": wrong on " << Join(s.wrong_on);
        if (!s.refuses.empty())
            md << "; refuses " << Join(s.refuses);
        md << ".\n";
    }

    md << "\n**Which to use when.**\n\n";
    md << "- **double/book**, Listing 2-5 as printed, is the book's own arithmetic and its "
          "image: on Figure 2-10 it "
       << (book.wrong_on.empty() || !Contains(book.wrong_on, "figure_2_10")
               ? "equals the exact image"
               : "differs from the exact image")
       << ". Keep it for scenes like the book's. It breaks "
          "where the subtraction $b^2 - 4ac$ or $-b + \\sqrt{\\mathrm{disc}}$ cancels (each "
          "scene's header says why)";
    if (book.worst > 0)
        md << ": worst " << Plural(book.worst, "pixel", "pixels") << ", on " << book.worst_scene;
    md << ".\n";
    md << "- **double/stable** costs " << Times(stable.cost) << " of double/book (geometric mean; "
       << Times(stable.cost_figure) << " on Figure 2-10, " << Times(stable.worst_cost)
       << " at worst, on " << stable.worst_cost_scene << ") and is wrong on at most "
       << Plural(stable.worst, "pixel", "pixels") << " of any scene here, against double/book's "
       << book.worst << ". ";
    // The wrong pixels that SceneSection lists: those of scenes with at most kWrongListed.
    long exact_ties = 0, near_ties = 0, listed = 0, total = 0, input = 0;
    for (const SceneResult& r : results) {
        const Measurement& m = r.Of(kStableDouble);
        total += m.differing;
        input += m.input_rounding;
        if (std::size_t(m.differing) > kWrongListed)
            continue;
        for (const auto& [x, y] : m.wrong) {
            const NearestTie tie = Nearest(r.scene, x, y);
            listed++;
            exact_ties += tie.gap == 0;
            near_ties += tie.gap > 0 && tie.gap < kNearTie;
        }
    }
    const long neither = listed - exact_ties - near_ties;
    if (total == 0) {
        md << "It gets every pixel of every scene right.\n";
    } else {
        if (listed == total)
            md << "Its wrong pixels are all listed under their scenes: ";
        else
            md << "Of its " << total << " wrong pixels, " << listed
               << " are listed under their scenes (those of scenes with at most " << kWrongListed
               << "): ";
        md << Plural(exact_ties, "exact tie", "exact ties")
           << " of TraceRay's rules (a sphere met at exactly $t = t_{min}$, or touched)"
           << (neither > 0 ? ", " : " and ") << Plural(near_ties, "near-tie", "near-ties")
           << " (closer than double's resolution, $2^{-52}$ relative)";
        if (neither > 0)
            md << " and " << neither << " neither";
        md << ". A tie is a decision that any rounding makes by chance";
        if (input > 0)
            md << "; "
               << (input == total ? "all"
                                  : std::to_string(input) + " of the " + std::to_string(total))
               << " are input rounding, where the exact image of its doubles is wrong too";
        md << ".\n";
    }
    const CostComparison c = CompareCosts(results);
    long stable_wrong_where_exact_dearer = 0;
    for (const SceneResult& r : results)
        if (std::find(c.exact_dearer.begin(), c.exact_dearer.end(), r.scene.name) !=
            c.exact_dearer.end())
            stable_wrong_where_exact_dearer += r.Of(kStableDouble).differing;
    md << "- **exact** is right on every pixel by construction and costs " << Times(exact.cost)
       << " of double/book (geometric mean; " << Times(exact.cost_figure) << " on Figure 2-10, "
       << Times(exact.worst_cost) << " at worst, on " << exact.worst_cost_scene
       << "): its floating-point stages decided all but " << settled << " of the " << pixels
       << " pixels of this study, and GMP settled those. ";
    if (most_settled > 0 && most_settled_scene == exact.worst_cost_scene)
        md << "Its dearest scene is also the one where GMP settled the most pixels ("
           << most_settled << "). ";
    md << "Against double/stable: " << DearerSentence(c, results.size())
       << " (see [What a better image costs]"
       << "(#what-a-better-image-costs)). Use exact when every pixel must be right, or to "
          "check another variant";
    if (!c.exact_dearer.empty()) {
        const bool everywhere = c.exact_dearer.size() == results.size();
        md << (everywhere ? "; double/stable costs less on every scene and "
                          : "; where exact is the dearer, double/stable costs less and ");
        if (stable_wrong_where_exact_dearer == 0)
            md << "gets every pixel right " << (everywhere ? "as well" : "there too");
        else
            md << "is wrong on " << Plural(stable_wrong_where_exact_dearer, "pixel", "pixels")
               << (everywhere ? " in all" : " there");
    }
    md << ".\n";
    const Summary& fbook = by.at("float/book");
    const Summary& fstable = by.at("float/stable");
    md << "- **float** costs " << Times(fbook.cost) << " (book) and " << Times(fstable.cost)
       << " (stable) of double/book: "
       << (fbook.cost < 0.9 ? "somewhat faster, " : "no real saving in this scalar code, ")
       << "for a 24-bit significand. float/book is wrong on " << fbook.wrong_on.size() << " and "
       << "float/stable on " << fstable.wrong_on.size() << " of the "
       << results.size() - fbook.refuses.size() << " scenes float renders; it refuses "
       << Join(fbook.refuses) << ", whose magnitudes fall outside its range.";
    if (Contains(fstable.wrong_on, "giant_ground"))
        md << " The stable quadratic cannot save float on giant_ground: there "
              "$c = \\langle \\vec{CO}, \\vec{CO} \\rangle - r^2$ cancels before any root is "
              "taken.";
    md << "\n";
    const Summary& lbook = by.at("long-double/book");
    const Summary& lstable = by.at("long-double/stable");
    md << "- **long double** (x87, 64-bit significand) costs " << Times(lbook.cost)
       << " (book) and " << Times(lstable.cost)
       << " (stable): 11 more bits than double, paid for in x87 code. long-double/book is wrong "
          "on "
       << lbook.wrong_on.size() << (lbook.wrong_on.size() == 1 ? " scene, " : " scenes, ")
       << Join(lbook.wrong_on) << "; double/book on " << book.wrong_on.size();
    if (!lbook.wrong_on.empty() && lbook.wrong_on.size() < book.wrong_on.size())
        md << ": the extra bits postpone the book formula's breakdown, they do not remove it";
    md << ". long-double/stable is wrong on " << Join(lstable.wrong_on) << ".\n";
}

// The split of each count of the table above: input rounding + arithmetic.
// A table's variant columns, after its "| scene |": the names, then the rule.
void VariantColumns(std::ostream& md) {
    for (const Variant& v : AllVariants())
        md << " " << Name(v) << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < AllVariants().size(); i++)
        md << "---:|";
    md << "\n";
}

void InputRoundingAtAGlance(std::ostream& md, const std::vector<SceneResult>& results) {
    md << "\n## Input rounding and arithmetic, at a glance\n\nEach count above as input "
          "rounding + arithmetic:\n\n| scene |";
    VariantColumns(md);
    for (const SceneResult& r : results) {
        md << "| " << r.scene.name << " |";
        for (const Measurement& m : r.measurements)
            md << " "
               << (m.refused
                       ? std::string("refused")
                       : std::to_string(m.input_rounding) + " + " + std::to_string(m.Arithmetic()))
               << " |";
        md << "\n";
    }
}

// Which stage of the exact image settled how many pixels of each scene.
void ExactStages(std::ostream& md, const std::vector<SceneResult>& results) {
    md << "\n## How the exact image decides\n\nThe pixels of each exact image by the stage that "
          "settled them ([docs/exact.md](exact.md), \"The staged decision\"): the double "
          "filter's one pass over the spheres, the spheres one by one in double, "
          "double-double, and GMP rationals for what none of them could prove.\n\n"
          "| scene | pixels | one pass | sphere by sphere | double-double | GMP | "
          "decided in floating point |\n|---|---:|---:|---:|---:|---:|---:|\n";
    for (const SceneResult& r : results) {
        const ExactStats& s = r.exact_stats;
        const double decided = 100.0 * double(s.pixels - s.pixels_settled_exactly) /
                               double(std::max<std::uint64_t>(s.pixels, 1));
        md << "| " << r.scene.name << " | " << s.pixels << " | " << s.by_filter << " | "
           << s.by_sifting << " | " << s.by_double_double << " | " << s.pixels_settled_exactly
           << " | " << Format(decided == 100 ? "%.0f%%" : "%.3f%%", decided) << " |\n";
    }
    md << "\nThe same images as `--precision exact` renders them (`RenderExactFast`, "
          "[docs/fast_exact.md](fast_exact.md)): the tiles no sphere's footprint meets are "
          "background with no ray, the filter runs on eight pixels at once over the tile's "
          "candidates, and what it leaves goes through the same stages.\n\n"
          "| scene | pixels | background, no ray | filter | sphere by sphere | double-double | GMP "
          "|\n|---|---:|---:|---:|---:|---:|---:|\n";
    for (const SceneResult& r : results) {
        const ExactStats& s = r.fast_stats;
        md << "| " << r.scene.name << " | " << s.pixels << " | " << s.by_footprint << " | "
           << s.by_filter << " | " << s.by_sifting << " | " << s.by_double_double << " | "
           << s.pixels_settled_exactly << " |\n";
    }
}

std::string Markdown(const std::vector<SceneResult>& results, const StudyOptions& options) {
    const Machine machine = ThisMachine();
    std::ostringstream md;
    md << "# The price of accuracy: every variant, every scene\n\n"
          "<!-- Generated by bench/accuracy_study.cpp; do not edit by hand. -->\n\n";
    md << "Each variant of the chapter's arithmetic (`--precision`, `--quadratic`; "
          "[`chapter02_basic/variants/variant.h`](../chapter02_basic/variants/variant.h)) renders "
          "the Figure "
          "2-10 scene at "
       << options.default_size << " x " << options.default_size
       << " and every scene in [`chapter02_basic/scenes/extreme/`]"
          "(../chapter02_basic/scenes/extreme/) at "
       << options.extreme_size << " x " << options.extreme_size
       << ". Each image is compared pixel for pixel with the exact image of the same size "
          "(`--precision exact`: every decision of Listing 2-4 mathematically true for the "
          "scene as written, its decimals taken exactly, not the doubles they round to). "
          "tests/docs/test_accuracy_doc.cpp re-renders every count below and fails when one no "
          "longer matches.\n\n"
          "A differing pixel has one of two causes. It is **input rounding** when the exact "
          "image of the numbers the variant computes with (the parser's doubles; for float, "
          "those doubles rounded to float) already differs there from the exact image of the "
          "scene as written; otherwise it is **arithmetic**, the formula and the precision's "
          "own rounding. Input rounding is what no arithmetic on the rounded numbers can "
          "repair, not even exact arithmetic; arithmetic is what a better formula or a wider "
          "type can.\n\n";
    // The command that made this page: the documented one, with any option it was run with.
    std::string command = kCommand;
    if (options.reps != StudyOptions{}.reps)
        command += " --reps " + std::to_string(options.reps);
    if (options.extreme_size != StudyOptions{}.extreme_size)
        command += " --size " + std::to_string(options.extreme_size);
    if (options.scenes_dir != StudyOptions{}.scenes_dir)
        command += " --scenes " + options.scenes_dir;
    if (options.threads != 1)
        command += " --threads " + std::to_string(options.threads);
    md << "Regenerate this page and its error maps with\n\n```sh\n" << command << "\n```\n\n";
    md << "The variants (`chapter02_basic --precision P --quadratic Q`):\n\n"
          "- float, double, long-double: the scalar type of CanvasToViewport through TraceRay "
          "(Listings 2-2 to 2-5), with GLM vectors of that type ([docs/precision.md]"
          "(precision.md)).\n"
          "- book: Listing 2-5 as printed, the discriminant $b^2 - 4ac$ as `b*b - 4*a*c` and "
          "the roots $(-b \\pm \\sqrt{\\mathrm{disc}}) / 2a$ "
          "([`intersect_ray_sphere.h`](../chapter02_basic/intersect_ray_sphere.h)).\n"
          "- stable: the discriminant in the geometric form of Haines, Guenther and "
          "Akenine-Moeller (Ray Tracing Gems, ch. 7), $4a(r^2 - \\lvert \\ell \\rvert^2)$, and the "
          "roots $q/a$ and $c/q$ ([`arithmetic/intersect_ray_sphere_stable.h`]"
          "(../chapter02_basic/arithmetic/intersect_ray_sphere_stable.h)).\n"
          "- exact: every decision of Listings 2-2 and 2-4 mathematically true for the scene "
          "as written (each decimal exactly, digits over a power of ten) and the rational rays "
          "of E1..E3; a floating-point filter whose proven bound covers the inputs' rounding "
          "too, GMP rationals where it cannot decide ([docs/exact.md](exact.md)).\n\n";
    md << "- Machine: " << machine.cpu << ", " << machine.logical_cpus
       << " logical CPUs (from /proc/cpuinfo), shared with other work while measuring.\n"
       << "- Compiler: " << machine.compiler << ", build type " << CGFS_BUILD_TYPE << ", flags `"
       << machine.flags << "`.\n"
       << "- Timing: in-process renders through `RenderVariant`, one warm-up, then " << options.reps
       << " timed with `std::chrono::steady_clock`; the tables give the median. "
          "Mrays/s = primary rays (pixels) per second at the median.\n"
       << "- A refused variant is one whose stated range of magnitudes (`CheckRange`) does "
          "not hold the scene; it renders nothing.\n\n";

    PriceOfBetterImages(md, results);

    md << "## Pixels differing from exact, at a glance\n\n| scene |";
    VariantColumns(md);
    for (const SceneResult& r : results) {
        md << "| [" << r.scene.name << "](#" << r.scene.name << "-" << r.scene.size << "-x-"
           << r.scene.size << ") |";
        for (const Measurement& m : r.measurements)
            md << " " << (m.refused ? std::string("refused") : std::to_string(m.differing)) << " |";
        md << "\n";
    }
    InputRoundingAtAGlance(md, results);
    ExactStages(md, results);
    md << "\n## The scenes\n\n";
    for (const SceneResult& r : results)
        SceneSection(md, r, r.scene.name != "figure_2_10");
    Conclusions(md, results);
    return md.str();
}

// Writes through a temporary file in the same folder, so a failure leaves no half-written page.
void WriteDocs(const fs::path& dir, const std::vector<SceneResult>& results,
               const StudyOptions& options) {
    for (const SceneResult& r : results) {
        if (r.scene.name == "figure_2_10")
            continue;
        const Canvas& exact = *r.exact;
        for (const Measurement& m : r.measurements) {
            if (!m.image)
                continue;
            WriteImage((dir / ErrorMapPath(r.scene.name, m.variant)).string(),
                       m.variant == kExact ? exact
                                           : ErrorMap(*m.image, exact, r.UsedExact(m.variant)));
        }
    }
    WriteText(dir / "accuracy.md", Markdown(results, options));
}

} // namespace

int main(int argc, char** argv) {
    try {
        const StudyOptions options = ParseOptions(argc, argv);
        if (options.docs) { // before the long measurement, so that a bad folder fails at once
            std::error_code error;
            const fs::path images = fs::path(*options.docs) / "images";
            fs::create_directories(images, error);
            if (error)
                throw WriteError(images.string() + ": " + error.message());
        }
        const std::vector<StudyScene> scenes = LoadScenes(options);
        std::vector<SceneResult> results;
        ProgressLine progress(std::cerr, ProgressLine::StderrIsTerminal());
        for (std::size_t k = 0; k < scenes.size(); ++k) {
            results.push_back(Measure(scenes[k], options.reps, options.threads, progress,
                                      double(k) / scenes.size(), 1.0 / scenes.size()));
            progress.Clear();
            PrintTable(std::cout, results.back());
        }
        if (options.docs) {
            WriteDocs(*options.docs, results, options);
            std::cout << "wrote " << (fs::path(*options.docs) / "accuracy.md").string()
                      << " and its error maps\n";
        }
        return 0;
    } catch (const StudyError& e) {
        std::cerr << "accuracy_study: error: " << e.what() << "\n";
        return 2;
    } catch (const SceneError& e) {
        std::cerr << e.what() << "\n";
        return 2;
    } catch (const WriteError& e) {
        std::cerr << "accuracy_study: error: " << e.what() << "\n";
        return 1;
    } catch (const ImageFileError& e) {
        std::cerr << "accuracy_study: error: " << e.what() << "\n";
        return 1;
    }
}
