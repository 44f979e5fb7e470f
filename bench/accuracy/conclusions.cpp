#include "bench/accuracy/conclusions.h"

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

void PriceOfBetterImages(std::ostream& md, const std::vector<SceneResult>& results) {
    const Summary stable = Summarize(kStableDouble, results);
    const Summary exact = Summarize(kExact, results);
    md << "## What a better image costs\n\n"
          "double/book, the book's own arithmetic, is the baseline. double/stable removes the "
          "two cancellations of Listing 2-5, and exact makes every decision as real numbers "
          "would; which pixels either gets wrong is in the next table. What either costs "
          "is its time per frame divided by double/book's on the same scene (the tables' "
          "medians):\n\n"
          "| scene | double/stable | exact | the dearer |\n|---|---:|---:|---|\n";
    for (const SceneResult& r : results) {
        const double base = r.Of(kBookDouble).median_ms;
        const double s = r.Of(kStableDouble).median_ms / base, e = r.Of(kExact).median_ms / base;
        const std::string dearer = Dearer(s, e);
        md << "| " << r.scene.name << " | " << Times(s) << " | " << Times(e) << " | "
           << (dearer.empty() ? "alike" : dearer) << " |\n";
    }
    const std::string mean = Dearer(stable.cost, exact.cost);
    const std::string worst = Dearer(stable.worst_cost, exact.worst_cost);
    md << "| geometric mean | " << Times(stable.cost) << " | " << Times(exact.cost) << " | "
       << (mean.empty() ? "alike" : mean) << " |\n"
       << "| worst | " << Times(stable.worst_cost) << " (" << stable.worst_cost_scene << ") | "
       << Times(exact.worst_cost) << " (" << exact.worst_cost_scene << ") | "
       << (worst.empty() ? "alike" : worst) << " |\n\n";
    const CostComparison c = CompareCosts(results);
    std::string sentence = DearerSentence(c, results.size());
    sentence[0] = 'E';
    md << sentence << ". The geometric mean over the " << results.size() << " scenes is "
       << Times(stable.cost) << " for double/stable and " << Times(exact.cost)
       << " for exact; the worst scene costs " << Times(stable.worst_cost) << " ("
       << stable.worst_cost_scene << ") and " << Times(exact.worst_cost) << " ("
       << exact.worst_cost_scene << ")";
    if (!c.exact_dearer.empty() && !c.stable_dearer.empty())
        md << ": neither is the cheaper on every scene, and a mean hides which one costs less "
              "on a given scene";
    md << ". The timings are medians on a machine shared with other "
          "work, so a difference of a few hundredths between two ratios may reverse from one "
          "run to the next; the tests check this page's pixel counts, not its timings.\n\n";
}

namespace {

using Summaries = std::map<std::string, Summary>; // by variant name

// Time per frame against double/book, each variant.
void CostTable(std::ostream& md, const Summaries& by) {
    md << "**What each variant costs.** Time per frame relative to double/book: the geometric "
          "mean over the scenes the variant renders, on Figure 2-10 alone, and the worst "
          "scene.\n\n| variant | mean | Figure 2-10 | worst |\n|---|---:|---:|---:|\n";
    for (const Variant& v : AllVariants()) {
        const Summary& s = by.at(Name(v));
        md << "| " << Name(v) << " | " << Times(s.cost) << " | " << Times(s.cost_figure) << " | "
           << Times(s.worst_cost) << " |\n";
    }
}

// The scenes each variant gets wrong, and those it refuses.
void WhereEachBreaks(std::ostream& md, const Summaries& by) {
    md << "\n**Where each breaks.** The scenes on which the variant's image differs from the "
          "exact one (pixels wrong at the scene's size) and the scenes it refuses:\n\n";
    for (const Variant& v : AllVariants()) {
        const Summary& s = by.at(Name(v));
        if (v == kExact)
            continue;
        md << "- " << Name(v) << ": wrong on " << Join(s.wrong_on);
        if (!s.refuses.empty())
            md << "; refuses " << Join(s.refuses);
        md << ".\n";
    }
}

// Which to use when: the book's own arithmetic.
void UseBook(std::ostream& md, const Summaries& by) {
    const Summary& book = by.at("double/book");
    md << "- **double/book**, Listing 2-5 as printed, is the book's own arithmetic and its "
          "image: on Figure 2-10 it "
       << (book.wrong_on.empty() || !Contains(book.wrong_on, "figure_2_10")
               ? "equals the exact image"
               : "differs from the exact image")
       << ". Keep it for scenes like the book's. It breaks "
          "where the subtraction $b^2 - 4ac$ or $-b + \\sqrt{\\mathrm{disc}}$ cancels (each "
          "scene's header says why)";
    if (book.worst > 0)
        md << ": worst " << Plural(book.worst, "pixel", "pixels") << ", on " << book.worst_scene;
    md << ".\n";
}

// Which to use when: the stable quadratic, and what its wrong pixels are.
void UseStable(std::ostream& md, const std::vector<SceneResult>& results, const Summaries& by) {
    const Summary& book = by.at("double/book");
    const Summary& stable = by.at("double/stable");
    md << "- **double/stable** costs " << Times(stable.cost) << " of double/book (geometric mean; "
       << Times(stable.cost_figure) << " on Figure 2-10, " << Times(stable.worst_cost)
       << " at worst, on " << stable.worst_cost_scene << ") and is wrong on at most "
       << Plural(stable.worst, "pixel", "pixels") << " of any scene here, against double/book's "
       << book.worst << ". ";
    // The wrong pixels that SceneSection lists: those of scenes with at most kWrongListed.
    long exact_ties = 0, near_ties = 0, listed = 0, total = 0, input = 0;
    for (const SceneResult& r : results) {
        const Measurement& m = r.Of(kStableDouble);
        total += m.differing;
        input += m.input_rounding;
        if (std::size_t(m.differing) > kWrongListed)
            continue;
        for (const auto& [x, y] : m.wrong) {
            const NearestTie tie = Nearest(r.scene, x, y);
            listed++;
            exact_ties += tie.gap == 0;
            near_ties += tie.gap > 0 && tie.gap < kNearTie;
        }
    }
    const long neither = listed - exact_ties - near_ties;
    if (total == 0) {
        md << "It gets every pixel of every scene right.\n";
    } else {
        if (listed == total)
            md << "Its wrong pixels are all listed under their scenes: ";
        else
            md << "Of its " << total << " wrong pixels, " << listed
               << " are listed under their scenes (those of scenes with at most " << kWrongListed
               << "): ";
        md << Plural(exact_ties, "exact tie", "exact ties")
           << " of TraceRay's rules (a sphere met at exactly $t = t_{min}$, or touched)"
           << (neither > 0 ? ", " : " and ") << Plural(near_ties, "near-tie", "near-ties")
           << " (closer than double's resolution, $2^{-52}$ relative)";
        if (neither > 0)
            md << " and " << neither << " neither";
        md << ". A tie is a decision that any rounding makes by chance";
        if (input > 0)
            md << "; "
               << (input == total ? "all"
                                  : std::to_string(input) + " of the " + std::to_string(total))
               << " are input rounding, where the exact image of its doubles is wrong too";
        md << ".\n";
    }
}

// Which to use when: the exact image, and what GMP settled.
void UseExact(std::ostream& md, const std::vector<SceneResult>& results, const Summaries& by) {
    const Summary& exact = by.at("exact");
    std::uint64_t settled = 0, pixels = 0, most_settled = 0;
    std::string most_settled_scene;
    for (const SceneResult& r : results) {
        settled += r.exact_stats.pixels_settled_exactly;
        pixels += r.exact_stats.pixels;
        if (r.exact_stats.pixels_settled_exactly > most_settled) {
            most_settled = r.exact_stats.pixels_settled_exactly;
            most_settled_scene = r.scene.name;
        }
    }

    const CostComparison c = CompareCosts(results);
    long stable_wrong_where_exact_dearer = 0;
    for (const SceneResult& r : results)
        if (std::find(c.exact_dearer.begin(), c.exact_dearer.end(), r.scene.name) !=
            c.exact_dearer.end())
            stable_wrong_where_exact_dearer += r.Of(kStableDouble).differing;
    md << "- **exact** is right on every pixel by construction and costs " << Times(exact.cost)
       << " of double/book (geometric mean; " << Times(exact.cost_figure) << " on Figure 2-10, "
       << Times(exact.worst_cost) << " at worst, on " << exact.worst_cost_scene
       << "): its floating-point stages decided all but " << settled << " of the " << pixels
       << " pixels of this study, and GMP settled those. ";
    if (most_settled > 0 && most_settled_scene == exact.worst_cost_scene)
        md << "Its dearest scene is also the one where GMP settled the most pixels ("
           << most_settled << "). ";
    md << "Against double/stable: " << DearerSentence(c, results.size())
       << " (see [What a better image costs]"
       << "(#what-a-better-image-costs)). Use exact when every pixel must be right, or to "
          "check another variant";
    if (!c.exact_dearer.empty()) {
        const bool everywhere = c.exact_dearer.size() == results.size();
        md << (everywhere ? "; double/stable costs less on every scene and "
                          : "; where exact is the dearer, double/stable costs less and ");
        if (stable_wrong_where_exact_dearer == 0)
            md << "gets every pixel right " << (everywhere ? "as well" : "there too");
        else
            md << "is wrong on " << Plural(stable_wrong_where_exact_dearer, "pixel", "pixels")
               << (everywhere ? " in all" : " there");
    }
    md << ".\n";
}

// Which to use when: float.
void UseFloat(std::ostream& md, const std::vector<SceneResult>& results, const Summaries& by) {
    const Summary& fbook = by.at("float/book");
    const Summary& fstable = by.at("float/stable");
    md << "- **float** costs " << Times(fbook.cost) << " (book) and " << Times(fstable.cost)
       << " (stable) of double/book: "
       << (fbook.cost < 0.9 ? "somewhat faster, " : "no real saving in this scalar code, ")
       << "for a 24-bit significand. float/book is wrong on " << fbook.wrong_on.size() << " and "
       << "float/stable on " << fstable.wrong_on.size() << " of the "
       << results.size() - fbook.refuses.size() << " scenes float renders; it refuses "
       << Join(fbook.refuses) << ", whose magnitudes fall outside its range.";
    if (Contains(fstable.wrong_on, "giant_ground"))
        md << " The stable quadratic cannot save float on giant_ground: there "
              "$c = \\langle \\vec{CO}, \\vec{CO} \\rangle - r^2$ cancels before any root is "
              "taken.";
    md << "\n";
}

// Which to use when: long double.
void UseLongDouble(std::ostream& md, const Summaries& by) {
    if (by.count("long-double/book") == 0) {
        md << "- **long double** is " << LongDoubleKind()
           << " on this machine: the same type as double, so it has no rows of its own.\n";
        return;
    }
    const Summary& book = by.at("double/book");
    const Summary& lbook = by.at("long-double/book");
    const Summary& lstable = by.at("long-double/stable");
    constexpr int more =
        std::numeric_limits<long double>::digits - std::numeric_limits<double>::digits;
    md << "- **long double** (" << LongDoubleKind() << ") costs " << Times(lbook.cost)
       << " (book) and " << Times(lstable.cost) << " (stable): " << more << " more bits than double"
       << (std::numeric_limits<long double>::digits == 64 ? ", paid for in x87 code" : "")
       << ". long-double/book is wrong "
          "on "
       << lbook.wrong_on.size() << (lbook.wrong_on.size() == 1 ? " scene, " : " scenes, ")
       << Join(lbook.wrong_on) << "; double/book on " << book.wrong_on.size();
    if (!lbook.wrong_on.empty() && lbook.wrong_on.size() < book.wrong_on.size())
        md << ": the extra bits postpone the book formula's breakdown, they do not remove it";
    md << ". long-double/stable is wrong on " << Join(lstable.wrong_on) << ".\n";
}

} // namespace

void Conclusions(std::ostream& md, const std::vector<SceneResult>& results) {
    Summaries by;
    for (const Variant& v : AllVariants())
        by.emplace(Name(v), Summarize(v, results));
    md << "## Conclusions\n\nDrawn from the tables above (generated with them). The timings "
          "are medians on a shared machine: read the ratios, not the milliseconds.\n\n";

    CostTable(md, by);
    WhereEachBreaks(md, by);
    md << "\n**Which to use when.**\n\n";
    UseBook(md, by);
    UseStable(md, results, by);
    UseExact(md, results, by);
    UseFloat(md, results, by);
    UseLongDouble(md, by);
}

} // namespace cgfs::accuracy
