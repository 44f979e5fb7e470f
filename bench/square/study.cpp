#include "bench/square/study.h"

#include "chapter02_basic/square/render_fill.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>

namespace cgfs::square_study {

double MedianMs(int reps, const std::function<void()>& render) {
    render(); // warm-up: pages touched, caches filled
    std::vector<double> ms;
    for (int r = 0; r < reps; ++r) {
        const auto start = std::chrono::steady_clock::now();
        render();
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count());
    }
    std::sort(ms.begin(), ms.end());
    return ms[ms.size() / 2];
}

namespace {

int Channel(Color c, int k) {
    return k == 0 ? c.r : k == 1 ? c.g : c.b;
}

} // namespace

SceneStudy Study(const std::string& name, const WrittenScene& scene, int size, int reps,
                 int threads) {
    SceneStudy s;
    s.name = name;
    s.size = size;
    const RenderControl control{threads, nullptr, nullptr};
    s.predominant = Canvas(size, size);
    s.average = Canvas(size, size);
    FillStats stats;
    s.predominant_ms = MedianMs(reps, [&] {
        RenderFill({FillKind::predominant}, {}, scene, s.predominant, control, &stats);
    });
    s.predominant_unsettled = stats.undecided_squares;
    s.average_ms = MedianMs(
        reps, [&] { RenderFill({FillKind::average}, {}, scene, s.average, control, &stats); });
    s.average_unsettled = stats.undecided_squares;
    Canvas exact(size, size), book(size, size);
    RenderVariant({Precision::exact}, scene, exact, control);
    RenderVariant({}, scene, book, control);
    s.rounding_wrong = DifferingPixels(book, exact);
    const Variant kinds[] = {{Precision::double_, Quadratic::book},
                             {Precision::float_, Quadratic::book}};
    const Fill fills[] = {{FillKind::corner},  {FillKind::center},  {FillKind::grid, 2},
                          {FillKind::grid, 4}, {FillKind::grid, 8}, {FillKind::grid, 16}};
    for (const Variant& variant : kinds) {
        if (CheckRange(variant, scene.scene))
            continue; // float cannot hold this scene's numbers
        for (const Fill& fill : fills) {
            FillRow row{fill, variant};
            Canvas canvas(size, size);
            row.ms = MedianMs(reps, [&] { RenderFill(fill, variant, scene, canvas, control); });
            row.not_predominant = DifferingPixels(canvas, s.predominant);
            long sum = 0;
            for (int Sx = 0; Sx < size; ++Sx)
                for (int Sy = 0; Sy < size; ++Sy)
                    for (int k = 0; k < 3; ++k) {
                        const int e = std::abs(Channel(canvas.At(Sx, Sy), k) -
                                               Channel(s.average.At(Sx, Sy), k));
                        sum += e;
                        row.max_error = std::max(row.max_error, e);
                    }
            row.mean_error = static_cast<double>(sum) / (3.0 * size * size);
            s.rows.push_back(row);
            if (variant.precision == Precision::double_ &&
                (fill.kind == FillKind::corner || fill.kind == FillKind::center ||
                 (fill.kind == FillKind::grid && fill.n == 4)))
                s.pictures.emplace_back(fill, canvas);
        }
    }
    return s;
}

Speed MeasureSpeed(int size, int reps) {
    const WrittenScene scene(Figure2_10Scene());
    Canvas canvas(size, size);
    const RenderControl one{1, nullptr, nullptr}, two{2, nullptr, nullptr};
    Speed speed;
    speed.corner_ms = MedianMs(reps, [&] { RenderVariant({}, scene, canvas, one); });
    const auto fill = [&](FillKind kind, const RenderControl& control) {
        return MedianMs(reps, [&] { RenderFill({kind}, {}, scene, canvas, control); });
    };
    speed.predominant_ms = fill(FillKind::predominant, one);
    speed.average_ms = fill(FillKind::average, one);
    speed.predominant_two_ms = fill(FillKind::predominant, two);
    speed.average_two_ms = fill(FillKind::average, two);
    return speed;
}

} // namespace cgfs::square_study
