// --threads: the parallel path runs Listing 2-2 itself over bands of columns, and its
// image is Render's, bit for bit, for every thread count; progress and cancel.

#include "chapter02_basic/parallel/render_parallel.h"
#include "chapter02_basic/parallel/work_shares.h"
#include "chapter02_basic/program/app.h"
#include "chapter02_basic/program/progress.h"
#include "chapter02_basic/program/scene_file.h"
#include "chapter02_basic/render.h"
#include "chapter02_basic/variants/variant.h"
#include "chapter02_basic/variants/views.h"

#include "tests/file_text.h"
#include "tests/fresh_folder.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <cfenv>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

using namespace cgfs;

namespace {

Scene Shipped(const std::string& name) {
    return LoadSceneFile(CGFS_SOURCE_DIR "/chapter02_basic/scenes/" + name + ".scene");
}

} // namespace

TEST_CASE("parallel render: Render's image for every thread count") {
    const Scene scenes[] = {Figure2_10Scene(), Shipped("crossing"),
                            Shipped("extreme/telephoto_1e8")};
    for (const Scene& scene : scenes)
        for (const Variant& variant : AllVariants())
            for (auto item : {std::pair{1, 1}, {2, 1}, {3, 2}, {17, 13}, {64, 33}}) {
                const auto& Cw = std::get<0>(item);
                const auto& Ch = std::get<1>(item);
                CAPTURE(Name(variant));
                CAPTURE(Cw);
                CAPTURE(Ch);
                Canvas one(Cw, Ch);
                RenderVariant(variant, scene, one); // one thread: Listing 2-2 itself
                for (int threads : {1, 2, 3, 7}) {
                    RenderControl control;
                    control.threads = threads;
                    control.progress = [](double) {}; // the parallel path even for 1
                    Canvas many(Cw, Ch);
                    RenderVariant(variant, scene, many, control);
                    CHECK(many.Pixels() == one.Pixels());
                }
            }
    // Listing 2-2 itself, against the parallel template directly.
    Canvas listing(99, 71), parallel(99, 71);
    Render(Figure2_10Scene(), listing);
    RenderParallel(Figure2_10Scene(), parallel, RenderControl{3, nullptr, nullptr});
    CHECK(parallel.Pixels() == listing.Pixels());
}

namespace {

// A formula in Listing 2-5's place that counts the rays through each pixel.
std::vector<std::atomic<int>> rays_through(17 * 13);
struct CountRays {
    static std::pair<double, double> IntersectRaySphere(Vec3<double>, Vec3<double> D,
                                                        const Sphere&) {
        // V_w = C_w and V_h = C_h make D = (C_x, C_y, d) exactly.
        ++rays_through[static_cast<std::size_t>(ScreenY(13, int(D.y)) * 17 +
                                                ScreenX(17, int(D.x)))];
        const double inf = std::numeric_limits<double>::infinity();
        return {inf, inf};
    }
};

} // namespace

TEST_CASE("parallel render: Render itself paints each band, one ray per pixel") {
    Scene one;
    one.Vw = 17;
    one.Vh = 13;
    one.spheres = {{{0, 0, 5}, 1, {255, 0, 0}}};
    for (int threads : {1, 2, 3, 7}) {
        for (auto& n : rays_through)
            n = 0;
        Canvas canvas(17, 13);
        RenderParallel<double, CountRays>(one, canvas,
                                          RenderControl{threads, [](double) {}, nullptr});
        for (const auto& n : rays_through)
            CHECK(n.load() == 1);
    }
    // Columns: Render paints the band it is given and nothing else.
    Scene red = one;
    red.background_color = {255, 0, 0};
    Canvas canvas(17, 13);
    Render(red, canvas, Columns{-3, 2});
    for (int Sy = 0; Sy < 13; ++Sy)
        for (int Sx = 0; Sx < 17; ++Sx)
            CHECK(canvas.At(Sx, Sy) ==
                  (Sx >= 8 - 3 && Sx < 8 + 2 ? red.background_color : Color{}));
}

TEST_CASE("parallel render: every column once, progress to 1, cancel stops it") {
    for (int threads : {1, 2, 7}) {
        std::vector<std::atomic<int>> visits(41);
        std::vector<double> reported;
        RenderControl control{threads, [&](double f) { reported.push_back(f); }, nullptr};
        ForEachColumn(41, control, [&](int worker, int x) {
            CHECK(worker >= 0);
            CHECK(worker < threads);
            ++visits[static_cast<std::size_t>(x + 20)];
        });
        for (const auto& v : visits)
            CHECK(v.load() == 1);
        REQUIRE_FALSE(reported.empty());
        CHECK(reported.back() == 1.0);
        CHECK(std::is_sorted(reported.begin(), reported.end()));
    }
    std::atomic<bool> cancel{false};
    std::atomic<int> columns{0};
    RenderControl control{2, nullptr, &cancel};
    CHECK_THROWS_AS(ForEachColumn(1000, control,
                                  [&](int, int) {
                                      if (++columns == 10)
                                          cancel = true;
                                  }),
                    RenderCancelled);
    CHECK(columns.load() < 1000);
    // On one thread, cancel acts at the next column, not at the end of a 32-column band.
    cancel = false;
    columns = 0;
    CHECK_THROWS_AS(ForEachColumn(1000, RenderControl{1, nullptr, &cancel},
                                  [&](int, int) {
                                      if (++columns == 3)
                                          cancel = true;
                                  }),
                    RenderCancelled);
    CHECK(columns.load() == 3);
    // An exception in a worker reaches the caller.
    CHECK_THROWS_AS(ForEachColumn(10, RenderControl{3, nullptr, nullptr},
                                  [](int, int x) {
                                      if (x == 2)
                                          throw std::bad_alloc();
                                  }),
                    std::bad_alloc);
}

TEST_CASE("parallel render: Listing 2-2's bands narrow as the scene grows heavy") {
    Scene scene = Figure2_10Scene();
    CHECK(BandWidth(scene, 600) == 32);
    scene.spheres.resize(2000, scene.spheres.front());
    CHECK(BandWidth(scene, 600) == 1); // 2e6 / (600 x 2000) < 2
    CHECK(BandWidth(scene, 100) == 10);
    // The bands cover the canvas once whatever their width: 600 columns in bands of 7.
    std::vector<int> seen(600);
    ForEachColumnBand(
        600, RenderControl{2, nullptr, nullptr},
        [&](int, Columns band) {
            CHECK(band.end - band.first <= 7);
            for (int x = band.first; x < band.end; ++x)
                ++seen[static_cast<std::size_t>(x + 300)];
        },
        7);
    CHECK(std::count(seen.begin(), seen.end(), 1) == 600);
}

TEST_CASE("parallel render: each worker keeps to its own run, then helps from the back") {
    // 10 indices, 3 workers: shares [0, 3), [3, 6), [6, 10).
    WorkShares shares(10, 3);
    CHECK(shares.Next(1) == 3);
    std::vector<int> first;
    for (int i = shares.Next(0); i >= 0; i = shares.Next(0))
        first.push_back(i);
    // Its own in order; then the back of the fullest share (the first of equals).
    CHECK(first == std::vector<int>{0, 1, 2, 9, 8, 5, 7, 4, 6});
    CHECK(shares.Next(1) == -1);
    CHECK(shares.Next(2) == -1);
    // More workers than indices (only workers 3 and 6 own one), and no index at all.
    WorkShares few(2, 7);
    CHECK(few.Next(0) == 0);
    CHECK(few.Next(6) == 1);
    CHECK(few.Next(3) == -1);
    CHECK(WorkShares(0, 2).Next(1) == -1);
    // On threads: every index exactly once, whatever the count and the workers.
    std::mt19937 random(11);
    for (int run = 0; run < 200; ++run) {
        const int count = static_cast<int>(random() % 70),
                  threads = 1 + static_cast<int>(random() % 6);
        std::vector<std::atomic<int>> visits(static_cast<std::size_t>(count));
        ForEachIndex(count, RenderControl{threads, nullptr, nullptr},
                     [&](int, int i) { ++visits[static_cast<std::size_t>(i)]; });
        CHECK(std::all_of(visits.begin(), visits.end(), [](const auto& v) { return v == 1; }));
    }
    // No index at all, or fewer than none: no task, and progress is done.
    for (int count : {0, -3}) {
        std::atomic<int> tasks{0};
        double reported = -1;
        ForEachIndex(count, RenderControl{2, [&](double f) { reported = f; }, nullptr},
                     [&](int, int) { ++tasks; });
        CHECK(tasks.load() == 0);
        CHECK(reported == 1.0);
    }
}

TEST_CASE("parallel render: the kept threads survive a throwing progress and two callers") {
    // A progress report that throws reaches the caller, and the next job runs whole.
    CHECK_THROWS_AS(
        ForEachIndex(100, RenderControl{2, [](double) { throw std::runtime_error("x"); }, nullptr},
                     [](int, int) {}),
        std::runtime_error);
    std::atomic<int> tasks{0};
    ForEachIndex(100, RenderControl{2, nullptr, nullptr}, [&](int, int) { ++tasks; });
    CHECK(tasks.load() == 100);
    // Two threads that each render on two threads take turns, and every task runs once.
    std::atomic<int> both{0};
    const auto caller = [&] {
        for (int k = 0; k < 50; ++k)
            ForEachIndex(20, RenderControl{2, nullptr, nullptr}, [&](int, int) { ++both; });
    };
    std::thread a(caller), b(caller);
    a.join();
    b.join();
    CHECK(both.load() == 2 * 50 * 20);
}

TEST_CASE("parallel render: the workers round as the caller does") {
    const int caller = std::fegetround();
    std::fesetround(FE_UPWARD);
    std::atomic<int> upward{0};
    ForEachIndex(8, RenderControl{2, nullptr, nullptr},
                 [&](int, int) { upward += std::fegetround() == FE_UPWARD; });
    std::fesetround(caller);
    std::atomic<int> same{0};
    ForEachIndex(8, RenderControl{2, nullptr, nullptr},
                 [&](int, int) { same += std::fegetround() == caller; });
    CHECK(upward.load() == 8);
    CHECK(same.load() == 8);
}

TEST_CASE("progress line: after a second, in place, cleared, and nothing off a terminal") {
    using namespace std::chrono_literals;
    const auto t0 = ProgressLine::Clock::now();
    {
        std::ostringstream out;
        ProgressLine line(out, false);
        line.Update(0.5, t0 + 5s);
        line.Clear();
        CHECK(out.str().empty());
    }
    std::ostringstream out;
    {
        ProgressLine line(out, true, 1s);
        line.Update(0.2, ProgressLine::Clock::now() + 500ms); // not yet a second
        CHECK(out.str().empty());
        line.Update(0.5, ProgressLine::Clock::now() + 2s);
        CHECK(out.str().rfind("\rrendering  50%  2.0 s elapsed, about 2.0 s left ", 0) == 0);
    }
    // The destructor clears it: back to the start of the line, erased.
    CHECK(out.str().size() > 7);
    CHECK(out.str().substr(out.str().size() - 4) == "\r\033[K");
}

TEST_CASE("parallel render: every view is the same on 1, 2 and 7 threads") {
    const Scene scene = Shipped("crossing");
    for (View view : AllViews())
        for (const Variant& variant : AllVariants()) {
            CAPTURE(Name(view));
            CAPTURE(Name(variant));
            Canvas one(23, 17);
            ViewStats one_stats;
            RenderView(view, variant, scene, one, &one_stats);
            for (int threads : {2, 7}) {
                Canvas many(23, 17);
                ViewStats stats;
                RenderView(view, variant, scene, many, &stats,
                           RenderControl{threads, nullptr, nullptr});
                CHECK(many.Pixels() == one.Pixels());
                CHECK(stats.differing_pixels == one_stats.differing_pixels);
                CHECK(stats.t_near == one_stats.t_near);
                CHECK(stats.t_far == one_stats.t_far);
            }
        }
}

TEST_CASE("command line: --threads N writes the same file for every N") {
    const auto dir = FreshFolder("threads");
    std::string first;
    for (const char* n : {"1", "2", "3", "7", "256"}) {
        const std::string out = (dir / (std::string(n) + ".ppm")).string();
        std::ostringstream o, e;
        REQUIRE(RunCommandLine({"--size", "33x21", "--threads", n, "-o", out}, o, e,
                               [](const WrittenScene&, const Options&) { return 1; }) == 0);
        if (first.empty())
            first = Slurp(out);
        CHECK(Slurp(out) == first);
    }
}
