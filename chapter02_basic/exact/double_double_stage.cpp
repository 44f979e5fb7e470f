#include "chapter02_basic/exact/double_double_stage.h"

#include <gmpxx.h>

#include <cmath>
#include <limits>

namespace cgfs {

namespace {

constexpr double u = 0x1p-53;   // unit roundoff of double, round to nearest
constexpr double u2 = 0x1p-100; // 4 u_o: each double-double operation is within u_o = 2^-102

// (k + 1) u2 M~ bounds gamma_k(u_o) M, M~ computed in double from high parts (M~ >= M / 2).
constexpr double eps2(int k) {
    return (k + 1) * u2;
}

// A double-double value and M, the same tree on the leaves' absolute values (docs/exact.md's
// lemma).
struct Term {
    DoubleDouble value;
    double M;
};

// The sign of v when |v - exact| <= error: |v.hi| > 2 error gives |v| >= |v.hi| (1 - u) > error.
int CertainSign(DoubleDouble v, double error) {
    if (v.hi > 2 * error)
        return 1;
    if (v.hi < -2 * error)
        return -1;
    return 0;
}

// The depths k of the lemma in u_o (docs/exact.md, "The staged decision"): each number a leaf
// of depth 1, the scaled ray's components of depth 2.
constexpr int kBeta = 6, kF1 = 9, kBetaMinusA = 8, kDisc = 14; // and a: 7

// q as hi + lo: hi given (q's nearest double, or q toward 0), lo = q - hi cut toward 0 to
// a multiple of 2^(e - 105), where 2^e <= |hi| < 2^(e+1). Within 2^-105 |hi| of q, and on
// that grid, which keeps every product of the stage normal (docs/exact.md).
DoubleDouble OnGrid(const mpq_class& q, double hi) {
    if (hi == 0)
        return {0, 0};
    int e = 0;
    std::frexp(hi, &e); // |hi| in [2^(e-1), 2^e): the grid is 2^(e - 106)
    const long shift = 106 - e;
    mpq_class rest = q - hi;
    if (shift >= 0)
        mpq_mul_2exp(rest.get_mpq_t(), rest.get_mpq_t(), static_cast<mp_bitcnt_t>(shift));
    else
        mpq_div_2exp(rest.get_mpq_t(), rest.get_mpq_t(), static_cast<mp_bitcnt_t>(-shift));
    const mpz_class steps(rest); // toward 0; at most 2^53, so a double holds it exactly
    return FastTwoSum(hi, std::ldexp(steps.get_d(), static_cast<int>(-shift)));
}

} // namespace

ExactDoubleDouble::ExactDoubleDouble(const Scene& scene, int Cw, int Ch)
    : ExactDoubleDouble(scene, NumbersOf(scene), Cw, Ch) {}

ExactDoubleDouble::ExactDoubleDouble(const Scene& scene, const ExactNumbers& numbers, int Cw,
                                     int Ch)
    : Vw_(OnGrid(numbers.Vw, scene.Vw)), Vh_(OnGrid(numbers.Vh, scene.Vh)),
      d_(OnGrid(numbers.d, scene.d)), Cw_(Cw), Ch_(Ch) {
    for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
        const Sphere& s = scene.spheres[i];
        const auto& [cx, cy, cz, r] = numbers.spheres[i];
        Sphere2 f;
        f.cx = OnGrid(cx, s.center.x);
        f.cy = OnGrid(cy, s.center.y);
        f.cz = OnGrid(cz, s.center.z);
        f.abs_cx = std::fabs(f.cx.hi);
        f.abs_cy = std::fabs(f.cy.hi);
        f.abs_cz = std::fabs(f.cz.hi);
        const mpq_class c = cx * cx + cy * cy + cz * cz - r * r, r2 = r * r;
        f.c = OnGrid(c, c.get_d());
        f.r2 = OnGrid(r2, r2.get_d());
        f.abs_c = std::fabs(f.c.hi);
        spheres_.push_back(f);
    }
}

ExactDoubleDouble::Ray ExactDoubleDouble::RayOf(int x, int y) const {
    // K D = (x Ch Vw, y Cw Vh, Cw Ch d): integers below 2^30 times pairs, k = 2.
    Ray ray;
    ray.K = static_cast<double>(Cw_) * Ch_;
    ray.twice_K = 2 * ray.K;
    ray.Dx = Mul(Vw_, static_cast<double>(static_cast<long>(x) * Ch_));
    ray.Dy = Mul(Vh_, static_cast<double>(static_cast<long>(y) * Cw_));
    ray.Dz = Mul(d_, ray.K);
    ray.abs_Dx = std::fabs(ray.Dx.hi);
    ray.abs_Dy = std::fabs(ray.Dy.hi);
    ray.abs_Dz = std::fabs(ray.Dz.hi);
    ray.a = Add(Add(Mul(ray.Dx, ray.Dx), Mul(ray.Dy, ray.Dy)), Mul(ray.Dz, ray.Dz)); // k = 7
    ray.K2 = TwoProd(ray.K, ray.K);
    return ray;
}

namespace {

// beta = <C, K D>, k = 6.
template <typename Sphere, typename Ray> Term BetaOf(const Sphere& f, const Ray& ray) {
    return {Add(Add(Mul(ray.Dx, f.cx), Mul(ray.Dy, f.cy)), Mul(ray.Dz, f.cz)),
            (f.abs_cx * ray.abs_Dx + f.abs_cy * ray.abs_Dy) + f.abs_cz * ray.abs_Dz};
}

// disc = beta^2 - a c, k = 14.
template <typename Sphere, typename Ray>
Term FirstDisc(const Sphere& f, const Ray& ray, const Term& beta) {
    return {Sub(Mul(beta.value, beta.value), Mul(ray.a, f.c)),
            beta.M * beta.M + ray.a.hi * f.abs_c};
}

// disc = a r^2 - |C x D|^2 (Lagrange's identity), k = 14.
template <typename Sphere, typename Ray> Term LagrangeDisc(const Sphere& f, const Ray& ray) {
    const DoubleDouble X = Sub(Mul(ray.Dz, f.cy), Mul(ray.Dy, f.cz));
    const DoubleDouble Y = Sub(Mul(ray.Dx, f.cz), Mul(ray.Dz, f.cx));
    const DoubleDouble Z = Sub(Mul(ray.Dy, f.cx), Mul(ray.Dx, f.cy));
    const double MX = f.abs_cy * ray.abs_Dz + f.abs_cz * ray.abs_Dy;
    const double MY = f.abs_cz * ray.abs_Dx + f.abs_cx * ray.abs_Dz;
    const double MZ = f.abs_cx * ray.abs_Dy + f.abs_cy * ray.abs_Dx;
    const DoubleDouble cross2 = Add(Add(Mul(X, X), Mul(Y, Y)), Mul(Z, Z));
    return {Sub(Mul(ray.a, f.r2), cross2), ray.a.hi * f.r2.hi + ((MX * MX + MY * MY) + MZ * MZ)};
}

// M of Lagrange's form without computing it: the cheaper test of which form bounds better.
template <typename Sphere, typename Ray> double LagrangeT(const Sphere& f, const Ray& ray) {
    const double MX = f.abs_cy * ray.abs_Dz + f.abs_cz * ray.abs_Dy;
    const double MY = f.abs_cz * ray.abs_Dx + f.abs_cx * ray.abs_Dz;
    const double MZ = f.abs_cx * ray.abs_Dy + f.abs_cy * ray.abs_Dx;
    return ray.a.hi * f.r2.hi + ((MX * MX + MY * MY) + MZ * MZ);
}

} // namespace

int ExactDoubleDouble::Offer(const Sphere2& f, const Ray& ray) const {
    const Term beta = BetaOf(f, ray);
    return OfferOf(
        [&] { // K^2 f(1) = a - 2K beta + K^2 c, k = 9 (c is a leaf of depth 1)
            const DoubleDouble f1 = Add(Sub(ray.a, Mul(beta.value, ray.twice_K)), Mul(ray.K2, f.c));
            return CertainSign(f1, eps2(kF1) *
                                       ((ray.a.hi + ray.twice_K * beta.M) + ray.K2.hi * f.abs_c));
        },
        [&] { // K^2 (beta - a) = K beta - a, k = 8
            return CertainSign(Sub(Mul(beta.value, ray.K), ray.a),
                               eps2(kBetaMinusA) * (ray.K * beta.M + ray.a.hi));
        },
        [&] { // K^2 disc, the first form, then Lagrange's
            const Term first = FirstDisc(f, ray, beta);
            const int sign = CertainSign(first.value, eps2(kDisc) * first.M);
            if (sign != 0)
                return sign;
            const Term lagrange = LagrangeDisc(f, ray);
            return CertainSign(lagrange.value, eps2(kDisc) * lagrange.M);
        });
}

void ExactDoubleDouble::Bound(const Sphere2& f, const Ray& ray, Contender& c) const {
    const int s = c.s != 0 ? c.s : -1; // for an undecided sphere, its nearer root bounds both
    const Term beta = BetaOf(f, ray);
    const double beta_error = eps2(kBeta) * beta.M;
    const Term disc = LagrangeT(f, ray) < beta.M * beta.M + ray.a.hi * f.abs_c
                          ? LagrangeDisc(f, ray)
                          : FirstDisc(f, ray, beta);
    const double disc_error = eps2(kDisc) * disc.M;
    const double Xh = disc.value.hi;
    DoubleDouble N = beta.value;
    double q0 = 0, sqrt_error;
    if (!(Xh > 2 * disc_error)) {
        sqrt_error = std::sqrt(4 * disc_error); // disc <= 3 disc_error: sqrt(disc) in [0, S]
    } else {
        // q = q0 + delta, one Newton step from q0 = sqrt(Xh); |sqrt(disc) - q| <= |disc - q^2| / q.
        q0 = std::sqrt(Xh);
        const DoubleDouble P = TwoProd(q0, q0);
        const double R = (Xh - P.hi) + (disc.value.lo - P.lo); // Xh - P.hi is exact (Sterbenz)
        const double delta = R / (2 * q0);
        const double residual = (((disc_error + u * (std::fabs(disc.value.lo) + std::fabs(P.lo))) +
                                  2.001 * u * std::fabs(R)) +
                                 delta * delta) +
                                0x1p-1000; // covers delta * delta's rounding, should it underflow
        // 2^-1000 also covers delta and the quotient, the two that may underflow.
        sqrt_error = residual / q0 * (1 + 0x1p-40) + 0x1p-1000;
        const DoubleDouble q = FastTwoSum(q0, delta);
        N = Add(beta.value, s > 0 ? q : Neg(q));
    }
    // |N~ - N| <= beta_error + sqrt_error + u_o (|beta| + q); u2 = 4 u_o also covers the two
    // roundings of N~ -+ G, and 1 + 2^-40 those of G's own operations.
    const double G =
        ((beta_error + sqrt_error) + u2 * (std::fabs(beta.value.hi) + q0)) * (1 + 0x1p-40);
    c.low = Sub(N, {G, 0});
    c.high = c.s != 0 ? Add(N, {G, 0}) : DoubleDouble{std::numeric_limits<double>::infinity(), 0};
}

void ExactDoubleDouble::Refine(int x, int y, std::vector<Contender>& contenders) const {
    const Ray ray = RayOf(x, y);
    std::size_t kept = 0;
    for (Contender c : contenders) {
        const Sphere2& f = spheres_[static_cast<std::size_t>(c.sphere)];
        if (c.s == 0) {
            const int offer = Offer(f, ray);
            if (offer == kNoOffer)
                continue;
            c.s = offer;
        }
        contenders[kept++] = c;
    }
    contenders.resize(kept);
    if (SettledBy(contenders) != kUnsettled)
        return;
    for (Contender& c : contenders)
        Bound(spheres_[static_cast<std::size_t>(c.sphere)], ray, c);
    DropFarther(contenders);
}

} // namespace cgfs
