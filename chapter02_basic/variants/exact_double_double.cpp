#include "exact_double_double.h"

#include <gmpxx.h>

#include <cmath>
#include <limits>

namespace cgfs {

namespace {

constexpr double u = 0x1p-53;   // unit roundoff of double, round to nearest
constexpr double u2 = 0x1p-100; // 4 u_o: each double-double operation is within u_o = 2^-102

// (k + 1) u2 T~ bounds gamma_k(u_o) T, T~ computed in double from high parts (T~ >= T / 2).
constexpr double eps2(int k) {
    return (k + 1) * u2;
}

// A double-double value and T, the same tree on absolute values (docs/exact.md's lemma).
struct Term {
    DoubleDouble value;
    double T;
};

// The sign of v when |v - exact| <= error: |v.hi| > 2 error gives |v| >= |v.hi| (1 - u) > error.
int CertainSign(DoubleDouble v, double error) {
    if (v.hi > 2 * error)
        return 1;
    if (v.hi < -2 * error)
        return -1;
    return 0;
}

} // namespace

ExactDoubleDouble::ExactDoubleDouble(const Scene& scene, int Cw, int Ch)
    : Vw_(scene.Vw), Vh_(scene.Vh), d_(scene.d), Cw_(Cw), Ch_(Ch) {
    for (const Sphere& s : scene.spheres) {
        Sphere2 f;
        f.cx = s.center.x;
        f.cy = s.center.y;
        f.cz = s.center.z;
        f.abs_cx = std::fabs(f.cx);
        f.abs_cy = std::fabs(f.cy);
        f.abs_cz = std::fabs(f.cz);
        f.r2 = TwoProd(s.radius, s.radius);
        // c in rationals, truncated twice (each within 2^-52 of what is left), then normalized.
        const mpq_class cx(f.cx), cy(f.cy), cz(f.cz), r(s.radius);
        const mpq_class c = cx * cx + cy * cy + cz * cz - r * r;
        const double hi = c.get_d();
        f.c = FastTwoSum(hi, mpq_class(c - hi).get_d());
        f.abs_c = std::fabs(f.c.hi);
        spheres_.push_back(f);
    }
}

ExactDoubleDouble::Ray ExactDoubleDouble::RayOf(int x, int y) const {
    // K D = (x Ch Vw, y Cw Vh, Cw Ch d): integers below 2^30 times doubles, exact pairs.
    Ray ray;
    ray.K = static_cast<double>(Cw_) * Ch_;
    ray.twice_K = 2 * ray.K;
    ray.Dx = TwoProd(static_cast<double>(static_cast<long>(x) * Ch_), Vw_);
    ray.Dy = TwoProd(static_cast<double>(static_cast<long>(y) * Cw_), Vh_);
    ray.Dz = TwoProd(ray.K, d_);
    ray.abs_Dx = std::fabs(ray.Dx.hi);
    ray.abs_Dy = std::fabs(ray.Dy.hi);
    ray.abs_Dz = std::fabs(ray.Dz.hi);
    ray.a = Add(Add(Mul(ray.Dx, ray.Dx), Mul(ray.Dy, ray.Dy)), Mul(ray.Dz, ray.Dz)); // k = 3
    ray.K2 = TwoProd(ray.K, ray.K);
    return ray;
}

namespace {

// beta = <C, K D>, k = 3.
template <typename Sphere, typename Ray> Term BetaOf(const Sphere& f, const Ray& ray) {
    return {Add(Add(Mul(ray.Dx, f.cx), Mul(ray.Dy, f.cy)), Mul(ray.Dz, f.cz)),
            (f.abs_cx * ray.abs_Dx + f.abs_cy * ray.abs_Dy) + f.abs_cz * ray.abs_Dz};
}

// disc = beta^2 - a c, k = 8.
template <typename Sphere, typename Ray>
Term FirstDisc(const Sphere& f, const Ray& ray, const Term& beta) {
    return {Sub(Mul(beta.value, beta.value), Mul(ray.a, f.c)),
            beta.T * beta.T + ray.a.hi * f.abs_c};
}

// disc = a r^2 - |C x D|^2 (Lagrange's identity), k = 8.
template <typename Sphere, typename Ray> Term LagrangeDisc(const Sphere& f, const Ray& ray) {
    const DoubleDouble X = Sub(Mul(ray.Dz, f.cy), Mul(ray.Dy, f.cz));
    const DoubleDouble Y = Sub(Mul(ray.Dx, f.cz), Mul(ray.Dz, f.cx));
    const DoubleDouble Z = Sub(Mul(ray.Dy, f.cx), Mul(ray.Dx, f.cy));
    const double TX = f.abs_cy * ray.abs_Dz + f.abs_cz * ray.abs_Dy;
    const double TY = f.abs_cz * ray.abs_Dx + f.abs_cx * ray.abs_Dz;
    const double TZ = f.abs_cx * ray.abs_Dy + f.abs_cy * ray.abs_Dx;
    const DoubleDouble cross2 = Add(Add(Mul(X, X), Mul(Y, Y)), Mul(Z, Z));
    return {Sub(Mul(ray.a, f.r2), cross2), ray.a.hi * f.r2.hi + ((TX * TX + TY * TY) + TZ * TZ)};
}

// T of Lagrange's form without computing it: the cheaper test of which form bounds better.
template <typename Sphere, typename Ray> double LagrangeT(const Sphere& f, const Ray& ray) {
    const double TX = f.abs_cy * ray.abs_Dz + f.abs_cz * ray.abs_Dy;
    const double TY = f.abs_cz * ray.abs_Dx + f.abs_cx * ray.abs_Dz;
    const double TZ = f.abs_cx * ray.abs_Dy + f.abs_cy * ray.abs_Dx;
    return ray.a.hi * f.r2.hi + ((TX * TX + TY * TY) + TZ * TZ);
}

} // namespace

int ExactDoubleDouble::Offer(const Sphere2& f, const Ray& ray) const {
    const Term beta = BetaOf(f, ray);
    return OfferOf(
        [&] { // K^2 f(1) = a - 2K beta + K^2 c, k = 6 (c is a leaf of depth 1)
            const DoubleDouble f1 = Add(Sub(ray.a, Mul(beta.value, ray.twice_K)), Mul(ray.K2, f.c));
            return CertainSign(f1,
                               eps2(6) * ((ray.a.hi + ray.twice_K * beta.T) + ray.K2.hi * f.abs_c));
        },
        [&] { // K^2 (beta - a) = K beta - a, k = 5
            return CertainSign(Sub(Mul(beta.value, ray.K), ray.a),
                               eps2(5) * (ray.K * beta.T + ray.a.hi));
        },
        [&] { // K^2 disc, the first form, then Lagrange's
            const Term first = FirstDisc(f, ray, beta);
            const int sign = CertainSign(first.value, eps2(8) * first.T);
            if (sign != 0)
                return sign;
            const Term lagrange = LagrangeDisc(f, ray);
            return CertainSign(lagrange.value, eps2(8) * lagrange.T);
        });
}

void ExactDoubleDouble::Bound(const Sphere2& f, const Ray& ray, Contender& c) const {
    const int s = c.s != 0 ? c.s : -1; // for an undecided sphere, its nearer root bounds both
    const Term beta = BetaOf(f, ray);
    const double beta_error = eps2(3) * beta.T;
    const Term disc = LagrangeT(f, ray) < beta.T * beta.T + ray.a.hi * f.abs_c
                          ? LagrangeDisc(f, ray)
                          : FirstDisc(f, ray, beta);
    const double disc_error = eps2(8) * disc.T;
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
        const double residual =
            (((disc_error + u * (std::fabs(disc.value.lo) + std::fabs(P.lo))) +
              2.001 * u * std::fabs(R)) +
             delta * delta) +
            0x1p-1000; // covers delta * delta, the one product that may underflow
        sqrt_error = residual / q0 * (1 + 0x1p-40);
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
