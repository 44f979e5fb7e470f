#pragma once
// The square study's measurements (docs/square.md): every fill of one scene, timed, and
// compared with the certified predominant and average images.

#include "chapter02_basic/exact/written_scene.h"
#include "chapter02_basic/square/fill.h"
#include "chapter02_basic/variants/variant.h"
#include "common/canvas.h"

#include <string>
#include <vector>

namespace cgfs::square_study {

struct FillRow {
    Fill fill;
    Variant variant;
    double ms = 0;            // median of the timed renders
    long not_predominant = 0; // pixels whose color is not the certified predominant one
    double mean_error = 0;    // mean |channel - certified average| over every channel
    int max_error = 0;        // the largest such difference
};

struct SceneStudy {
    std::string name;
    int size = 0;
    double predominant_ms = 0, average_ms = 0;
    long predominant_unsettled = 0, average_unsettled = 0;
    long rounding_wrong = 0; // double/book's corner image against the exact one-ray image
    std::vector<FillRow> rows;
    Canvas predominant{1, 1}, average{1, 1};
    std::vector<std::pair<Fill, Canvas>> pictures; // corner, center, 4x4 in double/book
};

// Median milliseconds of `reps` renders after one warm-up.
double MedianMs(int reps, const std::function<void()>& render);

SceneStudy Study(const std::string& name, const WrittenScene& scene, int size, int reps,
                 int threads);

// Figure 2-10 at size x size with the certified fills on 1 and on 2 threads, and the book's
// one-ray render on 1: what section "How fast" quotes.
struct Speed {
    double corner_ms = 0, predominant_ms = 0, average_ms = 0, predominant_two_ms = 0,
           average_two_ms = 0;
};
Speed MeasureSpeed(int size, int reps);

} // namespace cgfs::square_study
