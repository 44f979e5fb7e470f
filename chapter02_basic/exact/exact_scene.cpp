#include "chapter02_basic/exact/exact_scene.h"

namespace cgfs {

ExactScene::ExactScene(const ExactNumbers& numbers, int Cw, int Ch) {
    if (!(sgn(numbers.d) > 0))
        throw std::invalid_argument("the exact image needs projection_plane_d > 0");
    if (Cw < 1 || Ch < 1)
        throw std::invalid_argument("canvas size must be at least 1 x 1");
    Vw_over_Cw_ = numbers.Vw / Cw;
    Vh_over_Ch_ = numbers.Vh / Ch;
    d_ = numbers.d;
    for (const std::array<mpq_class, 4>& sphere : numbers.spheres) {
        ExactSphere s{sphere[0], sphere[1], sphere[2], 0};
        const mpq_class& r = sphere[3];
        s.c = s.cx * s.cx + s.cy * s.cy + s.cz * s.cz - r * r;
        spheres_.push_back(std::move(s));
    }
}

ExactScene::ExactScene(const Scene& scene, int Cw, int Ch) : ExactScene(NumbersOf(scene), Cw, Ch) {}

ExactScene::Pixel ExactScene::PixelOf(int x, int y) const {
    // E1..E3 exactly; O = 0, so CO = -C and b = -2 <C, D> (beta = <C, D>).
    Pixel p{x * Vw_over_Cw_, y * Vh_over_Ch_, 0};
    p.a = p.Dx * p.Dx + p.Dy * p.Dy + d_ * d_;
    return p;
}

// Listing 2-4's loop body for one sphere: it replaces *chosen when strictly nearer.
void ExactScene::Consider(std::size_t i, const Pixel& p, int* chosen, ExactRoot* best) const {
    const ExactSphere& sphere = spheres_[i];
    const mpq_class beta = sphere.cx * p.Dx + sphere.cy * p.Dy + sphere.cz * d_;
    // f(1) = a - 2 beta + c, the quadratic at t_min: < 0 puts 1 between the roots.
    const int sf1 = sgn(p.a - 2 * beta + sphere.c);
    const int sbeta_a = sgn(beta - p.a); // the vertex beta / a against t_min
    mpq_class disc = beta * beta - p.a * sphere.c;
    // Listing 2-4's t_min <= t in rationals; exact/filter.cpp and exact/double_double_stage.cpp
    // decide it again with error bounds, kept equal by "exact: filtered equals unfiltered ...".
    int s = 0; // which root is this sphere's nearest with t >= 1
    if (sf1 < 0)
        s = +1;
    else if (sf1 == 0)
        s = sbeta_a >= 0 ? -1 : +1; // t = 1 is a root: t2 when beta >= a, else t1
    else if (sbeta_a > 0 && sgn(disc) >= 0)
        s = -1;
    if (s == 0)
        return;
    // TraceRay's strict <: a later sphere wins only when strictly nearer.
    if (*chosen >= 0 && SignPlusTwoSqrts(beta - best->beta, s, disc, -best->s, best->disc) >= 0)
        return;
    *chosen = static_cast<int>(i);
    best->beta = beta;
    best->disc = std::move(disc);
    best->s = s;
}

int ExactScene::Trace(int x, int y, ExactRoot* nearest) const {
    const Pixel p = PixelOf(x, y);
    int chosen = -1;
    ExactRoot best;
    for (std::size_t i = 0; i < spheres_.size(); ++i)
        Consider(i, p, &chosen, &best);
    if (nearest != nullptr && chosen >= 0) {
        best.a = p.a;
        *nearest = std::move(best);
    }
    return chosen;
}

bool ExactScene::RootOf(int x, int y, int sphere, ExactRoot* root) const {
    const Pixel p = PixelOf(x, y);
    int chosen = -1;
    ExactRoot best;
    Consider(static_cast<std::size_t>(sphere), p, &chosen, &best);
    if (chosen < 0)
        return false;
    best.a = p.a;
    *root = std::move(best);
    return true;
}

int ExactScene::Trace(int x, int y, const std::vector<Contender>& among) const {
    const Pixel p = PixelOf(x, y);
    int chosen = -1;
    ExactRoot best;
    for (const Contender& c : among)
        Consider(static_cast<std::size_t>(c.sphere), p, &chosen, &best);
    return chosen;
}

} // namespace cgfs
