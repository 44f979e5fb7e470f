#pragma once
// The accuracy study's measurements: each variant on each scene, timed, and its pixels
// against the exact image's, with the exact ties that explain them.

#include "bench/accuracy/options.h"
#include "bench/bench_common.h"
#include "chapter02_basic/exact/render_exact.h"
#include "chapter02_basic/program/progress.h"
#include "chapter02_basic/variants/variant.h"
#include "common/canvas.h"

#include <filesystem>
#include <limits>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace cgfs::accuracy {

namespace fs = std::filesystem;

struct StudyScene {
    std::string name;     // the file's stem, or figure_2_10
    std::string source;   // the file, relative to the repository, for links
    std::string header;   // the file's leading comment: what it stresses, what to look for
    WrittenScene written; // the file's numbers as written; the built-in scene's doubles
    int size;
};

std::vector<StudyScene> LoadScenes(const StudyOptions& options);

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

inline const Variant kBookDouble{Precision::double_, Quadratic::book};

inline const Variant kStableDouble{Precision::double_, Quadratic::stable};

inline const Variant kExact{Precision::exact, Quadratic::book};

struct SceneResult {
    StudyScene scene;
    std::vector<Measurement> measurements;   // in AllVariants() order
    ExactImageStats exact_stats, fast_stats; // RenderExact's, and RenderExactFast's for one image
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

inline constexpr std::size_t kWrongListed = 8;

SceneResult Measure(const StudyScene& study, int reps, int threads, ProgressLine& progress,
                    double done, double share);

// How near the ray of canvas (x, y) comes to an exact tie of TraceRay's rules, in
// rationals: a sphere met at exactly t = t_min = 1 (a + b + c = 0) or touched
// (b^2 - 4ac = 0). The gap is relative: |a + b + c| / (|a| + |b| + |c|) or
// |b^2 - 4ac| / (b^2 + |4ac|); 0 is an exact tie.
struct NearestTie {
    double gap = 1;
    std::string what; // "sphere 2 at $t = 1$", "sphere 1 tangent"
};

// Of the scene as written, which the exact image renders.
NearestTie Nearest(const StudyScene& study, int x, int y);

// Closer than double's resolution: no rounding of the book's quantities can decide it.
inline constexpr double kNearTie = std::numeric_limits<double>::epsilon();

// "exact tie: ...", "near-tie: ... within 3e-17", or nothing when no tie is near.
std::string TieNote(const NearestTie& tie);

} // namespace cgfs::accuracy
