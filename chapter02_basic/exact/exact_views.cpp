#include "chapter02_basic/exact/exact_views.h"

#include "chapter02_basic/exact/depth.h"
#include "chapter02_basic/exact/exact_scene.h"
#include "chapter02_basic/exact/filter.h"
#include "chapter02_basic/exact/rational.h"
#include "chapter02_basic/exact/staged_trace.h"

#include <gmpxx.h>

#include <algorithm>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

namespace cgfs {

namespace {

// E11 in rationals, for the ray D of one pixel: a t^2 - 2 beta t + c = 0 with
// CO = -C, so beta = <C, D>; disc = beta^2 - a c has the sign of E13's.
struct ExactQuadratic {
    mpq_class a, beta, disc, Dx, Dy;
};

// Table 2-1's region of the smaller root t1 = (beta - sqrt(disc)) / a of a sphere with
// disc >= 0, from the exact sign of c and the filter's signs: t1 < 0 when c < 0 or beta < 0,
// t1 < 1 when beta - a < 0 or f(1) < 0 (docs/views.md, "regions"); empty when a sign it needs
// is open.
std::optional<RootRegion> FilteredRegion(int c, const ExactFilter::Signs& f) {
    if (c < 0)
        return RootRegion::behind;
    if (f.beta == 0)
        return std::nullopt;
    if (f.beta < 0)
        return RootRegion::behind;
    if (f.beta_minus_a < 0)
        return RootRegion::before_plane;
    if (f.beta_minus_a == 0 || f.f1 == 0)
        return std::nullopt;
    return f.f1 < 0 ? RootRegion::before_plane : RootRegion::in_scene;
}

struct ExactSphere {
    mpq_class cx, cy, cz, c, r2;
};

} // namespace

struct ExactViewDecisions::Impl {
    Impl(const WrittenScene& written, int Cw, int Ch, ExactViewKind kind, bool filtered,
         int workers)
        // Repeated spheres left out, as the image leaves them: they never win a strict <.
        : numbers(NumbersWithoutRepeats(written, kept, &original)), filter(kept, numbers, Cw, Ch),
          Vw_over_Cw(numbers.Vw / Cw), Vh_over_Ch(numbers.Vh / Ch), d(numbers.d),
          signs(static_cast<std::size_t>(std::max(1, workers))) {
        if (kind == ExactViewKind::depth) { // the rationals' tracer and the root's bounds
            exact.emplace(numbers, Cw, Ch);
            depth.emplace(numbers, Cw, Ch);
            tracers.reserve(static_cast<std::size_t>(std::max(1, workers)));
            if (filtered)
                for (int w = 0; w < std::max(1, workers); ++w)
                    tracers.emplace_back(kept, numbers, Cw, Ch);
        }
        this->filtered = filtered && filter.Applies() && (!depth || depth->Applies());
        for (const auto& [cx, cy, cz, r] : numbers.spheres)
            spheres.push_back({cx, cy, cz, cx * cx + cy * cy + cz * cz - r * r, r * r});
    }

    // Each sphere's exact sign of disc, and what the view needs of it, in scene order: the
    // filter's signs where they are certain; the pixel's exact ray, made at the first sign the
    // filter leaves open, and sphere i's beta and disc on it, made once.
    template <typename Each> void ForEachSphere(int worker, int x, int y, Each&& each) const {
        std::vector<ExactFilter::Signs>& certain = signs[static_cast<std::size_t>(worker)];
        if (filtered)
            filter.SignsOf(x, y, certain);
        std::optional<ExactQuadratic> ray;
        std::size_t ray_sphere = spheres.size();
        const auto rational = [&](std::size_t i) -> const ExactQuadratic& {
            if (!ray) {
                const mpq_class Dx = x * Vw_over_Cw, Dy = y * Vh_over_Ch;
                ray = ExactQuadratic{Dx * Dx + Dy * Dy + d * d, 0, 0, Dx, Dy};
            }
            if (ray_sphere != i) {
                const ExactSphere& s = spheres[i];
                ray->beta = s.cx * ray->Dx + s.cy * ray->Dy + s.cz * d;
                ray->disc = ray->beta * ray->beta - ray->a * s.c;
                ray_sphere = i;
            }
            return *ray;
        };
        for (std::size_t i = 0; i < spheres.size(); ++i) {
            const ExactFilter::Signs* f = filtered ? &certain[i] : nullptr;
            const int sign = f != nullptr && f->disc != 0 ? f->disc : sgn(rational(i).disc);
            each(i, sign, f, rational);
        }
    }

    Scene kept;                // the scene's doubles without repeated spheres
    std::vector<int> original; // kept sphere i is sphere original[i] as written
    ExactNumbers numbers;
    std::optional<ExactScene> exact; // depth only
    ExactFilter filter;
    std::optional<ExactDepth> depth;
    mutable std::vector<ExactStagedTracer> tracers; // depth, filtered: each worker's own
    mpq_class Vw_over_Cw, Vh_over_Ch, d;
    std::vector<ExactSphere> spheres;
    bool filtered = false;
    mutable std::vector<std::vector<ExactFilter::Signs>> signs; // each worker's own
};

ExactViewDecisions::ExactViewDecisions(const WrittenScene& scene, int Cw, int Ch,
                                       ExactViewKind kind, bool filtered, int workers)
    : impl_(std::make_unique<Impl>(scene, Cw, Ch, kind, filtered, workers)) {}

ExactViewDecisions::~ExactViewDecisions() = default;

DiscriminantFacts ExactViewDecisions::Discriminant(int worker, int x, int y) const {
    DiscriminantFacts facts;
    mpq_class chosen_beta, chosen_v; // |beta| and disc / a of the chosen sphere
    impl_->ForEachSphere(worker, x, y, [&](std::size_t i, int sign, auto*, auto& rational) {
        facts.tangent = facts.tangent || sign == 0;
        if (sign < 0)
            return;
        const ExactQuadratic& q = rational(i);
        if (facts.chosen < 0 || abs(q.beta) < chosen_beta) {
            facts.chosen = static_cast<int>(i);
            chosen_beta = abs(q.beta);
            chosen_v = q.disc / q.a;
        }
    });
    if (facts.chosen >= 0 && !facts.tangent) {
        // floor(256 disc / (a r^2)), at most 255, in integers (v > 0: truncation is floor).
        const mpq_class v =
            256 * chosen_v / impl_->spheres[static_cast<std::size_t>(facts.chosen)].r2;
        const mpz_class floor = v.get_num() / v.get_den();
        facts.level = floor < 255 ? static_cast<int>(floor.get_si()) : 255;
    }
    if (facts.chosen >= 0)
        facts.chosen = impl_->original[static_cast<std::size_t>(facts.chosen)];
    return facts;
}

RootRegion ExactViewDecisions::SmallestRoot(int worker, int x, int y) const {
    RootRegion smallest = RootRegion::none;
    impl_->ForEachSphere(
        worker, x, y, [&](std::size_t i, int sign, const ExactFilter::Signs* f, auto& rational) {
            if (sign < 0)
                return;
            std::optional<RootRegion> region =
                f != nullptr ? FilteredRegion(sgn(impl_->spheres[i].c), *f) : std::nullopt;
            if (!region) {
                const ExactQuadratic& q = rational(i);
                region = SignPlusSqrt(q.beta, -1, q.disc) < 0         ? RootRegion::behind
                         : SignPlusSqrt(q.beta - q.a, -1, q.disc) < 0 ? RootRegion::before_plane
                                                                      : RootRegion::in_scene;
            }
            smallest = smallest == RootRegion::none ? *region : std::min(smallest, *region);
        });
    return smallest;
}

namespace {

// closest_t of a sphere known to be TraceRay's, rounded to a long double, then to a double.
double RoundedRoot(const ExactScene& exact, int x, int y, int sphere) {
    ExactRoot root;
    if (!exact.RootOf(x, y, sphere, &root))
        throw std::logic_error("the chosen sphere offers no root");
    return static_cast<double>(RoundToLongDouble(root));
}

} // namespace

double ExactViewDecisions::Depth(int worker, int x, int y) const {
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (!impl_->tracers.empty()) {
        const int sphere = impl_->tracers[static_cast<std::size_t>(worker)].Trace(x, y);
        return sphere < 0 ? inf : RoundedRoot(*impl_->exact, x, y, sphere);
    }
    ExactRoot root;
    if (impl_->exact->Trace(x, y, &root) < 0)
        return inf;
    return static_cast<double>(RoundToLongDouble(root));
}

std::pair<double, double> ExactViewDecisions::DepthBounds(int worker, int x, int y) const {
    // The filter's sphere and the long double root where they are certain.
    if (impl_->filtered && impl_->depth) {
        int side = 0;
        const int sphere = impl_->filter.Trace(x, y, &side);
        if (sphere == -1)
            return {std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity()};
        if (sphere >= 0) {
            if (const std::optional<DepthInterval<double>> b =
                    impl_->depth->Depth(x, y, sphere, side))
                return {b->low, b->high};
            const double t = RoundedRoot(*impl_->exact, x, y, sphere);
            return {t, t};
        }
    }
    const double t = Depth(worker, x, y);
    return {t, t};
}

void CheckExactScene(const WrittenScene& scene) {
    (void)NumbersOf(scene);
}

} // namespace cgfs
