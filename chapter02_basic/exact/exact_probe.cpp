#include "chapter02_basic/exact/exact_probe.h"

#include "chapter02_basic/exact/exact_scene.h"
#include "chapter02_basic/exact/rational.h"
#include "chapter02_basic/exact/render_exact.h"
#include "common/canvas.h"

#include <gmpxx.h>

#include <cstdlib>
#include <limits>
#include <optional>

namespace cgfs {

namespace {

using cgfs::Num; // the report's, beside this file's own

std::string Num(const mpq_class& q) {
    return q.get_str();
}

std::string Num(const mpq_class& x, const mpq_class& y, const mpq_class& z) {
    return Triple(Num(x), Num(y), Num(z));
}

// A scene number as the exact image takes it: as its double where that is its value, else
// as the rational the decimal writes (0.3 is 3/10).
std::string Written(const mpq_class& q, double v) {
    return q == v ? Num(v) : Num(q);
}

// A root below t_min, where RoundToLongDouble does not apply: 256-bit floats
// through the cancellation-free pair q/a, c/q, then the C library's rounding.
long double ApproximateRoot(const mpq_class& a, const mpq_class& b, const mpq_class& c,
                            const mpq_class& discriminant, bool plus) {
    const mp_bitcnt_t bits = 256;
    const mpf_class sqrt_disc(sqrt(mpf_class(discriminant, bits)), bits);
    const mpf_class minus_b(-b, bits);
    mpf_class q(sgn(b) < 0 ? mpf_class(minus_b + sqrt_disc, bits)
                           : mpf_class(minus_b - sqrt_disc, bits),
                bits);
    q /= 2;
    if (sgn(q) == 0)
        return 0;
    // q/a is the root with the sign of -b's side; c/q the other.
    const bool q_over_a = plus == (sgn(b) < 0);
    const mpf_class t = q_over_a ? mpf_class(q / mpf_class(a, bits), bits)
                                 : mpf_class(mpf_class(c, bits) / q, bits);
    mp_exp_t exponent = 0;
    std::string digits = t.get_str(exponent, 10, 40);
    const bool negative = !digits.empty() && digits[0] == '-';
    if (negative)
        digits.erase(0, 1);
    const std::string text = std::string(negative ? "-" : "") + "0." + digits + "e" +
                             std::to_string(static_cast<long>(exponent));
    return std::strtold(text.c_str(), nullptr);
}

} // namespace

ProbeReport ExactReport(const WrittenScene& written, int Cw, int Ch, int x, int y) {
    const Scene& scene = written.scene;
    const ExactTrace trace = TraceRayExact(written, Cw, Ch, x, y);
    const ExactNumbers numbers = NumbersOf(written);
    // Listing 2-3's and 2-5's lines in rationals, copied: "probe: exact V, a, b, c" checks them.
    const mpq_class Vx = mpq_class(x) * numbers.Vw / Cw;
    const mpq_class Vy = mpq_class(y) * numbers.Vh / Ch;
    const mpq_class Vz = numbers.d;
    const long double inf = std::numeric_limits<long double>::infinity();
    ProbeReport r;
    r.variant = "exact";
    r.Cw = Cw, r.Ch = Ch, r.Cx = x, r.Cy = y, r.Sx = ScreenX(Cw, x), r.Sy = ScreenY(Ch, y);
    r.Vw = Written(numbers.Vw, scene.Vw), r.Vh = Written(numbers.Vh, scene.Vh);
    r.d = Written(numbers.d, scene.d);
    r.O = "(0, 0, 0)";
    r.Vx = Num(Vx), r.Vy = Num(Vy), r.Vz = Num(Vz);
    r.D = Num(Vx, Vy, Vz);
    r.t_min = "1", r.t_max = "inf";
    r.discriminant_name = "discriminant = b^2 - 4ac";
    const mpq_class a = Vx * Vx + Vy * Vy + Vz * Vz;
    // Listing 2-4's choice copied in rationals: "its decisions make RenderExact's image" checks it.
    std::optional<ExactRoot> closest;
    for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
        const Sphere& sphere = scene.spheres[i];
        const auto& [Cx, Cy, Cz, radius] = numbers.spheres[i];
        const mpq_class COx = -Cx, COy = -Cy, COz = -Cz;
        const mpq_class b = 2 * (COx * Vx + COy * Vy + COz * Vz);
        const mpq_class c = COx * COx + COy * COy + COz * COz - radius * radius;
        const mpq_class discriminant = b * b - 4 * a * c;
        SphereReport& out = r.spheres.emplace_back();
        out.center = Triple(Written(Cx, sphere.center.x), Written(Cy, sphere.center.y),
                            Written(Cz, sphere.center.z));
        out.radius = Written(radius, sphere.radius);
        out.color = Num(sphere.color);
        out.CO = Num(COx, COy, COz);
        out.a = Num(a), out.b = Num(b), out.c = Num(c);
        out.discriminant = Num(discriminant);
        const int sign = sgn(discriminant);
        out.count = sign < 0    ? "none, the ray misses"
                    : sign == 0 ? "one double root, tangent"
                                : "two";
        if (sign < 0)
            continue;
        // Which roots are >= t_min = 1: the exact image's own decision, for this sphere alone.
        // Built from the viewport and this sphere only: copying every sphere for each
        // one would make the probe of a 10,000-sphere scene quadratic.
        ExactNumbers alone{numbers.Vw, numbers.Vh, numbers.d, {numbers.spheres[i]}};
        ExactRoot nearest;
        const bool hit = ExactScene(alone, Cw, Ch).Trace(x, y, &nearest) == 0;
        const mpq_class beta = -b / 2, quarter = discriminant / 4;
        for (const int s : {+1, -1}) {
            const bool in_range = hit && (s > 0 || nearest.s < 0); // t2 <= t1
            const ExactRoot root{a, beta, quarter, s};
            // t < closest_t, decided as ExactScene::Trace decides it.
            const bool closer =
                in_range && (!closest || SignPlusTwoSqrts(beta - closest->beta, s, quarter,
                                                          -closest->s, closest->disc) < 0);
            if (closer)
                closest = root;
            // t = (beta + s sqrt(disc/4)) / a with a > 0: the signs of t and t - 1, exactly.
            out.roots.push_back(
                {s > 0 ? "t1, rounded" : "t2, rounded",
                 Num(in_range ? RoundToLongDouble(root)
                              : ApproximateRoot(a, b, c, discriminant, s > 0)),
                 TableRegion(SignPlusSqrt(beta, s, quarter), SignPlusSqrt(beta - a, s, quarter)),
                 InRange(in_range, closer, false)});
        }
    }
    r.closest_sphere = trace.sphere;
    r.closest_t_name = "closest_t, rounded";
    r.closest_t = Num(trace.sphere < 0 ? inf : trace.t);
    r.color = trace.color;
    return r;
}

} // namespace cgfs
