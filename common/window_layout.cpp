#include "common/window_layout.h"

#include <algorithm>
#include <cmath>

namespace cgfs {

namespace {

// The canvas reduced by the factor that fits it in W x H, at least 1 pixel a side when any.
Box Reduced(int W, int H, int Cw, int Ch) {
    const double s = std::min(static_cast<double>(W) / Cw, static_cast<double>(H) / Ch);
    const int w = static_cast<int>(std::floor(Cw * s)), h = static_cast<int>(std::floor(Ch * s));
    if (w <= 0 || h <= 0)
        return {};
    return {0, 0, w, h};
}

} // namespace

WindowLayout LayOut(int W, int H, int Cw, int Ch, int strip_needed) {
    W = std::max(0, W), H = std::max(0, H);
    const int room = H - std::clamp(strip_needed, 0, H); // the canvas's height at most
    WindowLayout layout;
    if (Cw > 0 && Ch > 0) {
        const int factor = std::min(W / Cw, room / Ch);
        layout.canvas =
            factor >= 1 ? Box{0, 0, Cw * factor, Ch * factor} : Reduced(W, room, Cw, Ch);
    }
    layout.strip = {0, layout.canvas.h, W, H - layout.canvas.h};
    return layout;
}

std::pair<int, int> OpeningSize(int Cw, int Ch, int strip, int min_width, int Sw, int Sh) {
    int W = std::max(Cw, min_width), H = Ch + strip;
    if (W <= Sw && H <= Sh)
        return {W, H};
    const Box fit = Reduced(Sw, std::max(1, Sh - strip), Cw, Ch);
    W = std::min(Sw, std::max(fit.w, min_width));
    H = std::min(Sh, fit.h + strip);
    return {std::max(1, W), std::max(1, H)};
}

std::optional<std::pair<int, int>> CanvasPointAt(const WindowLayout& layout, int Cw, int Ch, int wx,
                                                 int wy) {
    const Box& c = layout.canvas;
    if (c.w <= 0 || c.h <= 0 || wx < c.x || wy < c.y || wx >= c.x + c.w || wy >= c.y + c.h)
        return std::nullopt;
    // Nearest-neighbour, as drawn: window column u shows canvas column floor(u Cw / w).
    const long long u = wx - c.x, v = wy - c.y;
    return std::pair{static_cast<int>(u * Cw / c.w), static_cast<int>(v * Ch / c.h)};
}

} // namespace cgfs
