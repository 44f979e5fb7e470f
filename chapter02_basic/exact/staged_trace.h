#pragma once
// The exact image's decision for one pixel in stages (docs/exact.md, "The staged decision"):
// the double filter, then sphere by sphere in double, then double-double, then GMP
// rationals for what is still undecided, each stage leaving out what it proved.

#include "chapter02_basic/exact/double_double_stage.h"
#include "chapter02_basic/exact/exact_scene.h"
#include "chapter02_basic/exact/filter.h"
#include "chapter02_basic/exact/stages.h"
#include "chapter02_basic/scene.h"

#include <cstdint>
#include <vector>

namespace cgfs {

// One tracer's counts: which stage settled how many pixels, and how many spheres the later
// stages were handed.
struct ExactTracerStats {
    std::uint64_t pixels = 0;
    std::uint64_t by_filter = 0;                // the double filter's one pass (ExactFilter::Trace)
    std::uint64_t by_sifting = 0;               // sphere by sphere in double (ExactFilter::Sift)
    std::uint64_t by_double_double = 0;         // ExactDoubleDouble::Refine
    std::uint64_t by_rationals = 0;             // GMP, over the spheres still in the running
    std::uint64_t spheres_in_double_double = 0; // summed over the pixels that reached it
    std::uint64_t spheres_in_rationals = 0;     // likewise; every sphere, out of the range
};

// One tracer for one thread: it keeps its scratch list and its counts between pixels.
class ExactStagedTracer {
  public:
    // The scene's doubles and its numbers as written (NumbersOf); throws
    // std::invalid_argument as ExactScene does.
    ExactStagedTracer(const Scene& scene, const ExactNumbers& numbers, int Cw, int Ch);
    // The scene's doubles as its numbers; throws as NumbersOf does, too.
    ExactStagedTracer(const Scene& scene, int Cw, int Ch);

    // The sphere TraceRay truly chooses for canvas pixel (x, y), -1 for none. The filter's
    // one pass inline, since it settles almost every pixel of most scenes.
    int Trace(int x, int y) {
        ++stats_.pixels;
        if (filtered_)
            if (const int sphere = filter_.Trace(x, y); sphere != ExactFilter::kUndecided) {
                ++stats_.by_filter;
                return sphere;
            }
        return Settle(x, y);
    }

    const ExactTracerStats& Stats() const { return stats_; }

  private:
    int Settle(int x, int y); // the later stages, for a pixel the one pass left undecided
    std::size_t spheres_;
    ExactScene exact_;
    ExactFilter filter_;
    bool filtered_; // the floating-point stages' bounds are proven for this scene and canvas
    ExactDoubleDouble double_double_;
    std::vector<Contender> contenders_;
    ExactTracerStats stats_;
};

// NumbersOf(written), with every sphere that has the center and radius of an earlier one, as
// written, left out of both the numbers and `kept` (the scene's doubles): it never wins
// Listing 2-4's strict < yet ties on every pixel, and ties cost GMP. `original`, if given,
// gets each kept sphere's index in the scene as written. Throws as NumbersOf does.
ExactNumbers NumbersWithoutRepeats(const WrittenScene& written, Scene& kept,
                                   std::vector<int>* original = nullptr);

} // namespace cgfs
