#pragma once
// Where the window puts the canvas and its strip, at any window size: no SDL here, so
// the tests can check every size.

#include <optional>
#include <utility>

namespace cgfs {

struct Box {
    int x = 0, y = 0, w = 0, h = 0;
    bool operator==(const Box&) const = default;
};

struct WindowLayout {
    Box canvas; // at the top-left: Cw x Ch times a whole factor when one fits, else smaller
    Box strip;  // below the canvas, the window's whole width and the rest of its height
    bool operator==(const WindowLayout&) const = default;
};

// A W x H window showing a Cw x Ch canvas above a strip that needs `strip_needed` pixels of
// height: the strip gets at least that (all of H when H is less), the canvas the largest
// whole factor that fits the rest (so its pixels stay squares), or, when not even factor 1
// fits, the largest nearest-neighbour reduction that does.
WindowLayout LayOut(int W, int H, int Cw, int Ch, int strip_needed);

// The window to open for a Cw x Ch canvas and a strip of `strip` pixels on a screen whose
// usable area is Sw x Sh: the canvas at factor 1 and the strip, at least `min_width` wide,
// reduced to fit the screen when that is too large.
std::pair<int, int> OpeningSize(int Cw, int Ch, int strip, int min_width, int Sw, int Sh);

// The canvas's screen pixel (S_x, S_y of Chapter 1) shown at window point (wx, wy); none
// off the canvas.
std::optional<std::pair<int, int>> CanvasPointAt(const WindowLayout& layout, int Cw, int Ch, int wx,
                                                 int wy);

} // namespace cgfs
