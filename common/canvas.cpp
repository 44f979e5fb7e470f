#include "common/canvas.h"

#include <stdexcept>

namespace cgfs {

Canvas::Canvas(int Cw, int Ch) : Cw_(Cw), Ch_(Ch) {
    if (Cw < 1 || Ch < 1)
        throw std::invalid_argument("canvas size must be at least 1 x 1");
    pixels_.resize(static_cast<std::size_t>(Cw) * static_cast<std::size_t>(Ch));
}

// S_x = floor(Cw/2) + C_x; for even Cw this is the book's Cw/2 + Cx.
int ScreenX(int Cw, int x) {
    return Cw / 2 + x;
}

// S_y = ceil(Ch/2) - 1 - C_y; for even Ch this is the demo's Ch/2 - Cy - 1.
int ScreenY(int Ch, int y) {
    return (Ch - Ch / 2) - 1 - y;
}

bool OnCanvas(int Cw, int Ch, int x, int y) {
    return x >= -(Cw / 2) && x < Cw - Cw / 2 && y >= -(Ch / 2) && y < Ch - Ch / 2;
}

void Canvas::PutPixel(int x, int y, Color color) {
    // Compare before mapping so that no x or y, however large, can overflow.
    if (!OnCanvas(Cw_, Ch_, x, y))
        return;
    pixels_[static_cast<std::size_t>(ScreenY(Ch_, y)) * Cw_ + ScreenX(Cw_, x)] = color;
}

long DifferingPixels(const Canvas& a, const Canvas& b) {
    if (a.Cw() != b.Cw() || a.Ch() != b.Ch())
        throw std::invalid_argument("canvases of different sizes");
    long n = 0;
    for (std::size_t i = 0; i < a.Pixels().size(); ++i)
        n += !(a.Pixels()[i] == b.Pixels()[i]);
    return n;
}

int CanvasX(int Cw, int Sx) {
    return Sx - Cw / 2;
}

int CanvasY(int Ch, int Sy) {
    return (Ch - Ch / 2) - 1 - Sy;
}

} // namespace cgfs
