#include "bench/performance/report.h"

#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace cgfs::performance {

namespace {

double MsOf(const std::vector<LadderRow>& rows, const std::string& name) {
    for (const LadderRow& row : rows)
        if (row.step->name == name)
            return row.ms;
    throw std::logic_error("no ladder step " + name);
}

// What more threads save, "not shown" above the hardware threads' count: two threads cannot do
// more than twice the work of one, and what else made them faster is not measured.
std::string ThreadsRatio(double x, int hardware_threads) {
    return x > hardware_threads ? "not shown" : Ratio(x);
}

// Each step's speed-up against the step it builds on (of the same thread count, but for the
// two-thread steps, which are measured against their one-thread step), and against double/book.
void LadderTable(std::ostream& md, const std::vector<LadderRow>& rows, int hardware_threads) {
    md << "| step | what it adds | threads | ms per frame | measured against | speed-up | "
          "speed-up against double/book |\n|---|---|---:|---:|---|---:|---:|\n";
    const auto speedup = [&](const LadderRow& row, const std::string& base, double base_ms,
                             int base_threads) {
        const double x = base_ms / row.ms;
        if (base == row.step->against && row.step->threads > base_threads)
            return ThreadsRatio(x, hardware_threads);
        return Ratio(x) + (row.step->threads == base_threads
                               ? ""
                               : " (" + std::to_string(row.step->threads) + " threads against " +
                                     std::to_string(base_threads) + ")");
    };
    for (const LadderRow& row : rows) {
        md << "| " << row.step->name << " | " << row.step->summary << " | " << row.step->threads
           << " | " << Ms(row.ms) << " | " << row.step->against << " | ";
        if (!row.step->against.empty())
            md << speedup(row, row.step->against, MsOf(rows, row.step->against),
                          LadderStepNamed(row.step->against).threads);
        md << " | "
           << speedup(row, rows.front().step->name, rows.front().ms, rows.front().step->threads)
           << " |\n";
    }
}

// A line under a ladder whose two-thread exact step is no faster than one thread.
void ThreadsNote(std::ostream& md, const std::vector<LadderRow>& rows, bool disturbed) {
    if (disturbed)
        return; // no verdict from a disturbed run
    const double one = MsOf(rows, "exact: widest lanes"), two = MsOf(rows, "exact: 2 threads");
    if (two >= one)
        md << "\nHere the exact image on two threads took " << Ms(two) << " ms against " << Ms(one)
           << " ms on one: see \"Speedup against threads\" below.\n";
}

std::string SeriesTable(const std::vector<Series>& series, const std::string& x_name,
                        const std::function<std::string(double)>& x_text, const std::string& unit) {
    std::ostringstream md;
    md << "| " << x_name;
    for (const Series& s : series)
        md << " | " << s.name;
    md << " |\n|---:";
    for (std::size_t k = 0; k < series.size(); ++k)
        md << "|---:";
    md << "|\n";
    for (std::size_t i = 0; i < series.front().points.size(); ++i) {
        md << "| " << x_text(series.front().points[i].first);
        for (const Series& s : series)
            md << " | "
               << (!std::isfinite(s.points[i].second) ? std::string("not shown")
                   : unit == "x"                      ? Ratio(s.points[i].second)
                                                      : Ms(s.points[i].second));
        md << " |\n";
    }
    return md.str();
}

// The two ladders, one table each.
void Ladders(const Results& r, std::ostream& md, bool disturbed) {
    md << "## The ladder, Figure 2-10 at " << r.ladder_size << " x " << r.ladder_size
       << "\n\nIn-process, the render alone. Each step's speed-up is against the step it "
          "builds on, named beside it, and against double/book on one thread; a two-thread "
          "step is measured against its one-thread step and says so, and a speed-up above the "
          "machine's hardware threads would have a cause this run does not measure, so it is "
          "not shown. *double/book: tiles and footprints* gives the listings' double "
          "arithmetic the fast exact image's tiles and footprints (`RenderBookTiles` in "
          "`bench/performance/ladder.h`), so that the price of exactness itself can be read apart "
          "from the "
          "price of the algorithm (\"The main ratios\").\n\n";
    LadderTable(md, r.ladder_figure, r.machine.logical_cpus);
    ThreadsNote(md, r.ladder_figure, disturbed);
    md << "\n## The ladder, 2,000 spheres at " << r.spheres_ladder_size << " x "
       << r.spheres_ladder_size << "\n\n"
       << "[`bench/scenes/random_2000.scene`](../bench/scenes/random_2000.scene): 2,000 random "
          "spheres of radius 0.2 to 1, centers within 30 units of the axis in x and y and "
          "40 to 90 away in z, overlaps allowed, every number with 17 significant digits. "
          "Here the listing tests 2,000 spheres per pixel, and the footprints leave a few.\n\n";
    LadderTable(md, r.ladder_spheres, r.machine.logical_cpus);
    ThreadsNote(md, r.ladder_spheres, disturbed);
}

// The ratios the README and the other pages quote.
void MainRatios(const Results& r, std::ostream& md) {
    // --precision exact on one thread is the widest-lanes step.
    const double fig_book = MsOf(r.ladder_figure, "double/book"),
                 fig_exact = MsOf(r.ladder_figure, "exact: widest lanes");
    const double whole_ratio = r.whole_exact_1 / r.whole_book_1;
    const double whole_threads = r.whole_book_1 / r.whole_book_2;
    const double book_threads = r.book_1 / r.book_2, exact_threads = r.exact_1 / r.exact_2;
    // The same tiles and footprints in double and in exact: exactness alone.
    const auto same_algorithm = [](const std::vector<LadderRow>& rows) {
        return MsOf(rows, "exact: + footprints") / MsOf(rows, "double/book: tiles and footprints");
    };
    md << "\n## The main ratios\n\n"
       << "What the exact image costs against double/book, each on one thread, with and without "
          "the same tiles and footprints, and what a second thread saves (below 1x, a ratio of "
          "times: the exact image takes that fraction of the other's time; a two-thread ratio "
          "above the hardware threads' count is not shown). This run:\n\n"
       << "| measured | ratio |\n|---|---:|\n"
       << "| exact / double/book, one thread each, Figure 2-10 at " << r.ladder_size
       << ", in-process | " << Ratio(fig_exact / fig_book) << " |\n"
       << "| exact / double/book, one thread each, whole `-o` PPM runs of the 2,000 spheres at "
       << r.whole_size << " (" << Ms(r.whole_exact_1) << " ms / " << Ms(r.whole_book_1) << " ms) | "
       << Ratio(whole_ratio) << " |\n"
       << "| exact: + footprints / double/book: tiles and footprints (the same tiles and "
          "footprints; exactness alone), Figure 2-10 at "
       << r.ladder_size << ", in-process | " << Ratio(same_algorithm(r.ladder_figure)) << " |\n"
       << "| the same, 2,000 spheres at " << r.spheres_ladder_size << ", in-process | "
       << Ratio(same_algorithm(r.ladder_spheres)) << " |\n"
       << "| double/book, two threads against one, Figure 2-10 at " << r.threads_size
       << ", in-process (" << Ms(r.book_1) << " ms / " << Ms(r.book_2) << " ms) | "
       << ThreadsRatio(book_threads, r.machine.logical_cpus) << " |\n"
       << "| exact, two threads against one, Figure 2-10 at " << r.threads_size << ", in-process ("
       << Ms(r.exact_1) << " ms / " << Ms(r.exact_2) << " ms) | "
       << ThreadsRatio(exact_threads, r.machine.logical_cpus) << " |\n"
       << "| double/book, two threads against one, whole `-o` runs of the 2,000 spheres at "
       << r.whole_size << " (" << Ms(r.whole_book_1) << " ms / " << Ms(r.whole_book_2) << " ms) | "
       << ThreadsRatio(whole_threads, r.machine.logical_cpus) << " |\n\n"
       << "Whole runs are the program from start to exit (`chapter02_basic SCENE -o FILE.ppm "
          "--size "
       << r.whole_size << "x" << r.whole_size
       << " --precision P --threads N`), parsing, rendering, writing and syncing the file. "
          "Exact on two threads takes "
       << Ms(r.whole_exact_2) << " ms there. The two-thread rows at " << r.threads_size
       << " are medians of " << r.threads_reps << " runs (double/book) and " << r.threads_exact_reps
       << " runs (exact, whose frames are short), each pair taking turns.\n\n";
}

// Exact against double/book on every extreme scene.
void ExactAgainstBook(const Results& r, std::ostream& md, bool disturbed) {
    md << "## Exact against double/book\n\n"
       << "One thread each, in-process. At " << r.threads_size << " x " << r.threads_size
       << " on Figure 2-10: double/book " << Ms(r.book_1) << " ms, exact " << Ms(r.exact_1)
       << " ms (" << Ratio(r.exact_1 / r.book_1) << "). On every extreme scene at "
       << r.extreme_size << " x " << r.extreme_size << ":\n\n"
       << "| scene | double/book ms | exact ms | exact / double/book |\n|---|---:|---:|---:|\n";
    int faster = 0;
    for (const auto& [name, book, exact] : r.extremes) {
        md << "| " << name << " | " << Ms(book) << " | " << Ms(exact) << " | "
           << Ratio(exact / book) << " |\n";
        faster += exact < book;
    }
    if (disturbed)
        md << "\nNo count of where exact is faster: this run was disturbed (above).\n\n";
    else
        md << "\nExact is faster on " << faster << " of " << r.extremes.size() << ".\n\n";
}

// The exact views against double/book's.
void ExactViews(const Results& r, std::ostream& md) {
    md << "## The exact views\n\n"
       << "The views of [views.md](views.md) on Figure 2-10 at " << r.views_size << " x "
       << r.views_size
       << ", one thread, in-process. Exact lets the image's filter decide the signs and "
          "encloses depth's root in long double, GMP for the rest; the discriminant's levels are "
          "made in GMP for every pixel a sphere covers (views.md, \"Under "
          "`--precision exact`, fast\").\n\n"
       << "| view | double/book ms | exact ms | exact / double/book |\n|---|---:|---:|---:|\n";
    for (const auto& [name, book, exact] : r.views)
        md << "| " << name << " | " << Ms(book) << " | " << Ms(exact) << " | "
           << Ratio(exact / book) << " |\n";
    md << "\n";
}

// The cost as the canvas, the spheres and the threads grow, and its plots.
void Growth(const Results& r, std::ostream& md) {
    md << "## Cost as the work grows\n\n"
       << "One thread. \"exact, no footprints\" is the fast exact image with every tile testing "
          "every sphere (`FastExactSteps{false, false}`). The listings' series have no "
          "footprints: leaving a sphere out of a double render can change a rounded pixel "
          "(the ladder's *double/book: tiles and footprints* counts how many).\n\n"
       << "![Time against canvas pixels](images/perf_pixels.svg)\n\n"
       << SeriesTable(
              r.by_pixels, "pixels (Figure 2-10)",
              [](double x) {
                  const int n = static_cast<int>(std::lround(std::sqrt(x)));
                  return std::to_string(n) + " x " + std::to_string(n);
              },
              "ms")
       << "\n![Time against spheres](images/perf_spheres.svg)\n\n"
       << "Random spheres that do not overlap, from a fixed seed, in the region of the "
          "2,000-sphere scene, at "
       << r.spheres_size << " x " << r.spheres_size << ".\n\n"
       << SeriesTable(
              r.by_spheres, "spheres", [](double x) { return Fixed(x, 0); }, "ms")
       << "\n![Speedup against threads](images/perf_threads.svg)\n\n"
       << "Figure 2-10 at " << r.threads_size << " x " << r.threads_size << "; the machine has "
       << r.machine.logical_cpus
       << " hardware threads. Each thread count renders into a canvas of its own, and the "
          "threads are kept between renders (`WorkerPool` in `parallel/render_parallel.cpp`). Each "
          "thread takes a contiguous share of the bands (of columns for Listing 2-2, of tile rows "
          "for the exact image) and, its own done, helps another from the far end of that one "
          "(`parallel/work_shares.h`), so that neighbouring bands are written by one core. A "
          "speed-up above the hardware threads' count is not shown: its cause is not measured "
          "here.\n\n"
       << SeriesTable(
              r.by_threads, "threads", [](double x) { return Fixed(x, 0); }, "x");
}

// Where a -o run's time goes.
void WritePath(const Results& r, std::ostream& md) {
    md << "\n## Where a `-o` run's time goes\n\n"
       << "Figure 2-10 in double/book on every hardware thread. *render* is the render alone; "
          "*encode* is `EncodeImage` into memory (PNG by libpng at compression level 3); "
          "*write* is write(2) of those bytes; *fsync* is the sync that makes a finished image "
          "survive a crash; *whole run* is `chapter02_basic -o FILE --size NxN` from start to "
          "exit, which streams rows to the file as they are encoded.\n\n"
       << "| size | format | render ms | encode ms | write ms | fsync ms | whole run ms | "
          "render / whole |\n|---:|---|---:|---:|---:|---:|---:|---:|\n";
    for (const Results::Split& s : r.splits)
        md << "| " << s.size << " x " << s.size << " | " << s.format << " | " << Ms(s.render)
           << " | " << Ms(s.encode) << " | " << Ms(s.write) << " | " << Ms(s.fsync) << " | "
           << Ms(s.whole) << " | " << Fixed(s.render / s.whole, 2) << " |\n";
}

// Each step's image against its reference.
void ImageClaims(const Results& r, std::ostream& md) {
    md << "\n## The images are the same\n\n"
       << "Each step's image against its reference: Listing 2-2 in double/book on one thread "
          "for the double steps, `RenderExact` for the exact ones. *double/book: tiles and "
          "footprints* may differ where rounding gives a sphere a root that its exact footprint "
          "rules out, or takes one away. `tests/docs/test_performance_doc.cpp` renders every "
          "row again and fails when a count changes.\n\n"
       << "| step | scene | size | pixels that differ from the reference |\n|---|---|---|---:|\n";
    for (const ImageClaim& c : r.claims)
        md << "| " << c.step << " | " << c.scene << " | " << c.Cw << " x " << c.Ch << " | "
           << c.differing << " |\n";
}

} // namespace

std::string Markdown(const Results& r, const Options& options) {
    std::ostringstream md;
    md << "# How fast Chapter 2 can go\n\n"
       << "<!-- Generated by bench/performance/ (performance); do not edit. Regenerate with:\n     "
       << kCommand << " -->\n\n"
       << "The listings render Figure 2-10 in double (double/book) the way the book prints "
          "them. This page measures how much faster the same images come: first on every "
          "core, then the exact image of [exact.md](exact.md), made fast step by step as "
          "[fast_exact.md](fast_exact.md) explains and proves. Every exact step renders "
          "RenderExact's image pixel for pixel, and two threads render Listing 2-2's; the one "
          "double step that leaves spheres out, as the fast exact image does, counts the pixels "
          "where its image is not the listing's (\"The images are the same\", below, "
          "checked by `tests/docs/test_performance_doc.cpp`).\n\n"
       << "Measured in one run of `bench/performance` (" << options.reps
       << " timed runs of each, after one warm-up, the contenders taking turns; medians) on "
       << r.machine.cpu << " (" << r.machine.logical_cpus << " hardware threads), built by "
       << r.machine.compiler << " with `" << r.machine.flags
       << "`. The filter's widest vectors here: " << r.lanes
       << " lanes. The machine is shared, so single numbers can be off by a tenth or more; "
          "ratios from one run are steadier. ";
    const bool disturbed = r.spread - 1 > options.max_spread;
    const std::string spread = Fixed(100 * (r.spread - 1), 0) + "%";
    if (disturbed)
        md << "\n\n**This run was disturbed**: the runs of one measurement spread by " << spread
           << " (their upper quartile over their lower), more than the "
           << Fixed(100 * options.max_spread, 0)
           << "% this page allows, so the machine was busy with other work. Its numbers are "
              "printed, but its verdicts are not; regenerate it on a quiet machine.\n\n";
    else
        md << "The runs of each measurement spread by at most " << spread
           << " (upper quartile over lower).\n\n";

    Ladders(r, md, disturbed);
    MainRatios(r, md);
    ExactAgainstBook(r, md, disturbed);
    ExactViews(r, md);
    Growth(r, md);
    WritePath(r, md);
    ImageClaims(r, md);
    md << "\n## Regenerating this page\n\n```sh\n" << kCommand << "\n```\n";
    return md.str();
}

} // namespace cgfs::performance
