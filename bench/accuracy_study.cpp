// The accuracy study (docs/accuracy.md): every variant of the chapter's arithmetic
// on the Figure 2-10 scene and on every extreme scene, timed, and compared pixel
// for pixel with the exact image.

#include "exact_render.h"
#include "image_file.h"
#include "scene_file.h"
#include "variant.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace cgfs;

namespace {

constexpr const char* kCommand = "cmake --build --preset default --target accuracy_study && "
                                 "build/default/bench/accuracy_study --write-docs docs";

struct StudyOptions {
    std::optional<std::string> docs; // --write-docs DIR
    int reps = 9;
    int default_size = 600, extreme_size = 400;
    std::string scenes_dir = CGFS_SOURCE_DIR "/chapter02_basic/scenes/extreme";
    std::vector<std::string> only; // --scene NAME, repeatable
};

struct StudyError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

const char* kUsage =
    R"(Usage: accuracy_study [--write-docs DIR] [--reps N] [--size N] [--scenes DIR]
                      [--scene NAME]...

Renders the Figure 2-10 scene at 600 x 600 and every extreme scene at N x N
(default 400) with every variant, and prints per variant and scene the median
milliseconds per frame, millions of rays per second, and the pixels that differ
from the exact image.

  --write-docs DIR   also write DIR/accuracy.md and the error maps DIR/images/error_*.png
  --reps N           timed renders per variant and scene after one warm-up, odd, 1..99 (default 9)
  --size N           side of the extreme scenes' canvas, 1..4096 (default 400)
  --scenes DIR       the extreme scenes (default: the source tree's chapter02_basic/scenes/extreme)
  --scene NAME       only this scene (figure_2_10 or an extreme scene's name); repeatable
)";

int ParseInt(const std::string& option, const std::string& text, int low, int high) {
    if (text.empty() || text.size() > 5 ||
        text.find_first_not_of("0123456789") != std::string::npos)
        throw StudyError(option + " '" + text + "': expected a whole number");
    const int value = std::stoi(text);
    if (value < low || value > high)
        throw StudyError(option + " '" + text + "': must be " + std::to_string(low) + ".." +
                         std::to_string(high));
    return value;
}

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
        } else {
            throw StudyError("unknown option '" + arg + "'");
        }
    }
    return options;
}

struct StudyScene {
    std::string name;   // the file's stem, or figure_2_10
    std::string source; // the file, relative to the repository, for links
    std::string header; // the file's leading comment: what it stresses, what to look for
    Scene scene;
    int size;
};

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
        scenes.push_back({file.stem().string(),
                          "chapter02_basic/scenes/extreme/" + file.filename().string(),
                          HeaderComment(file), LoadSceneFile(file.string()), options.extreme_size});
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
    double median_ms = 0, mrays_per_s = 0;
    long differing = 0;
    std::optional<Canvas> image;
};

struct SceneResult {
    StudyScene scene;
    std::vector<Measurement> measurements; // in AllVariants() order
    ExactStats exact_stats;
    const Measurement& Of(const Variant& variant) const {
        for (const Measurement& m : measurements)
            if (m.variant == variant)
                return m;
        throw std::logic_error("no measurement of " + Name(variant));
    }
};

const Variant kBookDouble{Precision::double_, Quadratic::book};
const Variant kStableDouble{Precision::double_, Quadratic::stable};
const Variant kExact{Precision::exact, Quadratic::book};

// The median of `reps` timed renders after one warm-up, in milliseconds.
double MedianMilliseconds(int reps, const Variant& variant, const Scene& scene, Canvas& canvas) {
    RenderVariant(variant, scene, canvas);
    std::vector<double> ms;
    for (int i = 0; i < reps; i++) {
        const auto start = std::chrono::steady_clock::now();
        RenderVariant(variant, scene, canvas);
        const auto stop = std::chrono::steady_clock::now();
        ms.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
    }
    std::sort(ms.begin(), ms.end());
    return ms[ms.size() / 2];
}

long Differing(const Canvas& a, const Canvas& b) {
    long n = 0;
    for (std::size_t i = 0; i < a.Pixels().size(); i++)
        n += !(a.Pixels()[i] == b.Pixels()[i]);
    return n;
}

SceneResult Measure(const StudyScene& study, int reps) {
    SceneResult result{study, {}, {}};
    for (const Variant& variant : AllVariants()) {
        Measurement m{variant, CheckRange(variant, study.scene), 0, 0, 0, std::nullopt};
        if (!m.refused) {
            Canvas canvas(study.size, study.size);
            m.median_ms = MedianMilliseconds(reps, variant, study.scene, canvas);
            m.mrays_per_s = double(study.size) * study.size / (m.median_ms * 1e3);
            m.image = canvas;
        }
        result.measurements.push_back(std::move(m));
        std::fprintf(stderr, "  %-20s %-18s done\n", study.name.c_str(), Name(variant).c_str());
    }
    Canvas exact(study.size, study.size);
    RenderExact(study.scene, exact, &result.exact_stats);
    for (Measurement& m : result.measurements)
        if (m.image)
            m.differing = Differing(*m.image, exact);
    return result;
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

// The variant's image faded toward white, its pixels that differ from exact in magenta.
Canvas ErrorMap(const Canvas& image, const Canvas& exact) {
    Canvas map(image.Cw(), image.Ch());
    for (int Sy = 0; Sy < image.Ch(); Sy++)
        for (int Sx = 0; Sx < image.Cw(); Sx++) {
            const Color c = image.At(Sx, Sy);
            const auto fade = [](std::uint8_t v) { return std::uint8_t(v / 3 + 170); };
            const Color shown =
                c == exact.At(Sx, Sy) ? Color{fade(c.r), fade(c.g), fade(c.b)} : Color{255, 0, 255};
            map.PutPixel(Sx - image.Cw() / 2, image.Ch() - image.Ch() / 2 - 1 - Sy, shown);
        }
    return map;
}

struct Machine {
    std::string cpu, compiler, flags;
    int logical_cpus = 0;
};

Machine ThisMachine() {
    Machine machine;
    std::ifstream cpuinfo("/proc/cpuinfo");
    std::string line;
    while (std::getline(cpuinfo, line)) {
        if (line.rfind("processor", 0) == 0)
            machine.logical_cpus++;
        if (machine.cpu.empty() && line.rfind("model name", 0) == 0) {
            const std::size_t colon = line.find(':');
            if (colon != std::string::npos)
                machine.cpu = line.substr(line.find_first_not_of(' ', colon + 1));
        }
    }
    if (machine.cpu.empty())
        machine.cpu = "unknown (no model name in /proc/cpuinfo)";
#if defined(__clang__)
    machine.compiler = "clang++ " __clang_version__;
#elif defined(__GNUC__)
    machine.compiler = "g++ " __VERSION__;
#else
    machine.compiler = "an unknown compiler";
#endif
    machine.flags = CGFS_CXX_FLAGS;
    return machine;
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
    md << "\n| variant | ms per frame | Mrays/s | time / double/book | pixels differing from exact "
          "| share |\n|---|---:|---:|---:|---:|---:|\n";
    const double base = r.Of(kBookDouble).median_ms;
    for (const Measurement& m : r.measurements) {
        if (m.refused) {
            md << "| " << Name(m.variant) << " | refused | | | refused | |\n";
            continue;
        }
        md << "| " << Name(m.variant) << " | " << Format("%.3f", m.median_ms) << " | "
           << Format("%.2f", m.mrays_per_s) << " | " << Format("%.2fx", m.median_ms / base) << " | "
           << m.differing << " | " << Share(m.differing, size) << " |\n";
    }
    for (const Measurement& m : r.measurements)
        if (m.refused)
            md << "\n" << Name(m.variant) << " refuses the scene: \"" << *m.refused << "\"\n";
    const ExactStats& s = r.exact_stats;
    md << "\nThe exact image's filter decided " << (s.pixels - s.pixels_settled_exactly) << " of "
       << s.pixels << " pixels; GMP rationals settled " << s.pixels_settled_exactly << ".\n";
    if (extreme) {
        md << "\nError maps: each variant's image faded, the pixels that differ from the exact "
              "image in magenta (the last is the exact image itself).\n\n";
        md << "|";
        for (const Measurement& m : r.measurements)
            md << " " << Name(m.variant) << " |";
        md << "\n|";
        for (std::size_t i = 0; i < r.measurements.size(); i++)
            md << "---|";
        md << "\n|";
        for (const Measurement& m : r.measurements) {
            if (m.refused)
                md << " refused |";
            else
                md << " <img src=\"" << ErrorMapPath(r.scene.name, m.variant)
                   << "\" width=\"120\" alt=\"" << Name(m.variant) << "\"> |";
        }
        md << "\n";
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

// What each variant costs, where it breaks, which to use when: sentences from the numbers.
void Conclusions(std::ostream& md, const std::vector<SceneResult>& results) {
    const SceneResult* fig = nullptr;
    for (const SceneResult& r : results)
        if (r.scene.name == "figure_2_10")
            fig = &r;

    md << "## Conclusions\n\nDrawn from the tables above; the timings are medians on a "
          "shared machine, so read ratios, not milliseconds.\n\n";

    md << "**What each variant costs.** Time per frame relative to double/book, as the "
          "geometric mean over the scenes each variant renders";
    if (fig)
        md << " (and on the Figure 2-10 scene alone)";
    md << ":\n\n";
    for (const Variant& v : AllVariants()) {
        std::vector<double> ratios;
        for (const SceneResult& r : results)
            if (!r.Of(v).refused)
                ratios.push_back(r.Of(v).median_ms / r.Of(kBookDouble).median_ms);
        md << "- " << Name(v) << ": " << Format("%.2fx", GeometricMean(ratios));
        if (fig && !fig->Of(v).refused)
            md << " (" << Format("%.2fx", fig->Of(v).median_ms / fig->Of(kBookDouble).median_ms)
               << ")";
        md << "\n";
    }

    md << "\n**Where each breaks.** Scenes on which the variant's image differs from the "
          "exact one (pixels wrong), and scenes it refuses:\n\n";
    for (const Variant& v : AllVariants()) {
        if (v == kExact)
            continue;
        std::vector<std::string> broken, refused;
        long worst = 0;
        for (const SceneResult& r : results) {
            const Measurement& m = r.Of(v);
            if (m.refused)
                refused.push_back(r.scene.name);
            else if (m.differing > 0)
                broken.push_back(r.scene.name + " (" + std::to_string(m.differing) + ")");
            if (!m.refused)
                worst = std::max(worst, m.differing);
        }
        md << "- " << Name(v) << ": wrong on " << Join(broken);
        if (!refused.empty())
            md << "; refuses " << Join(refused);
        md << ".\n";
    }

    // The recommendation follows the numbers: the cheapest variant that stays within a
    // handful of pixels everywhere, and what the others buy.
    md << "\n**Which to use when.**\n\n";
    long stable_worst = 0, book_worst = 0;
    std::vector<std::string> book_breaks;
    for (const SceneResult& r : results) {
        stable_worst = std::max(stable_worst, r.Of(kStableDouble).differing);
        book_worst = std::max(book_worst, r.Of(kBookDouble).differing);
        if (r.Of(kBookDouble).differing > r.Of(kStableDouble).differing)
            book_breaks.push_back(r.scene.name);
    }
    md << "- double/book, Listing 2-5 as printed, is the book's image and the right choice "
          "for scenes like the book's: on Figure 2-10 it "
       << (fig && fig->Of(kBookDouble).differing == 0 ? "matches the exact image exactly"
                                                      : "differs from the exact image")
       << ". It is worse than double/stable on " << Join(book_breaks) << ", at worst " << book_worst
       << " pixels wrong.\n";
    md << "- double/stable is wrong on at most " << stable_worst
       << " pixels of any scene here, the cheapest variant that is (nearly) right everywhere; "
          "use it whenever spheres are far or small compared with their distance, or the "
          "camera is near a surface.\n";
    md << "- float saves memory, not time here (scalar code), and its 24-bit significand "
          "fails wherever the scene's magnitudes span more than a few digits; the stable "
          "quadratic repairs the discriminant but not c = <CO, CO> - r^2, which cancels "
          "when the camera is near a large sphere.\n";
    md << "- long double buys 11 more bits at x87 speed; with the book formula it still "
          "breaks where the cancellation outgrows those bits.\n";
    md << "- exact is the reference: every pixel right by construction, at the cost above; "
          "use it to check the others, or when a single wrong pixel matters.\n";
}

void Targets(std::ostream& md, const SceneResult* fig, const std::vector<SceneResult>& results) {
    md << "## Against the targets\n\nReported, not asserted (issue 4, item 9).\n\n";
    std::vector<double> stable;
    for (const SceneResult& r : results)
        stable.push_back(r.Of(kStableDouble).median_ms / r.Of(kBookDouble).median_ms);
    if (fig) {
        const double s = fig->Of(kStableDouble).median_ms / fig->Of(kBookDouble).median_ms;
        const double e = fig->Of(kExact).median_ms / fig->Of(kBookDouble).median_ms;
        md << "- double/stable within 1.5x of double/book: " << Format("%.2fx", s)
           << " on Figure 2-10 at " << fig->scene.size << " x " << fig->scene.size << ", "
           << Format("%.2fx", *std::max_element(stable.begin(), stable.end()))
           << " at worst over all scenes: "
           << (*std::max_element(stable.begin(), stable.end()) <= 1.5 ? "met" : "not met") << ".\n";
        md << "- exact within 2x of double/book on Figure 2-10 at " << fig->scene.size << " x "
           << fig->scene.size << ": " << Format("%.2fx", e) << ", " << (e <= 2 ? "met" : "not met")
           << ".\n\n";
    }
}

std::string Markdown(const std::vector<SceneResult>& results, const StudyOptions& options) {
    const Machine machine = ThisMachine();
    std::ostringstream md;
    md << "# The price of accuracy: every variant, every scene\n\n"
          "<!-- Generated by bench/accuracy_study.cpp; do not edit by hand. -->\n\n";
    md << "Each variant of the chapter's arithmetic (`--precision`, `--quadratic`; "
          "[`chapter02_basic/variant.h`](../chapter02_basic/variant.h)) renders the Figure "
          "2-10 scene at "
       << options.default_size << " x " << options.default_size
       << " and every scene in [`chapter02_basic/scenes/extreme/`]"
          "(../chapter02_basic/scenes/extreme/) at "
       << options.extreme_size << " x " << options.extreme_size
       << ". Each image is compared pixel for pixel with the exact image of the same size "
          "(`--precision exact`: every decision of Listing 2-4 mathematically true for the "
          "scene's numbers). tests/test_accuracy_doc.cpp re-renders every count below and "
          "fails when one no longer matches.\n\n";
    md << "Regenerate this page and its error maps with\n\n```sh\n" << kCommand << "\n```\n\n";
    md << "- Machine: " << machine.cpu << ", " << machine.logical_cpus
       << " logical CPUs (from /proc/cpuinfo), shared with other work while measuring.\n"
       << "- Compiler: " << machine.compiler << ", build type " << CGFS_BUILD_TYPE << ", flags `"
       << machine.flags << "`.\n"
       << "- Timing: in-process renders through `RenderVariant`, one warm-up, then " << options.reps
       << " timed with `std::chrono::steady_clock`; the tables give the median. "
          "Mrays/s = primary rays (pixels) per second at the median.\n"
       << "- A refused variant is one whose stated range of magnitudes (`CheckRange`) does "
          "not hold the scene; it renders nothing.\n\n";

    const SceneResult* fig = nullptr;
    for (const SceneResult& r : results)
        if (r.scene.name == "figure_2_10")
            fig = &r;
    Targets(md, fig, results);

    md << "## Pixels differing from exact, at a glance\n\n| scene |";
    for (const Variant& v : AllVariants())
        md << " " << Name(v) << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < AllVariants().size(); i++)
        md << "---:|";
    md << "\n";
    for (const SceneResult& r : results) {
        md << "| [" << r.scene.name << "](#" << r.scene.name << "-" << r.scene.size << "-x-"
           << r.scene.size << ") |";
        for (const Measurement& m : r.measurements)
            md << " " << (m.refused ? std::string("refused") : std::to_string(m.differing)) << " |";
        md << "\n";
    }
    md << "\n## The scenes\n\n";
    for (const SceneResult& r : results)
        SceneSection(md, r, r.scene.name != "figure_2_10");
    Conclusions(md, results);
    return md.str();
}

// Writes through a temporary file in the same folder, so a failure leaves no half-written page.
void WriteText(const fs::path& path, const std::string& text) {
    const fs::path temporary = path.string() + ".tmp";
    {
        std::ofstream out(temporary, std::ios::binary);
        out << text;
        out.flush();
        if (!out) {
            std::error_code ignored;
            fs::remove(temporary, ignored);
            throw StudyError(path.string() + ": cannot write");
        }
    }
    std::error_code error;
    fs::rename(temporary, path, error);
    if (error) {
        fs::remove(temporary, error);
        throw StudyError(path.string() + ": " + error.message());
    }
}

void WriteDocs(const fs::path& dir, const std::vector<SceneResult>& results,
               const StudyOptions& options) {
    std::error_code error;
    fs::create_directories(dir / "images", error);
    if (error)
        throw StudyError((dir / "images").string() + ": " + error.message());
    for (const SceneResult& r : results) {
        if (r.scene.name == "figure_2_10")
            continue;
        const Canvas& exact = *r.Of(kExact).image;
        for (const Measurement& m : r.measurements) {
            if (!m.image)
                continue;
            WriteImage((dir / ErrorMapPath(r.scene.name, m.variant)).string(),
                       m.variant == kExact ? exact : ErrorMap(*m.image, exact));
        }
    }
    WriteText(dir / "accuracy.md", Markdown(results, options));
}

} // namespace

int main(int argc, char** argv) {
    try {
        const StudyOptions options = ParseOptions(argc, argv);
        const std::vector<StudyScene> scenes = LoadScenes(options);
        std::vector<SceneResult> results;
        for (const StudyScene& scene : scenes) {
            results.push_back(Measure(scene, options.reps));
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
    } catch (const ImageFileError& e) {
        std::cerr << "accuracy_study: error: " << e.what() << "\n";
        return 1;
    }
}
