#pragma once
// The canvas of Chapter 1: Cw x Ch pixels, addressed by PutPixel in centered
// coordinates (x right, y up), stored row by row from the top-left corner.

#include "common/color.h"

#include <limits>
#include <vector>

namespace cgfs {

// The canvas columns x in [first, end) that one call of Render paints: every
// column by default; a parallel render gives each thread a band of them.
struct Columns {
    int first = std::numeric_limits<int>::min();
    int end = std::numeric_limits<int>::max();
    bool Hold(int x) const { return first <= x && x < end; }
};

class Canvas {
  public:
    Canvas(int Cw, int Ch);

    int Cw() const { return Cw_; }
    int Ch() const { return Ch_; }

    // Does nothing outside the canvas, as in Chapter 1.
    void PutPixel(int x, int y, Color color);

    // Screen coordinates: origin top-left, y down.
    Color At(int Sx, int Sy) const { return pixels_[static_cast<std::size_t>(Sy) * Cw_ + Sx]; }
    const std::vector<Color>& Pixels() const { return pixels_; }
    // Screen row Sy's Cw pixels, for a renderer that writes a row at a time.
    Color* Row(int Sy) { return pixels_.data() + static_cast<std::size_t>(Sy) * Cw_; }

  private:
    int Cw_, Ch_;
    std::vector<Color> pixels_;
};

// How many pixels of two canvases of one size differ.
long DifferingPixels(const Canvas& a, const Canvas& b);

// Canvas coordinates span x in [-floor(Cw/2), ceil(Cw/2)) and likewise y, the bounds of
// Listing 2-2's loops (docs/chapter02.md, "Aside: Chapter 1's canvas and PutPixel").
bool OnCanvas(int Cw, int Ch, int x, int y);

// The canvas-to-screen mapping of the book's demo, extended to odd sizes.
int ScreenX(int Cw, int x);
int ScreenY(int Ch, int y);
// ...and back: the canvas coordinates of screen pixel (Sx, Sy).
int CanvasX(int Cw, int Sx);
int CanvasY(int Ch, int Sy);

// Listing 2-2's loops, copied for the loops beside it: TEST_CASE("ForEachCanvasPixel") checks it.
template <typename F> void ForEachCanvasPixel(int Cw, int Ch, F&& f) {
    for (int x = -Cw / 2; x < (Cw + 1) / 2; x++)
        for (int y = -Ch / 2; y < (Ch + 1) / 2; y++)
            f(x, y);
}

} // namespace cgfs
