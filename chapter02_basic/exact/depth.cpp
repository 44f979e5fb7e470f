#include "chapter02_basic/exact/depth.h"

#include "chapter02_basic/exact/filter_terms.h"
#include "chapter02_basic/exact/rational.h"

#include <gmpxx.h>

#include <cfenv>
#include <cmath>
#include <limits>

// The bounds assume a binary type rounded to nearest, one rounding per operation.
static_assert(std::numeric_limits<long double>::radix == 2);
#if defined(__FAST_MATH__)
#error "the exact depth view's bounds need IEEE arithmetic: build without -ffast-math"
#endif

namespace cgfs {

using namespace filter_terms;

namespace {

// The filter's magnitudes (docs/exact.md): 0 or [2^-100, 2^100]; c 0 or at least 2^-304.
bool InRange(long double v) {
    const long double m = std::fabs(v);
    return m == 0 || (m >= 0x1p-100L && m <= 0x1p100L);
}

bool CInRange(long double c) {
    return c == 0 || std::fabs(c) >= 0x1p-304L;
}

// Whether long double arithmetic has the precision its type says: x87's precision control
// can be set to fewer bits (and a valgrind run computes x87 in double).
bool FullPrecision() {
    volatile long double one = 1, least = std::numeric_limits<long double>::epsilon();
    return one + least != one;
}

} // namespace

ExactDepth::ExactDepth(const ExactNumbers& numbers, int Cw, int Ch)
    : Vw_(NearestLongDouble(numbers.Vw)), Vh_(NearestLongDouble(numbers.Vh)),
      d_(NearestLongDouble(numbers.d)), Cw_(Cw), Ch_(Ch) {
    applies_ = std::numeric_limits<long double>::digits > std::numeric_limits<double>::digits &&
               FullPrecision() && std::fegetround() == FE_TONEAREST && Cw <= (1 << 15) &&
               Ch <= (1 << 15) && InRange(Vw_) && InRange(Vh_) && InRange(d_);
    // Each number is a leaf of depth 1, its nearest long double; r^2 of depth 2 as in the
    // filter, and c, the nearest long double of the exact c, within the filter's depth 2.
    for (const auto& [cx, cy, cz, r] : numbers.spheres) {
        Sphere s;
        s.cx = NearestLongDouble(cx), s.cy = NearestLongDouble(cy), s.cz = NearestLongDouble(cz);
        s.abs_cx = std::fabs(s.cx), s.abs_cy = std::fabs(s.cy), s.abs_cz = std::fabs(s.cz);
        const long double radius = NearestLongDouble(r);
        s.r2 = radius * radius;
        s.c = NearestLongDouble(cx * cx + cy * cy + cz * cz - r * r);
        s.abs_c = std::fabs(s.c);
        applies_ = applies_ && InRange(s.cx) && InRange(s.cy) && InRange(s.cz) && InRange(radius) &&
                   CInRange(s.c);
        spheres_.push_back(s);
    }
}

std::optional<DepthInterval<long double>> ExactDepth::Enclosure(int x, int y, int sphere,
                                                                int side) const {
    // E1..E3 in long double: D_x, D_y of depth 3, a of depth 9.
    Ray ray;
    ray.Dx = x * Vw_ / Cw_, ray.Dy = y * Vh_ / Ch_, ray.Dz = d_;
    ray.abs_Dx = std::fabs(ray.Dx), ray.abs_Dy = std::fabs(ray.Dy), ray.abs_Dz = std::fabs(ray.Dz);
    ray.a = (ray.Dx * ray.Dx + ray.Dy * ray.Dy) + ray.Dz * ray.Dz;
    const Sphere& f = spheres_[static_cast<std::size_t>(sphere)];
    // N within E_N (docs/exact.md, "Comparing roots"); 2 E_N covers rounding N +- 2 E_N.
    const Bounded<long double> N = NumeratorOf(f, ray, BetaOf(f, ray), side);
    const long double N_low = N.value - 2 * N.error, N_high = N.value + 2 * N.error;
    if (!(N_low > 0))
        return std::nullopt;
    // a within eps(9) a~; 4u more covers the three roundings of each end.
    constexpr long double u = Unit<long double>(), e = Eps<long double>(9);
    const long double low = N_low / (ray.a * (1 + e)) * (1 - 4 * u);
    const long double high = N_high / (ray.a * (1 - e)) * (1 + 4 * u);
    return DepthInterval<long double>{low, high};
}

std::optional<DepthInterval<double>> ExactDepth::Depth(int x, int y, int sphere, int side) const {
    const std::optional<DepthInterval<long double>> root = Enclosure(x, y, sphere, side);
    if (!root)
        return std::nullopt;
    // Rounding is monotone: the root's long double lies between low and high, and its double
    // between theirs.
    return DepthInterval<double>{static_cast<double>(root->low), static_cast<double>(root->high)};
}

} // namespace cgfs
