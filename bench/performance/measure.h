#pragma once
// What the performance page measures, in one run.

#include "bench/bench_common.h"
#include "bench/performance/ladder.h"
#include "bench/performance/options.h"
#include "bench/performance/plot.h"
#include "chapter02_basic/program/progress.h"

#include <string>
#include <tuple>
#include <vector>

namespace cgfs::performance {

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
    // The largest spread of one measurement's runs (WorstSpread), 1 when they agree.
    double spread = 1;
};

// Every measurement of the page, the progress line following.
void Measure(Results& r, const Options& options, ProgressLine& progress);

} // namespace cgfs::performance
