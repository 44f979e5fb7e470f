#include "chapter02_basic/exact/depth.h"

#include "chapter02_basic/exact/filter_terms.h"
#include "chapter02_basic/exact/rational.h"

#include <gmpxx.h>

#include <cfenv>
#include <cmath>
#include <limits>

// The bounds assume a binary type rounded to nearest, one rounding per operation.
static_assert(std::numeric_limits<double>::radix == 2 &&
              std::numeric_limits<long double>::radix == 2);
#if defined(__FAST_MATH__)
#error "the exact depth view's bounds need IEEE arithmetic: build without -ffast-math"
#endif

namespace cgfs {

using namespace filter_terms;

namespace {

// The filter's magnitudes (docs/exact.md): 0 or [2^-100, 2^100]; c 0 or at least 2^-304.
template <typename W> bool InRange(W v) {
    const W m = std::fabs(v);
    return m == 0 || (m >= W(0x1p-100L) && m <= W(0x1p100L));
}

template <typename W> bool CInRange(W c) {
    return c == 0 || std::fabs(c) >= W(0x1p-304L);
}

// Whether W's arithmetic has the precision its type says: x87's precision control can be set
// to fewer bits (and a valgrind run computes x87 in double).
template <typename W> bool FullPrecision() {
    volatile W one = 1, least = std::numeric_limits<W>::epsilon();
    return one + least != one;
}

} // namespace

template <typename W>
ExactDepthIn<W>::ExactDepthIn(const ExactNumbers& numbers, int Cw, int Ch)
    : Vw_(NearestOf<W>(numbers.Vw)), Vh_(NearestOf<W>(numbers.Vh)), d_(NearestOf<W>(numbers.d)),
      Cw_(Cw), Ch_(Ch) {
    applies_ = FullPrecision<W>() && std::fegetround() == FE_TONEAREST && Cw <= (1 << 15) &&
               Ch <= (1 << 15) && InRange(Vw_) && InRange(Vh_) && InRange(d_);
    // Each number is a leaf of depth 1, its nearest W; r^2 of depth 2 as in the filter, and
    // c, the nearest W of the exact c, within the filter's depth 2.
    for (const auto& [cx, cy, cz, r] : numbers.spheres) {
        Sphere s;
        s.cx = NearestOf<W>(cx), s.cy = NearestOf<W>(cy), s.cz = NearestOf<W>(cz);
        s.abs_cx = std::fabs(s.cx), s.abs_cy = std::fabs(s.cy), s.abs_cz = std::fabs(s.cz);
        const W radius = NearestOf<W>(r);
        s.r2 = radius * radius;
        s.c = NearestOf<W>(cx * cx + cy * cy + cz * cz - r * r);
        s.abs_c = std::fabs(s.c);
        applies_ = applies_ && InRange(s.cx) && InRange(s.cy) && InRange(s.cz) && InRange(radius) &&
                   CInRange(s.c);
        spheres_.push_back(s);
    }
}

template <typename W>
std::optional<DepthInterval<W>> ExactDepthIn<W>::Enclosure(int x, int y, int sphere,
                                                           int side) const {
    // E1..E3 in W: D_x, D_y of depth 3, a of depth 9.
    Ray ray;
    ray.Dx = x * Vw_ / Cw_, ray.Dy = y * Vh_ / Ch_, ray.Dz = d_;
    ray.abs_Dx = std::fabs(ray.Dx), ray.abs_Dy = std::fabs(ray.Dy), ray.abs_Dz = std::fabs(ray.Dz);
    ray.a = (ray.Dx * ray.Dx + ray.Dy * ray.Dy) + ray.Dz * ray.Dz;
    const Sphere& f = spheres_[static_cast<std::size_t>(sphere)];
    // N within E_N (docs/exact.md, "Comparing roots"); 2 E_N covers rounding N +- 2 E_N.
    const Bounded<W> N = NumeratorOf(f, ray, BetaOf(f, ray), side);
    const W N_low = N.value - 2 * N.error, N_high = N.value + 2 * N.error;
    if (!(N_low > 0))
        return std::nullopt;
    // a within eps(9) a~; 4u more covers the three roundings of each end.
    constexpr W u = Unit<W>(), e = Eps<W>(9);
    const W low = N_low / (ray.a * (1 + e)) * (1 - 4 * u);
    const W high = N_high / (ray.a * (1 - e)) * (1 + 4 * u);
    return DepthInterval<W>{low, high};
}

template <typename W>
std::optional<DepthInterval<double>> ExactDepthIn<W>::Depth(int x, int y, int sphere,
                                                            int side) const {
    static_assert(std::numeric_limits<W>::digits <= std::numeric_limits<long double>::digits,
                  "low and high must be long doubles for the rounding below");
    const std::optional<DepthInterval<W>> root = Enclosure(x, y, sphere, side);
    if (!root)
        return std::nullopt;
    // Rounding is monotone: the root's long double lies between low and high (long doubles
    // themselves), and its double between theirs.
    return DepthInterval<double>{static_cast<double>(root->low), static_cast<double>(root->high)};
}

template class ExactDepthIn<double>;
template class ExactDepthIn<long double>;

} // namespace cgfs
