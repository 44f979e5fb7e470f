// The measurements of docs/performance.md: the ladder from Listing 2-2 in double to
// the fastest exact image, the cost as canvas, spheres and threads grow, whole -o runs of
// the program, and where such a run's time goes besides the render.

#include "bench/performance/measure.h"

#include "bench/performance/timing.h"
#include "chapter02_basic/exact/fast/lanes.h"
#include "chapter02_basic/variants/views.h"
#include "common/image_file.h"
#include "common/system/file_replace.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <thread>

namespace fs = std::filesystem;

namespace cgfs::performance {

namespace {

void MeasureLadder(const Written& s, int size, int reps, std::vector<LadderRow>& rows,
                   std::vector<ImageClaim>& claims, int claim_size) {
    std::vector<Canvas> canvases(Ladder().size(), Canvas(size, size));
    std::vector<std::function<void()>> contenders;
    for (std::size_t i = 0; i < Ladder().size(); ++i)
        contenders.push_back([&, i] { Ladder()[i].render(s, canvases[i]); });
    const std::vector<double> ms = Medians(contenders, reps);
    for (std::size_t i = 0; i < Ladder().size(); ++i)
        rows.push_back({&Ladder()[i], ms[i]});
    // The images, at the size the page states and the test re-renders.
    for (const LadderStep& step : Ladder()) {
        if (step.name == "double/book" || step.name == "exact: reference")
            continue; // the references themselves
        Canvas reference(claim_size, claim_size), image(claim_size, claim_size);
        RenderReference(step, s, reference);
        step.render(s, image);
        claims.push_back(
            {step.name, s.name, claim_size, claim_size, DifferingPixels(reference, image)});
    }
}

// What every measurement of the page needs: the results it fills, the run's options, the
// scenes, and the progress line.
struct Run {
    Results& r;
    int reps;
    bool quick;
    std::string program; // the chapter's program, for whole runs
    std::filesystem::path root;
    Written figure, spheres;
    std::function<void(double)> step; // the share of the whole run a measurement took

    void Ladders();   // the two ladders, and the images each step renders
    void Threads();   // two threads against one, in-process, on Figure 2-10
    void Extremes();  // every extreme scene, double/book against exact, one thread
    void Views();     // the discriminant, regions and depth views, double/book against exact
    void WholeRuns(); // whole -o runs of the program on the 2,000 spheres
    void Growth();    // the cost as the canvas, the spheres and the threads grow
    void Splits();    // where a -o run's time goes besides the render
};

void Run::Ladders() {
    MeasureLadder(figure, r.ladder_size, reps, r.ladder_figure, r.claims, r.ladder_size);
    step(0.05);
    MeasureLadder(spheres, r.spheres_ladder_size, reps, r.ladder_spheres, r.claims,
                  r.claim_size_spheres);
    step(0.25);
}

void Run::Threads() {
    {
        Canvas a(r.threads_size, r.threads_size), b(r.threads_size, r.threads_size);
        Canvas c(r.threads_size, r.threads_size), d(r.threads_size, r.threads_size);
        // Each pair taking turns; the exact frames are short, so more of them.
        const std::vector<double> book =
            Medians({Renders(kBook, figure, a, 1), Renders(kBook, figure, b, 2)}, r.threads_reps);
        const std::vector<double> exact =
            Medians({RendersFast(figure, c, 1), RendersFast(figure, d, 2)}, r.threads_exact_reps);
        r.book_1 = book[0], r.book_2 = book[1], r.exact_1 = exact[0], r.exact_2 = exact[1];
    }
    step(0.05);
}

void Run::Extremes() {
    std::vector<fs::path> extreme;
    for (const auto& entry : fs::directory_iterator(root / "chapter02_basic/scenes/extreme"))
        if (entry.path().extension() == ".scene")
            extreme.push_back(entry.path());
    std::sort(extreme.begin(), extreme.end());
    for (const fs::path& file : extreme) {
        const Written s = Loaded(file);
        Canvas a(r.extreme_size, r.extreme_size), b(r.extreme_size, r.extreme_size);
        const std::vector<double> ms =
            Medians({Renders(kBook, s, a, 1), RendersFast(s, b, 1)}, reps);
        r.extremes.emplace_back(s.name, ms[0], ms[1]);
    }
    step(0.05);
}

void Run::Views() {
    for (View view : {View::discriminant, View::regions, View::depth}) {
        Canvas a(r.views_size, r.views_size), b(r.views_size, r.views_size);
        const auto paints = [&, view](const Variant& variant, Canvas& canvas) {
            return [&, view] { RenderView(view, variant, figure, canvas, nullptr, {}); };
        };
        const std::vector<double> ms = Medians(
            {paints(kBook, a), paints(Variant{Precision::exact, Quadratic::book}, b)}, reps);
        r.views.emplace_back(Name(view), ms[0], ms[1]);
    }
    step(0.05);
}

void Run::WholeRuns() {
    {
        const fs::path out =
            fs::temp_directory_path() /
            ("cgfs-performance-" + std::to_string(std::random_device()()) + ".ppm");
        // --quick checks the tool, not the numbers: the small scene keeps it quick.
        const std::string scene = (root / (quick ? "chapter02_basic/scenes/figure_2_10.scene"
                                                 : "bench/scenes/random_2000.scene"))
                                      .string();
        const std::string size = std::to_string(r.whole_size) + "x" + std::to_string(r.whole_size);
        const auto run = [&](const std::string& precision, int threads) {
            return [&, precision, threads] {
                WholeRun(program, {scene, "-o", out.string(), "--size", size, "--precision",
                                   precision, "--threads", std::to_string(threads)});
            };
        };
        const std::vector<double> ms =
            Medians({run("double", 1), run("double", 2), run("exact", 1), run("exact", 2)}, reps);
        r.whole_book_1 = ms[0], r.whole_book_2 = ms[1], r.whole_exact_1 = ms[2],
        r.whole_exact_2 = ms[3];
        std::error_code ignored;
        fs::remove(out, ignored);
    }
    step(0.2);
}

void Run::Growth() {
    // The cost as the canvas grows, on Figure 2-10, one thread.
    const FastExactSteps no_footprints{false, false, 0};
    std::vector<Series> pixels = {
        {"double/book", {}}, {"double/stable", {}}, {"exact", {}}, {"exact, no footprints", {}}};
    std::vector<int> sizes = {100, 200, 400, 800, 1600, 4096};
    if (quick)
        sizes = {16, 32};
    for (int n : sizes) {
        Canvas a(n, n), b(n, n), c(n, n), d(n, n);
        const std::vector<double> ms =
            Medians({Renders(kBook, figure, a, 1), Renders(kStable, figure, b, 1),
                     RendersFast(figure, c, 1), RendersFast(figure, d, 1, no_footprints)},
                    reps);
        for (std::size_t k = 0; k < ms.size(); ++k)
            pixels[k].points.emplace_back(double(n) * n, ms[k]);
        step(0.1 / sizes.size());
    }
    r.by_pixels = pixels;

    // The cost as spheres are added, at spheres_size^2, one thread.
    std::vector<Series> by_spheres = pixels;
    for (Series& s : by_spheres)
        s.points.clear();
    std::vector<int> counts = {1, 3, 10, 30, 100, 300, 1000, 3000, 10000};
    if (quick)
        counts = {1, 10};
    for (int n : counts) {
        const Written s = NonOverlapping(n);
        const int size = r.spheres_size;
        Canvas a(size, size), b(size, size), c(size, size), d(size, size);
        const std::vector<double> ms =
            Medians({Renders(kBook, s, a, 1), Renders(kStable, s, b, 1), RendersFast(s, c, 1),
                     RendersFast(s, d, 1, no_footprints)},
                    n >= 3000 ? std::min(reps, 3) : reps);
        for (std::size_t k = 0; k < ms.size(); ++k)
            by_spheres[k].points.emplace_back(n, ms[k]);
        step(0.15 / counts.size());
    }
    r.by_spheres = by_spheres;

    // Speedup against threads at threads_size^2.
    std::vector<Series> threads = {
        {"double/book", {}}, {"exact", {}}, {"exact, no footprints", {}}};
    {
        const int n = r.threads_size;
        std::vector<Canvas> canvases(12, Canvas(n, n));
        std::vector<std::function<void()>> contenders;
        for (int t = 1; t <= 4; ++t) {
            contenders.push_back(Renders(kBook, figure, canvases[3 * (t - 1)], t));
            contenders.push_back(RendersFast(figure, canvases[3 * (t - 1) + 1], t));
            contenders.push_back(RendersFast(figure, canvases[3 * (t - 1) + 2], t, no_footprints));
        }
        const std::vector<double> ms = Medians(contenders, reps);
        // A speed-up above the hardware threads' count has a cause this run does not
        // measure: not shown.
        for (int t = 1; t <= 4; ++t)
            for (std::size_t k = 0; k < 3; ++k) {
                const double speedup = ms[k] / ms[3 * (t - 1) + k];
                threads[k].points.emplace_back(t, speedup > r.machine.logical_cpus
                                                      ? std::numeric_limits<double>::quiet_NaN()
                                                      : speedup);
            }
    }
    r.by_threads = threads;
    step(0.05);
}

void Run::Splits() {
    // Where a -o run's time goes, on Figure 2-10 in double/book on every hardware thread.
    for (int n : quick ? std::vector<int>{48} : std::vector<int>{2400, 8192}) {
        for (ImageFormat format : {ImageFormat::ppm, ImageFormat::png}) {
            const std::string ext = format == ImageFormat::png ? "png" : "ppm";
            const fs::path out =
                fs::temp_directory_path() /
                ("cgfs-split-" + std::to_string(std::random_device()()) + "." + ext);
            Canvas canvas(n, n);
            std::string bytes;
            const int hw = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
            const std::vector<double> ms = Medians(
                {Renders(kBook, figure, canvas, hw), [&] { bytes = EncodeImage(format, canvas); },
                 [&] { std::ofstream(out, std::ios::binary) << bytes; },
                 [&] { SyncFile(out.string()); },
                 [&] {
                     WholeRun(program, {"-o", out.string(), "--size",
                                        std::to_string(n) + "x" + std::to_string(n)});
                 }},
                std::min(reps, 3));
            r.splits.push_back({n, ext, ms[0], ms[1], ms[2], ms[3], ms[4]});
            std::error_code ignored;
            fs::remove(out, ignored);
        }
        step(0.05);
    }
}

} // namespace

void Measure(Results& r, const Options& options, ProgressLine& progress) {
    const int reps = options.reps;
    const bool quick = options.quick;
    const fs::path root = CGFS_SOURCE_DIR;
    const Written figure = Loaded(root / "chapter02_basic/scenes/figure_2_10.scene");
    const Written spheres = Loaded(root / "bench/scenes/random_2000.scene");
    r.machine = ThisMachine();
    r.threads_reps = 2 * reps + 1, r.threads_exact_reps = 8 * reps + 1;
    r.lanes = LaneWidth();
    if (quick)
        r.ladder_size = r.spheres_ladder_size = r.claim_size_spheres = r.threads_size =
            r.extreme_size = r.whole_size = r.spheres_size = r.views_size = 48;
    double done = 0;
    const auto step = [&](double share) {
        done += share;
        progress.Update(std::min(1.0, done));
    };
    Run run{r, reps, quick, options.program, root, figure, spheres, step};
    run.Ladders();
    run.Threads();
    run.Extremes();
    run.Views();
    run.WholeRuns();
    run.Growth();
    run.Splits();
    r.spread = WorstSpread();
}

} // namespace cgfs::performance
