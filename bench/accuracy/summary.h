#pragma once
// Numbers in words, and what the study's measurements sum to, for the page.

#include "bench/accuracy/study.h"
#include "bench/bench_common.h"
#include "chapter02_basic/exact/render_exact.h"
#include "chapter02_basic/program/progress.h"
#include "chapter02_basic/variants/variant.h"
#include "common/canvas.h"

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace cgfs::accuracy {

namespace fs = std::filesystem;

std::string Format(const char* format, double v);

// The share of wrong pixels with enough digits that one pixel in 360000 shows.
std::string Share(long differing, int size);

std::string Join(const std::vector<std::string>& items);

// What one variant did over all the scenes.
struct Summary {
    Variant variant;
    double cost = 0, cost_figure = 0, worst_cost = 0; // time / double/book
    std::string worst_cost_scene;                     // where worst_cost was measured
    long worst = 0;                                   // most pixels wrong on one scene
    std::string worst_scene;                          // that scene, when worst > 0
    std::vector<std::string> wrong_on, refuses;
};

Summary Summarize(const Variant& v, const std::vector<SceneResult>& results);

bool Contains(const std::vector<std::string>& items, const std::string& prefix);

std::string Times(double ratio);

std::string Plural(long n, const std::string& one, const std::string& many);

// Which of double/stable and exact costs more, as the page prints the two ratios:
// "exact", "double/stable", or "" when they print alike.
std::string Dearer(double stable, double exact);

// Scene by scene, which of double/stable and exact is the dearer.
struct CostComparison {
    std::vector<std::string> exact_dearer, stable_dearer, alike; // scene names
};

CostComparison CompareCosts(const std::vector<SceneResult>& results);

// "exact is the dearer on A and B (2 of 10 scenes), double/stable on the other 8": the
// per-scene comparison in words.
std::string DearerSentence(const CostComparison& c, std::size_t scenes);

} // namespace cgfs::accuracy
