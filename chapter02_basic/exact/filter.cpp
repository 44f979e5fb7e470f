#include "chapter02_basic/exact/filter.h"

#include "chapter02_basic/exact/filter_constants.h"
#include "chapter02_basic/exact/filter_terms.h"

#include <gmpxx.h>

#include <cfenv>
#include <cfloat>
#include <cmath>
#include <limits>

// The bound assumes IEEE binary64 rounded to nearest, one rounding per operation.
static_assert(std::numeric_limits<double>::is_iec559);
static_assert(FLT_EVAL_METHOD == 0, "double expressions must be evaluated in double");
#if defined(__FAST_MATH__)
#error "the exact image's filter needs IEEE arithmetic: build without -ffast-math"
#endif

namespace cgfs {

using namespace filter_bounds;
using namespace filter_terms;

namespace {

// Magnitudes the bound is proven for: 0 or [2^-100, 2^100] (docs/exact.md).
bool InRange(double v) {
    const double m = std::fabs(v);
    return m == 0 || (m >= 0x1p-100 && m <= 0x1p100);
}

// c, exact, is 0 or at least 2^-304 in magnitude, so that its double is normal and no
// product with it underflows (docs/exact.md, "No underflow, in double").
bool CInRange(const mpq_class& c) {
    return sgn(c) == 0 || abs(c) >= mpq_class(1, mpz_class(1) << 304);
}

} // namespace

bool ExactFilter::Applies(const Scene& scene, int Cw, int Ch) {
    return ExactFilter(scene, Cw, Ch).Applies();
}

ExactFilter::ExactFilter(const Scene& scene, int Cw, int Ch)
    : ExactFilter(scene, NumbersOf(scene), Cw, Ch) {}

ExactFilter::ExactFilter(const Scene& scene, const ExactNumbers& numbers, int Cw, int Ch)
    : Vw_(scene.Vw), Vh_(scene.Vh), d_(scene.d), Cw_(Cw), Ch_(Ch) {
    applies_ = std::fegetround() == FE_TONEAREST && Cw <= (1 << 15) && Ch <= (1 << 15) &&
               InRange(scene.Vw) && InRange(scene.Vh) && InRange(scene.d);
    for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
        const Sphere& s = scene.spheres[i];
        FilterSphere f;
        f.cx = s.center.x;
        f.cy = s.center.y;
        f.cz = s.center.z;
        f.abs_cx = std::fabs(f.cx);
        f.abs_cy = std::fabs(f.cy);
        f.abs_cz = std::fabs(f.cz);
        f.r2 = s.radius * s.radius;
        // c = <C, C> - r^2 once per sphere in rationals from the numbers as written,
        // truncated: within 2u of c, so a camera on or near the surface (c ~ 0) costs the
        // bound nothing.
        const auto& [cx, cy, cz, r] = numbers.spheres[i];
        const mpq_class c = cx * cx + cy * cy + cz * cz - r * r;
        f.c = c.get_d();
        f.abs_c = std::fabs(f.c);
        spheres_.push_back(f);
        applies_ = applies_ && InRange(s.center.x) && InRange(s.center.y) && InRange(s.center.z) &&
                   InRange(s.radius) && CInRange(c);
    }
}

ExactFilter::Ray ExactFilter::RayOf(int x, int y) const {
    // E1..E3 as the book computes them, D_x and D_y within gamma_3 of the exact ray, D_z
    // within u.
    Ray ray;
    ray.Dx = x * Vw_ / Cw_;
    ray.Dy = y * Vh_ / Ch_;
    ray.Dz = d_;
    ray.abs_Dx = std::fabs(ray.Dx);
    ray.abs_Dy = std::fabs(ray.Dy);
    ray.abs_Dz = std::fabs(ray.Dz);
    ray.a = (ray.Dx * ray.Dx + ray.Dy * ray.Dy) + ray.Dz * ray.Dz; // k = 9; its own magnitude
    return ray;
}

// The one pass keeps its own inline copy of the helpers' formulas: through them it ran about
// a fifth slower on Figure 2-10. Sift, for the pixels it leaves undecided, uses the helpers.
int ExactFilter::Trace(int x, int y, int* side) const {
    // E1..E3 as the book computes them, D_x and D_y within gamma_3 of the exact ray.
    const double Dx = x * Vw_ / Cw_, Dy = y * Vh_ / Ch_, Dz = d_;
    const double abs_Dx = std::fabs(Dx), abs_Dy = std::fabs(Dy), abs_Dz = std::fabs(Dz);
    const double a = (Dx * Dx + Dy * Dy) + Dz * Dz; // k = 9; its own magnitude

    // A sphere's nearest root t >= 1 as (beta + s sqrt(disc)) / a: ExactScene::Consider's
    // decision in floats with bounds, kept equal by "exact: filtered equals unfiltered ...".
    struct Candidate {
        int sphere;
        int s;
        double beta, abs_beta;
        double N, N_error; // N = beta + s sqrt(disc), computed when first compared
        bool have_N;
    };
    auto disc_of = [&](const FilterSphere& f) -> Bounded<double> {
        // disc = beta^2 - a c = a r^2 - |C x D|^2 (Lagrange's identity), k = 16.
        const double X = f.cy * Dz - f.cz * Dy, abs_X = f.abs_cy * abs_Dz + f.abs_cz * abs_Dy;
        const double Y = f.cz * Dx - f.cx * Dz, abs_Y = f.abs_cz * abs_Dx + f.abs_cx * abs_Dz;
        const double Z = f.cx * Dy - f.cy * Dx, abs_Z = f.abs_cx * abs_Dy + f.abs_cy * abs_Dx;
        const double ar2 = a * f.r2;
        const double cross2 = (X * X + Y * Y) + Z * Z;
        const double abs_cross2 = (abs_X * abs_X + abs_Y * abs_Y) + abs_Z * abs_Z;
        return {ar2 - cross2, eps(kDisc) * (ar2 + abs_cross2)};
    };
    auto compute_N = [&](Candidate& cand) {
        const Bounded<double> disc = disc_of(spheres_[static_cast<std::size_t>(cand.sphere)]);
        const double q = std::sqrt(std::fmax(disc.value, 0.0));
        // |sqrt(disc~) - sqrt(disc)| <= min(error / sqrt(disc~), sqrt(error)).
        const double sqrt_error = disc.value > disc.error ? disc.error / q : std::sqrt(disc.error);
        cand.N = cand.beta + cand.s * q;
        cand.N_error =
            (eps(kBeta) * cand.abs_beta + sqrt_error) + 3 * u * (std::fabs(cand.beta) + q);
        cand.have_N = true;
    };

    Candidate best{-1, 0, 0, 0, 0, 0, false};
    for (std::size_t i = 0; i < spheres_.size(); ++i) {
        const FilterSphere& f = spheres_[i];
        const double beta = (f.cx * Dx + f.cy * Dy) + f.cz * Dz; // k = 7
        const double abs_beta = (f.abs_cx * abs_Dx + f.abs_cy * abs_Dy) + f.abs_cz * abs_Dz;
        // f(1) = a - 2 beta + c, k = 11 (c is a leaf of depth 2).
        const int sf1 =
            CertainSign((a - 2 * beta) + f.c, eps(kF1) * ((a + 2 * abs_beta) + f.abs_c));
        if (sf1 == 0)
            return kUndecided;
        int s = +1; // f(1) < 0: t2 < 1 < t1
        if (sf1 > 0) {
            // Both roots on one side of t = 1: beyond it when the vertex beta / a is, k = 10.
            const int sbeta_a = CertainSign(beta - a, eps(kBetaMinusA) * (abs_beta + a));
            if (sbeta_a == 0)
                return kUndecided;
            if (sbeta_a < 0)
                continue;
            // disc = beta^2 - a c first (k = 16, cheap); Lagrange's form when that is too close.
            int sdisc = CertainSign(beta * beta - a * f.c,
                                    eps(kDisc) * (abs_beta * abs_beta + a * f.abs_c));
            if (sdisc == 0) {
                const Bounded<double> disc = disc_of(f);
                sdisc = CertainSign(disc.value, disc.error);
            }
            if (sdisc == 0)
                return kUndecided;
            if (sdisc < 0)
                continue;
            s = -1;
        }
        Candidate cand{static_cast<int>(i), s, beta, abs_beta, 0, 0, false};
        if (best.sphere >= 0) {
            if (!best.have_N)
                compute_N(best);
            compute_N(cand);
            // TraceRay's strict <: the later sphere must be certainly nearer.
            const double difference = cand.N - best.N;
            const double error = (cand.N_error + best.N_error) * K;
            if (difference > error)
                continue;
            if (!(difference < -error))
                return kUndecided;
        }
        best = cand;
    }
    if (side != nullptr)
        *side = best.s;
    return best.sphere;
}

void ExactFilter::SignsOf(int x, int y, std::vector<Signs>& signs) const {
    const Ray ray = RayOf(x, y);
    signs.clear();
    for (const FilterSphere& f : spheres_) {
        const Term<double> beta = BetaOf(f, ray);
        signs.push_back({SignDisc(f, ray, beta), SignBeta(beta), SignBetaMinusA(ray, beta),
                         SignF1(f, ray, beta)});
    }
}

void ExactFilter::Sift(int x, int y, std::vector<Contender>& contenders) const {
    const Ray ray = RayOf(x, y);
    contenders.clear();
    for (std::size_t i = 0; i < spheres_.size(); ++i) {
        const FilterSphere& f = spheres_[i];
        const Term<double> beta = BetaOf(f, ray);
        const int offer =
            OfferOf([&] { return SignF1(f, ray, beta); }, [&] { return SignBetaMinusA(ray, beta); },
                    [&] { return SignDisc(f, ray, beta); });
        if (offer == kNoOffer)
            continue;
        Contender c;
        c.sphere = static_cast<int>(i);
        c.s = offer;
        contenders.push_back(c);
    }
    if (SettledBy(contenders) != kUnsettled)
        return;
    for (Contender& c : contenders) {
        // [N~ - 2 E_N, N~ + 2 E_N] rounded holds N: E_N >= 3u |N~| covers both roundings.
        const FilterSphere& f = spheres_[static_cast<std::size_t>(c.sphere)];
        const Bounded<double> N = NumeratorOf(f, ray, BetaOf(f, ray), c.s != 0 ? c.s : -1);
        c.low = {N.value - 2 * N.error, 0};
        c.high = {c.s != 0 ? N.value + 2 * N.error : std::numeric_limits<double>::infinity(), 0};
    }
    DropFarther(contenders);
}

} // namespace cgfs
