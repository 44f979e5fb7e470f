#pragma once
// The exact image's one-pass filter (ExactFilter::Trace) on eight pixels of a row at once:
// the same formulas and bounds, each operation on eight lanes (docs/fast_exact.md, "Lanes").

#include "chapter02_basic/exact/filter.h"
#include "chapter02_basic/parallel/cache_aligned.h"

#include <vector>

namespace cgfs {

constexpr int kLanes = 8;

// The filter's per-sphere constants as one array per quantity, so that a sphere's value
// loads into every lane at once.
struct FilterArrays {
    CacheAlignedVector<double> cx, cy, cz, abs_cx, abs_cy, abs_cz, r2, c, abs_c;
    // 1 when the sphere lies wholly beyond the projection plane, cz - |r| > d exactly: every
    // point of it has z > d, so every root has t > 1 and TraceRay's range asks nothing.
    CacheAlignedVector<char> beyond;
    FilterArrays(const std::vector<ExactFilter::FilterSphere>& spheres,
                 const ExactNumbers& numbers);
};

// With vectors of `width` (LaneWidth's answer) doubles, for the pixels whose rays are (Dx[i],
// Dy[i], d), i < kLanes, with D_x = x Vw / Cw and D_y = y Vh / Ch computed as ExactFilter does: the
// sphere TraceRay truly chooses among the candidates (indices into the arrays, in scene order), -1
// for none, or ExactFilter::kUndecided. True only where ExactFilter's Applies() is. The vector
// width TraceLanes runs at when asked for `requested` lanes (0: the widest): 8 with AVX-512, 4 with
// AVX2, 2 elsewhere, never more than requested (but 2 at least).
int LaneWidth(int requested = 0);

void TraceLanes(int width, const FilterArrays& spheres, const int* candidates, int count,
                const double (&Dx)[kLanes], const double (&Dy)[kLanes], double d,
                int (&chosen)[kLanes]);

} // namespace cgfs
