#include "bench/accuracy/summary.h"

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

std::string Format(const char* format, double v) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, format, v);
    return buffer;
}

std::string Share(long differing, int size) {
    if (differing == 0)
        return "0%";
    const double percent = 100.0 * double(differing) / (double(size) * size);
    return Format(percent >= 1 ? "%.1f%%" : "%.2g%%", percent);
}

namespace {

double GeometricMean(const std::vector<double>& v) {
    double log_sum = 0;
    for (double x : v)
        log_sum += std::log(x);
    return v.empty() ? 0 : std::exp(log_sum / double(v.size()));
}

} // namespace

std::string Join(const std::vector<std::string>& items) {
    if (items.empty())
        return "none";
    std::string s;
    for (std::size_t i = 0; i < items.size(); i++)
        s += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + items[i];
    return s;
}

namespace {

// ", all input rounding", ", 3 of them input rounding", or nothing.
std::string InputRoundingNote(const Measurement& m) {
    if (m.input_rounding == 0)
        return "";
    return m.input_rounding == m.differing
               ? ", all input rounding"
               : ", " + std::to_string(m.input_rounding) + " of them input rounding";
}

} // namespace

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

std::string Dearer(double stable, double exact) {
    if (Times(stable) == Times(exact))
        return "";
    return exact > stable ? "exact" : "double/stable";
}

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

} // namespace cgfs::accuracy
