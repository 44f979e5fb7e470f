#pragma once
// A diagram drawn into a canvas, for the window's G key and --diagram with -o FILE.png: the
// SVG's shapes at the canvas's size, without its words (the window's strip says them).

#include "chapter02_basic/diagrams/diagram.h"
#include "common/canvas.h"

#include <string>

namespace cgfs {

// Where the picture puts a point of the plane: screen pixel (Sx, Sy) of the canvas, the
// drawing fitted inside a margin and centered, one scale for both axes.
struct DiagramFit {
    double scale, left, top; // Sx = left + (h - low.h) scale, Sy = top + (high.v - v) scale
    double Sx(const Diagram& g, PlanePoint p) const { return left + (p.h - g.low.h) * scale; }
    double Sy(const Diagram& g, PlanePoint p) const { return top + (g.high.v - p.v) * scale; }
};
DiagramFit FitDiagram(const Diagram& diagram, int Cw, int Ch);

// White paper; the axis and the field of view's edges in grey (dashed); each sphere's circle
// tinted with its color and outlined (dashed for an outline off the plane); the viewport in
// black; O a black dot; the ray in black, its marks as rings, the chosen one filled.
void DrawDiagram(const Diagram& diagram, Canvas& canvas);

// What the picture's shapes are, in one line, for the window's strip.
std::string DiagramLegend(const Diagram& diagram);

} // namespace cgfs
