#include "chapter02_basic/square/square_probe.h"

#include "chapter02_basic/square/certified_square.h"
#include "chapter02_basic/square/sampled_fill.h"

#include <cstdio>
#include <string>

namespace cgfs {

namespace {

std::string Text(Color c) {
    char text[24];
    std::snprintf(text, sizeof text, "(%d, %d, %d)", c.r, c.g, c.b);
    return text;
}

std::string Area(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", v); // dyadic: exact to the depths used
    return text;
}

// A row of --probe's table: the name, then the value in the column of the probe's own rows.
void Row(std::ostream& out, const std::string& name, const std::string& value) {
    constexpr std::size_t kNameWidth = 36; // variants/probe.cpp's
    out << name << std::string(name.size() < kNameWidth ? kNameWidth - name.size() : 1, ' ')
        << value << "\n";
}

} // namespace

void PrintSquareProbe(std::ostream& out, const WrittenScene& scene, int Cw, int Ch, int x, int y,
                      const Variant& variant) {
    const CertifiedSquares squares(scene, Cw, Ch);
    const std::vector<Color>& palette = squares.Palette();
    const SquareAreas mean = squares.Areas(x, y, SquareGoal::average);
    const SquareAreas most = squares.Areas(x, y, SquareGoal::predominant);
    char square[96];
    std::snprintf(square, sizeof square, "[%d, %d] x [%d, %d], refined to depth %d", x, x + 1, y,
                  y + 1, mean.depth);
    Row(out, "square (--fill)", square);
    for (std::size_t k = 0; k < palette.size(); ++k)
        if (mean.low[k] > 0 || mean.undecided > 0)
            Row(out,
                std::string("  area ")
                    .append(Text(palette[k]))
                    .append(k == 0 ? ", background" : ""),
                std::string("[")
                    .append(Area(mean.low[k]))
                    .append(", ")
                    .append(Area(mean.low[k] + mean.undecided))
                    .append("]"));
    bool proven = false;
    const Color predominant = PredominantColor(most, palette, &proven);
    Row(out, "  predominant",
        Text(predominant) +
            (proven ? ", proven" : ", not proven at the limit: the largest lower bound"));
    const Color average = AverageColor(mean, palette, &proven);
    Row(out, "  average",
        Text(average) + (proven ? ", each channel the true mean's floor or ceiling"
                                : ", not proven at the limit: the bounds' midpoint"));
    if (variant.precision == Precision::exact)
        return;
    WithFormula(variant, [&]<typename T, typename Formula>() {
        const Color corner = TraceRay<T, Formula>(
            Vec3<T>(0, 0, 0), CanvasPointToViewport<T>(T(x), T(y), Cw, Ch, scene.scene), T(1),
            std::numeric_limits<T>::infinity(), scene.scene);
        Row(out, "  corner ray (the book's)", Text(corner));
        Row(out, "  center ray", Text(SampledColor<T, Formula>(x, y, 1, Cw, Ch, scene.scene)));
    });
}

} // namespace cgfs
