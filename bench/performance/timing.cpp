#include "bench/performance/timing.h"

#include "bench/bench_common.h"

#include "chapter02_basic/exact/decimal.h"
#include "chapter02_basic/program/scene_file.h"
#include "common/system/process.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <stdexcept>

namespace cgfs::performance {

// A scene as written, which the exact image takes, and the name the page gives it.
Written Loaded(const std::filesystem::path& file) {
    return {LoadWrittenScene(file.string()), file.stem().string()};
}

// n spheres, none overlapping another, from a fixed seed: radius 0.2 to 1, centers within
// 30 units of the axis in x and y and 40 to 90 away in z, each number with 17 digits.
Written NonOverlapping(int n) {
    std::mt19937_64 random(20261215);
    std::uniform_real_distribution<double> xy(-30, 30), z(40, 90), radius(0.2, 1);
    struct Ball {
        double x, y, z, r;
    };
    std::vector<Ball> balls;
    while (static_cast<int>(balls.size()) < n) {
        const Ball b{xy(random), xy(random), z(random), radius(random)};
        const bool overlaps = std::any_of(balls.begin(), balls.end(), [&](const Ball& o) {
            const double dx = b.x - o.x, dy = b.y - o.y, dz = b.z - o.z;
            return dx * dx + dy * dy + dz * dz <= (b.r + o.r) * (b.r + o.r);
        });
        if (!overlaps)
            balls.push_back(b);
    }
    // Built here rather than parsed: 10,000 spheres exceed a scene file's 1 MiB.
    Written s{
        {Scene{}, SceneDecimals{*ParseDecimal("1"), *ParseDecimal("1"), *ParseDecimal("1"), {}}},
        std::to_string(n) + " spheres"};
    for (std::size_t i = 0; i < balls.size(); ++i) {
        const double values[4] = {balls[i].x, balls[i].y, balls[i].z, balls[i].r};
        std::array<Decimal, 4> written;
        double read[4];
        for (int k = 0; k < 4; ++k) {
            char text[64];
            std::snprintf(text, sizeof text, "%#.17g", values[k]);
            written[k] = *ParseDecimal(text);
            read[k] = std::strtod(text, nullptr); // the double the parser would read
        }
        const auto channel = [](std::size_t v) { return static_cast<std::uint8_t>(v % 256); };
        s.scene.spheres.push_back(
            {{read[0], read[1], read[2]}, read[3], {channel(i * 37), channel(i * 91), 200}});
        s.decimals->spheres.push_back(written);
    }
    return s;
}

namespace {

double worst_spread = 1;

} // namespace

double Since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Each contender once per round after one warm-up round, so that the machine's other load
// falls on all of them alike; the median of each, in ms.
std::vector<double> Medians(const std::vector<std::function<void()>>& contenders, int reps) {
    std::vector<std::vector<double>> ms(contenders.size());
    for (int rep = -1; rep < reps; ++rep)
        for (std::size_t i = 0; i < contenders.size(); ++i) {
            const Clock::time_point start = Clock::now();
            contenders[i]();
            if (rep >= 0)
                ms[i].push_back(Since(start));
        }
    std::vector<double> medians;
    for (std::vector<double>& m : ms) {
        std::sort(m.begin(), m.end());
        medians.push_back(m[m.size() / 2]);
        const std::size_t quarter = (m.size() - 1) / 4;
        const double low = m[quarter], high = m[m.size() - 1 - quarter];
        if (low > 0)
            worst_spread = std::max(worst_spread, high / low);
    }
    return medians;
}

double WorstSpread() {
    return worst_spread;
}

// The program run whole with these arguments, its output thrown away; the wall time in ms.
double WholeRun(const std::string& program, const std::vector<std::string>& args) {
    const Clock::time_point start = Clock::now();
    int status = 0;
    try {
        status = RunQuietly(program, args);
    } catch (const std::runtime_error& e) {
        throw BenchOptionError(e.what());
    }
    const double ms = Since(start);
    if (status != 0)
        throw BenchOptionError(program + " " + args.front() + " ...: failed (status " +
                               std::to_string(status) + ")");
    return ms;
}

std::function<void()> Renders(const Variant& variant, const Written& s, Canvas& canvas,
                              int threads) {
    return [&variant, &s, &canvas, threads] {
        RenderVariant(variant, s, canvas, RenderControl{threads, nullptr, nullptr});
    };
}

std::function<void()> RendersFast(const Written& s, Canvas& canvas, int threads,
                                  FastExactSteps steps) {
    return [&s, &canvas, threads, steps] {
        RenderExactFast(s, canvas, nullptr, RenderControl{threads, nullptr, nullptr}, steps);
    };
}
} // namespace cgfs::performance
