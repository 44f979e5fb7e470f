#include "bench/accuracy/study.h"

#include "chapter02_basic/exact/exact_numbers.h"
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

} // namespace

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

namespace {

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

} // namespace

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

} // namespace cgfs::accuracy
