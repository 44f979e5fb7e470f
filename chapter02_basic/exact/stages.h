#pragma once
// What the stages of the exact image (double filter, double-double, GMP) hand each other
// for one pixel: the spheres still in the running (docs/exact.md, "The staged decision").

#include "chapter02_basic/exact/double_double.h"

#include <limits>
#include <vector>

namespace cgfs {

// One sphere that may still be TraceRay's choice for the pixel. N = beta + s sqrt(disc) is
// t times a (docs/exact.md), in the stage's own scale: low <= N <= high, proven.
struct Contender {
    int sphere = 0; // index into the scene
    int s = 0;      // the root it offers, +1 (t1) or -1 (t2); 0 while some sign is undecided
    DoubleDouble low, high; // for s = 0, low bounds any root the sphere may offer, high = inf
};

// Which root a sphere offers, from the signs of f(1), beta - a and disc (docs/exact.md's table),
// each +1 or -1, or 0 where undecided: +1 (t1), -1 (t2), kNoOffer, or 0 when the undecided
// signs leave it open. Each sign is asked for only when it matters.
constexpr int kNoOffer = 2;
template <typename F1, typename BetaMinusA, typename Disc>
int OfferOf(F1&& sign_f1, BetaMinusA&& sign_beta_minus_a, Disc&& sign_disc) {
    const int sf1 = sign_f1();
    if (sf1 < 0)
        return +1; // t2 < 1 < t1
    const int sbeta_a = sf1 > 0 ? sign_beta_minus_a() : 0;
    if (sf1 > 0 && sbeta_a < 0)
        return kNoOffer; // both roots below 1
    const int sdisc = sign_disc();
    if (sdisc < 0)
        return kNoOffer; // no roots at all, whatever f(1)
    return sf1 > 0 && sbeta_a > 0 && sdisc > 0 ? -1 : 0;
}

// Drops every contender whose low is above some offered root's high: it is strictly farther
// than that root, so it can be neither the nearest nor an equally near earlier sphere.
inline void DropFarther(std::vector<Contender>& contenders) {
    DoubleDouble nearest_high{std::numeric_limits<double>::infinity(), 0};
    for (const Contender& c : contenders)
        if (c.s != 0 && Less(c.high, nearest_high))
            nearest_high = c.high;
    std::size_t kept = 0;
    for (const Contender& c : contenders)
        if (!Less(nearest_high, c.low))
            contenders[kept++] = c;
    contenders.resize(kept);
}

// The sphere when the contenders settle the pixel (-1 for none), else kUnsettled.
constexpr int kUnsettled = -2;
inline int SettledBy(const std::vector<Contender>& contenders) {
    if (contenders.empty())
        return -1;
    if (contenders.size() == 1 && contenders.front().s != 0)
        return contenders.front().sphere;
    return kUnsettled;
}

} // namespace cgfs
