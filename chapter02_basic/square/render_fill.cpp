#include "chapter02_basic/square/render_fill.h"

#include "chapter02_basic/parallel/render_parallel.h"
#include "chapter02_basic/square/certified_square.h"
#include "chapter02_basic/square/sampled_fill.h"
#include "chapter02_basic/variants/views.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace cgfs {

namespace {

constexpr int kBlock = 16; // the certified fills first try blocks of 16 x 16 pixels whole

// Pixels [x0, x0 + w) x [y0, y0 + h): one color for the block when it is proven, else halves.
// `among`: the spheres the enclosing block may show.
void FillBlock(const CertifiedSquares& squares, SquareGoal goal, Canvas& canvas, int x0, int y0,
               int w, int h, const std::vector<int>* among, std::atomic<long>& undecided) {
    if (w == 1 && h == 1) {
        const SquareAreas areas = squares.Areas(x0, y0, goal, among);
        bool proven = false;
        const Color color = goal == SquareGoal::predominant
                                ? PredominantColor(areas, squares.Palette(), &proven)
                                : AverageColor(areas, squares.Palette(), &proven);
        undecided += !proven;
        canvas.PutPixel(x0, y0, color);
        return;
    }
    // A box as wide as the block's longer side holds the block: proven there, proven here.
    std::vector<int> kept;
    if (const std::optional<int> color = squares.ColorOf(x0, y0, std::max(w, h), among, &kept)) {
        for (int x = x0; x < x0 + w; x++)
            for (int y = y0; y < y0 + h; y++)
                canvas.PutPixel(x, y, squares.Palette()[static_cast<std::size_t>(*color)]);
        return;
    }
    const int w1 = (w + 1) / 2, h1 = (h + 1) / 2;
    FillBlock(squares, goal, canvas, x0, y0, w1, h1, &kept, undecided);
    if (w > w1)
        FillBlock(squares, goal, canvas, x0 + w1, y0, w - w1, h1, &kept, undecided);
    if (h > h1)
        FillBlock(squares, goal, canvas, x0, y0 + h1, w1, h - h1, &kept, undecided);
    if (w > w1 && h > h1)
        FillBlock(squares, goal, canvas, x0 + w1, y0 + h1, w - w1, h - h1, &kept, undecided);
}

} // namespace

std::optional<std::string> CheckFill(const Fill& fill, const Variant& variant) {
    if ((fill.kind == FillKind::center || fill.kind == FillKind::grid) &&
        variant.precision == Precision::exact)
        return "--fill " + Name(fill) +
               " traces rays in float, double or long-double; with --precision exact, use "
               "--fill corner (the exact one-ray image) or the certified predominant and average";
    return std::nullopt;
}

void RenderFill(const Fill& fill, const Variant& variant, const WrittenScene& scene, Canvas& canvas,
                const RenderControl& control, FillStats* stats) {
    const int Cw = canvas.Cw(), Ch = canvas.Ch();
    if (fill.kind == FillKind::corner)
        return RenderVariant(variant, scene, canvas, control);
    if (const std::optional<std::string> why = CheckFill(fill, variant))
        throw std::invalid_argument(*why);
    if (!IsCertified(fill)) {
        const int n = fill.kind == FillKind::center ? 1 : fill.n;
        WithFormula(variant, [&]<typename T, typename Formula>() {
            ForEachColumn(Cw, control, [&](int, int x) {
                for (int y = -Ch / 2; y < (Ch + 1) / 2; y++)
                    canvas.PutPixel(x, y, SampledColor<T, Formula>(x, y, n, Cw, Ch, scene.scene));
            });
        });
        return;
    }
    const CertifiedSquares squares(scene, Cw, Ch);
    const SquareGoal goal =
        fill.kind == FillKind::predominant ? SquareGoal::predominant : SquareGoal::average;
    const int columns = (Cw + kBlock - 1) / kBlock, rows = (Ch + kBlock - 1) / kBlock;
    std::atomic<long> undecided{0};
    ForEachIndex(columns * rows, control, [&](int, int i) {
        const int x0 = -Cw / 2 + (i / rows) * kBlock, y0 = -Ch / 2 + (i % rows) * kBlock;
        const int w = std::min(kBlock, (Cw + 1) / 2 - x0), h = std::min(kBlock, (Ch + 1) / 2 - y0);
        FillBlock(squares, goal, canvas, x0, y0, w, h, nullptr, undecided);
    });
    if (stats != nullptr)
        stats->undecided_squares = undecided;
}

long RenderFillError(const Fill& fill, const Variant& variant, const WrittenScene& scene,
                     Canvas& canvas, const RenderControl& control) {
    const bool to_average = fill.kind == FillKind::grid || fill.kind == FillKind::average;
    Canvas truth(canvas.Cw(), canvas.Ch());
    RenderFill({to_average ? FillKind::average : FillKind::predominant}, variant, scene, truth,
               control.Pass(0, 2));
    RenderFill(fill, variant, scene, canvas, control.Pass(1, 2));
    long off = 0;
    for (int Sx = 0; Sx < canvas.Cw(); ++Sx)
        for (int Sy = 0; Sy < canvas.Ch(); ++Sy) {
            const Color got = canvas.At(Sx, Sy), want = truth.At(Sx, Sy);
            const int levels = std::max(
                {std::abs(got.r - want.r), std::abs(got.g - want.g), std::abs(got.b - want.b)});
            const bool wrong = to_average ? levels > 1 : levels > 0;
            off += wrong;
            const Color faded = Faded(want);
            const double share = to_average ? std::min(1.0, levels / 64.0) : 1.0;
            const auto mix = [&](int from, int to) {
                return static_cast<std::uint8_t>(std::lround(from + (to - from) * share));
            };
            canvas.PutPixel(CanvasX(canvas.Cw(), Sx), CanvasY(canvas.Ch(), Sy),
                            wrong ? Color{mix(faded.r, view_colors::kWrong.r),
                                          mix(faded.g, view_colors::kWrong.g),
                                          mix(faded.b, view_colors::kWrong.b)}
                                  : faded);
        }
    return off;
}

} // namespace cgfs
