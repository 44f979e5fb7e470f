#pragma once
// What the performance page times: its scenes, the renders as contenders taking turns, and
// whole runs of the program.

#include "chapter02_basic/exact/fast/render_exact_fast.h"
#include "chapter02_basic/exact/written_scene.h"
#include "chapter02_basic/variants/variant.h"
#include "common/canvas.h"

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace cgfs::performance {

// A scene as written, which the exact image takes, and the name the page gives it.
struct Written : WrittenScene {
    std::string name;
};

Written Loaded(const std::filesystem::path& file);

// n spheres, none overlapping another, from a fixed seed: radius 0.2 to 1, centers within
// 30 units of the axis in x and y and 40 to 90 away in z, each number with 17 digits.
Written NonOverlapping(int n);

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point start); // ms

// Each contender once per round after one warm-up round, so that the machine's other load
// falls on all of them alike; the median of each, in ms. Each contender's spread (its upper
// quartile over its lower) is kept for WorstSpread.
std::vector<double> Medians(const std::vector<std::function<void()>>& contenders, int reps);

// The largest spread of any contender's runs since the process began (1 when none spread):
// how much the machine's other load disturbed this run.
double WorstSpread();

// The program run whole with these arguments, its output thrown away; the wall time in ms.
double WholeRun(const std::string& program, const std::vector<std::string>& args);

inline const Variant kBook{Precision::double_, Quadratic::book};
inline const Variant kStable{Precision::double_, Quadratic::stable};

// A render of s into canvas on `threads` threads, as a contender.
std::function<void()> Renders(const Variant& variant, const Written& s, Canvas& canvas,
                              int threads);
std::function<void()> RendersFast(const Written& s, Canvas& canvas, int threads,
                                  FastExactSteps steps = {});

} // namespace cgfs::performance
