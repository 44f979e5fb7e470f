#pragma once
// The colors seen through a pixel's square, each with its area bounded (docs/square.md):
// sub-squares that interval arithmetic proves to show one color throughout count exactly,
// the rest is undecided, and undecided sub-squares are split in four until the question
// asked (which color is predominant, what is the average) is answered or a limit is reached.

#include "chapter02_basic/exact/written_scene.h"
#include "chapter02_basic/square/interval.h"
#include "common/color.h"

#include <optional>
#include <vector>

namespace cgfs {

// What a square is refined for.
enum class SquareGoal { predominant, average };

// A pixel's square, its area 1: palette color k covers at least low[k] of it and at most
// low[k] + undecided.
struct SquareAreas {
    std::vector<double> low;
    double undecided = 1;
    int depth = 0;         // the finest level split (a level-L sub-square is 4^-L)
    bool at_limit = false; // refinement stopped before the goal was met
};

// What the certified fills make of the areas. `proven` is false when the refinement limit came
// first: then the predominant color is the one with the largest lower bound (ties to the
// earliest in the palette), and the average the midpoint of its bounds rounded to nearest.
Color PredominantColor(const SquareAreas& areas, const std::vector<Color>& palette, bool* proven);
// Each channel faithfully rounded (the floor or the ceiling of the true mean) when proven.
Color AverageColor(const SquareAreas& areas, const std::vector<Color>& palette, bool* proven);
// Whether the areas answer the goal.
bool GoalMet(const SquareAreas& areas, const std::vector<Color>& palette, SquareGoal goal);

class CertifiedSquares {
  public:
    // Splits stop at depth `max_depth` (a sub-square 4^-max_depth of the pixel).
    CertifiedSquares(const WrittenScene& scene, int Cw, int Ch, int max_depth = 12);

    // The background first, then each sphere's color in the file's order, each once.
    const std::vector<Color>& Palette() const { return palette_; }

    // The palette index of the one color seen through the whole box [x0, x0 + side] x
    // [y0, y0 + side] of the canvas's plane (canvas units: pixel (x, y)'s square is
    // [x, x + 1] x [y, y + 1]), or nothing when the box cannot be proven one color.
    std::optional<int> ColorOf(double x0, double y0, double side) const;

    // ColorOf for the spheres listed in `among` alone (indices of the scene's spheres without
    // repeats; all when null), putting in `kept` those the box may show: a box inside this one
    // needs no other.
    std::optional<int> ColorOf(double x0, double y0, double side, const std::vector<int>* among,
                               std::vector<int>* kept) const;

    // Pixel (x, y)'s square refined until `goal` is met or the limit is reached; `among` as
    // above, for a pixel inside a box already tried.
    SquareAreas Areas(int x, int y, SquareGoal goal, const std::vector<int>* among = nullptr) const;

    int MaxDepth() const { return max_depth_; }

  private:
    struct Ball {
        Interval cx, cy, cz, c; // c = |C|^2 - r^2
        int color;              // palette index
    };
    std::vector<Ball> balls_; // the scene's spheres without repeats
    std::vector<Color> palette_;
    Interval Vw_over_Cw_, Vh_over_Ch_, d_;
    int max_depth_;
};

} // namespace cgfs
