#pragma once
// The exact discriminant, regions and depth views' decisions, pixel by pixel, true for the
// scene as written (docs/views.md, "Under --precision exact, fast"): the image's filter
// decides what it can, GMP rationals the rest. variants/views.cpp paints them.

#include "chapter02_basic/exact/written_scene.h"

#include <memory>
#include <utility>

namespace cgfs {

// Table 2-1's region of a root, in the order a line coming from t = -inf meets them.
enum class RootRegion { none, behind, before_plane, in_scene };

// The discriminant view's facts for one pixel: whether some sphere's discriminant is exactly
// 0; of the spheres the line meets, the one whose center is nearest along it (the smallest
// |beta|, the first on a tie; -1 for none); and its level floor(256 disc / (a r^2)), at most
// 255 (0 when tangent).
struct DiscriminantFacts {
    bool tangent = false;
    int chosen = -1;
    int level = 0;
};

enum class ExactViewKind { discriminant, regions, depth };

class ExactViewDecisions {
  public:
    // `filtered` false: every decision in rationals, for the cross-check. `workers`: how many
    // threads ask at once, each with its own index. Throws as RenderExact does.
    ExactViewDecisions(const WrittenScene& scene, int Cw, int Ch, ExactViewKind kind, bool filtered,
                       int workers);
    ~ExactViewDecisions();
    ExactViewDecisions(const ExactViewDecisions&) = delete;
    ExactViewDecisions& operator=(const ExactViewDecisions&) = delete;

    DiscriminantFacts Discriminant(int worker, int x, int y) const;
    // The region of the smallest root over every sphere the line meets.
    RootRegion SmallestRoot(int worker, int x, int y) const;
    // For ExactViewKind::depth only: closest_t rounded to a long double, then to a double;
    // inf when nothing is hit. The image's staged decision names the sphere; only its root
    // is made in rationals.
    double Depth(int worker, int x, int y) const;
    // A pair of doubles holding Depth(x, y), from the filter where it names the sphere and
    // its long double bounds settle the root; {t, t} from Depth otherwise.
    std::pair<double, double> DepthBounds(int worker, int x, int y) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Throws std::invalid_argument for a scene the exact image refuses (as RenderExact does).
void CheckExactScene(const WrittenScene& scene);

} // namespace cgfs
