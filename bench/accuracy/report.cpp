#include "bench/accuracy/report.h"

#include "chapter02_basic/exact/fast/render_exact_fast.h"
#include "chapter02_basic/program/progress.h"
#include "chapter02_basic/program/scene_file.h"
#include "chapter02_basic/variants/variant.h"
#include "common/image_file.h"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gmpxx.h>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace cgfs::accuracy {

namespace {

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

} // namespace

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

namespace {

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
    const ExactImageStats& s = r.exact_stats;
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
        const ExactImageStats& s = r.exact_stats;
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
        const ExactImageStats& s = r.fast_stats;
        md << "| " << r.scene.name << " | " << s.pixels << " | " << s.by_footprint << " | "
           << s.by_filter << " | " << s.by_sifting << " | " << s.by_double_double << " | "
           << s.pixels_settled_exactly << " |\n";
    }
}

std::string Markdown(const std::vector<SceneResult>& results, const StudyOptions& options) {
    const Machine machine = ThisMachine();
    std::ostringstream md;
    md << "# The price of accuracy: every variant, every scene\n\n"
          "<!-- Generated by bench/accuracy/ (accuracy_study); do not edit by hand. -->\n\n";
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
          "type can.\n\n"
          "Every image here is one ray per pixel, through the corner of the pixel's square, as "
          "Listing 2-2 has it. The error of that one ray against the color seen through the "
          "whole square (most often far larger than the rounding counted here) is measured in "
          "[square.md](square.md).\n\n";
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

} // namespace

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

} // namespace cgfs::accuracy
