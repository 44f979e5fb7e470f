#include "chapter02_basic/variants/probe.h"

#include "chapter02_basic/exact/rational.h"
#include "chapter02_basic/exact/render_exact.h"

#include <gmpxx.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <optional>
#include <ostream>
#include <stdexcept>

namespace cgfs {

namespace {

// The digits that round-trip each type, whatever its width (max_digits10: 9 for float,
// 17 for double, 21 for x87's long double, 36 for a 128-bit quad).
template <typename T> std::string RoundTrip(T v) {
    char s[96];
    std::snprintf(s, sizeof s, "%.*Lg", std::numeric_limits<T>::max_digits10,
                  static_cast<long double>(v));
    return s;
}
std::string Num(float v) {
    return RoundTrip(v);
}
std::string Num(double v) {
    return RoundTrip(v);
}
std::string Num(long double v) {
    return RoundTrip(v);
}

// "(x, y, z)", appended piece by piece (GCC 12 warns falsely on "(" + string).
std::string Triple(const std::string& x, const std::string& y, const std::string& z) {
    std::string s = "(";
    s.append(x).append(", ").append(y).append(", ").append(z).append(")");
    return s;
}

template <typename T> std::string Num(const Vec3<T>& v) {
    return Triple(Num(v.x), Num(v.y), Num(v.z));
}

std::string Num(Color c) {
    return Triple(std::to_string(c.r), std::to_string(c.g), std::to_string(c.b));
}

// Listing 2-4's test of one root: a bare "yes" only when it became closest_t, else why it did not.
std::string InRange(bool in_range, bool closer, bool infinite) {
    if (!in_range)
        return "no";
    if (closer)
        return "yes";
    return infinite ? "yes, but inf is never < closest_t: no hit" : "yes, but not < closest_t";
}

// Table 2-1's region of a root in the book's words, from the signs of t and of t - 1.
// The table puts t = 1 between the camera and the plane; Listing 2-4's t_min keeps it.
std::string TableRegion(int sign_t, int sign_t_minus_1) {
    if (sign_t < 0)
        return "t < 0: behind the camera";
    if (sign_t_minus_1 < 0)
        return "0 <= t <= 1: between the camera and the projection plane";
    if (sign_t_minus_1 == 0)
        return "t = 1: on the projection plane (0 <= t <= 1; t_min = 1 keeps it)";
    return "t > 1: in front of the projection plane";
}

template <typename T> std::string TableRegion(T t) {
    if (!(t < std::numeric_limits<T>::infinity()))
        return "none: the line misses";
    return TableRegion(t < 0 ? -1 : 1, (t > 1) - (t < 1));
}

constexpr std::size_t kNameWidth = 36;

// One named value a line, the values in one column.
void Line(std::ostream& out, const std::string& name, const std::string& value) {
    out << name;
    for (std::size_t i = name.size(); i < kNameWidth; ++i)
        out << ' ';
    out << value << '\n';
}

template <typename T>
void PrintPixelProbe(std::ostream& out, const Scene& scene, int Cw, int Ch, const PixelProbe<T>& p,
                     const Variant& variant) {
    const std::string discriminant_name = variant.quadratic == Quadratic::book
                                              ? "  discriminant = b^2 - 4ac"
                                              : "  discriminant = 4a(r^2 - <l, l>)";
    Line(out, "variant", Name(variant));
    Line(out, "C_w", std::to_string(Cw));
    Line(out, "C_h", std::to_string(Ch));
    Line(out, "C_x", std::to_string(p.Cx));
    Line(out, "C_y", std::to_string(p.Cy));
    Line(out, "S_x", std::to_string(p.Sx));
    Line(out, "S_y", std::to_string(p.Sy));
    Line(out, "V_w", Num(scene.Vw));
    Line(out, "V_h", Num(scene.Vh));
    Line(out, "d", Num(scene.d));
    Line(out, "FOV_x = 2 atan(V_w / 2d), degrees", Num(FieldOfViewDegrees(scene.Vw, scene.d)));
    Line(out, "FOV_y = 2 atan(V_h / 2d), degrees", Num(FieldOfViewDegrees(scene.Vh, scene.d)));
    Line(out, "O", Num(p.O));
    Line(out, "V_x = C_x * V_w / C_w", Num(p.V.x));
    Line(out, "V_y = C_y * V_h / C_h", Num(p.V.y));
    Line(out, "V_z = d", Num(p.V.z));
    Line(out, "D = V - O", Num(p.D));
    Line(out, "t_min", Num(p.t_min));
    Line(out, "t_max", Num(p.t_max));
    for (std::size_t i = 0; i < p.spheres.size(); ++i) {
        const Sphere& sphere = scene.spheres[i];
        const SphereProbe<T>& s = p.spheres[i];
        Line(out, "sphere", std::to_string(i));
        Line(out, "  center C", Num(sphere.center));
        Line(out, "  radius r", Num(sphere.radius));
        Line(out, "  color", Num(sphere.color));
        Line(out, "  CO = O - C", Num(s.quadratic.CO));
        Line(out, "  a = <D, D>", Num(s.quadratic.a));
        Line(out, "  b = 2<CO, D>", Num(s.quadratic.b));
        Line(out, "  c = <CO, CO> - r^2", Num(s.quadratic.c));
        Line(out, discriminant_name, Num(s.discriminant));
        Line(out, "  t1", Num(s.t1));
        Line(out, "  t1 in Table 2-1", TableRegion(s.t1));
        Line(out, "  t1 in [t_min, t_max]", InRange(s.t1_in_range, s.t1_closer, std::isinf(s.t1)));
        Line(out, "  t2", Num(s.t2));
        Line(out, "  t2 in Table 2-1", TableRegion(s.t2));
        Line(out, "  t2 in [t_min, t_max]", InRange(s.t2_in_range, s.t2_closer, std::isinf(s.t2)));
    }
    Line(out, "closest_sphere",
         p.closest_sphere < 0 ? "NULL (background)" : std::to_string(p.closest_sphere));
    Line(out, "closest_t", Num(p.closest_t));
    Line(out, "color", Num(p.color));
}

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

// --precision exact: the rays and coefficients as rationals, every decision exact.
void PrintExactProbe(std::ostream& out, const Scene& scene, int Cw, int Ch, int x, int y,
                     const SceneDecimals* decimals) {
    const ExactTrace trace = TraceRayExact(scene, Cw, Ch, x, y, decimals);
    const ExactNumbers numbers = NumbersOf(scene, decimals);
    // Listing 2-3's and 2-5's lines in rationals, copied: "probe: exact V, a, b, c" checks them.
    const mpq_class Vx = mpq_class(x) * numbers.Vw / Cw;
    const mpq_class Vy = mpq_class(y) * numbers.Vh / Ch;
    const mpq_class Vz = numbers.d;
    const long double inf = std::numeric_limits<long double>::infinity();
    Line(out, "variant", "exact");
    Line(out, "C_w", std::to_string(Cw));
    Line(out, "C_h", std::to_string(Ch));
    Line(out, "C_x", std::to_string(x));
    Line(out, "C_y", std::to_string(y));
    Line(out, "S_x", std::to_string(ScreenX(Cw, x)));
    Line(out, "S_y", std::to_string(ScreenY(Ch, y)));
    Line(out, "V_w", Written(numbers.Vw, scene.Vw));
    Line(out, "V_h", Written(numbers.Vh, scene.Vh));
    Line(out, "d", Written(numbers.d, scene.d));
    Line(out, "FOV_x = 2 atan(V_w / 2d), degrees", Num(FieldOfViewDegrees(scene.Vw, scene.d)));
    Line(out, "FOV_y = 2 atan(V_h / 2d), degrees", Num(FieldOfViewDegrees(scene.Vh, scene.d)));
    Line(out, "O", "(0, 0, 0)");
    Line(out, "V_x = C_x * V_w / C_w", Num(Vx));
    Line(out, "V_y = C_y * V_h / C_h", Num(Vy));
    Line(out, "V_z = d", Num(Vz));
    Line(out, "D = V - O", Num(Vx, Vy, Vz));
    Line(out, "t_min", "1");
    Line(out, "t_max", "inf");
    const mpq_class a = Vx * Vx + Vy * Vy + Vz * Vz;
    // Listing 2-4's choice copied in rationals: "its decisions make RenderExact's image" checks it.
    std::optional<ExactRoot> closest;
    for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
        const Sphere& sphere = scene.spheres[i];
        const auto& [Cx, Cy, Cz, r] = numbers.spheres[i];
        const mpq_class COx = -Cx, COy = -Cy, COz = -Cz;
        const mpq_class b = 2 * (COx * Vx + COy * Vy + COz * Vz);
        const mpq_class c = COx * COx + COy * COy + COz * COz - r * r;
        const mpq_class discriminant = b * b - 4 * a * c;
        Line(out, "sphere", std::to_string(i));
        Line(out, "  center C",
             Triple(Written(Cx, sphere.center.x), Written(Cy, sphere.center.y),
                    Written(Cz, sphere.center.z)));
        Line(out, "  radius r", Written(r, sphere.radius));
        Line(out, "  color", Num(sphere.color));
        Line(out, "  CO = O - C", Num(COx, COy, COz));
        Line(out, "  a = <D, D>", Num(a));
        Line(out, "  b = 2<CO, D>", Num(b));
        Line(out, "  c = <CO, CO> - r^2", Num(c));
        Line(out, "  discriminant = b^2 - 4ac", Num(discriminant));
        const int sign = sgn(discriminant);
        Line(out, "  roots",
             sign < 0    ? "none, the ray misses"
             : sign == 0 ? "one double root, tangent"
                         : "two");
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
            const std::string t = s > 0 ? "  t1" : "  t2";
            Line(out, t + ", rounded",
                 Num(in_range ? RoundToLongDouble(root)
                              : ApproximateRoot(a, b, c, discriminant, s > 0)));
            // t = (beta + s sqrt(disc/4)) / a with a > 0: the signs of t and t - 1, exactly.
            Line(out, t + " in Table 2-1",
                 TableRegion(SignPlusSqrt(beta, s, quarter), SignPlusSqrt(beta - a, s, quarter)));
            Line(out, t + " in [t_min, t_max]", InRange(in_range, closer, false));
        }
    }
    Line(out, "closest_sphere",
         trace.sphere < 0 ? "NULL (background)" : std::to_string(trace.sphere));
    Line(out, "closest_t, rounded", Num(trace.sphere < 0 ? inf : trace.t));
    Line(out, "color", Num(trace.color));
}

} // namespace

double FieldOfViewDegrees(double side, double d) {
    return 2 * std::atan(side / (2 * d)) * 180 / std::numbers::pi;
}

void CheckProbeCoordinates(int Cw, int Ch, int x, int y) {
    if (OnCanvas(Cw, Ch, x, y))
        return;
    const int x_begin = -(Cw / 2), x_end = Cw - Cw / 2; // for the message
    const int y_begin = -(Ch / 2), y_end = Ch - Ch / 2;
    throw PixelOffCanvas("--probe " + std::to_string(x) + "," + std::to_string(y) +
                         ": not on the " + std::to_string(Cw) + "x" + std::to_string(Ch) +
                         " canvas, where C_x runs " + std::to_string(x_begin) + ".." +
                         std::to_string(x_end - 1) + " and C_y " + std::to_string(y_begin) + ".." +
                         std::to_string(y_end - 1));
}

ProbeResult Probe(const Scene& scene, int Cw, int Ch, int x, int y, const Variant& variant,
                  const SceneDecimals* decimals) {
    if (variant.precision == Precision::exact) {
        CheckProbeCoordinates(Cw, Ch, x, y);
        const ExactTrace trace = TraceRayExact(scene, Cw, Ch, x, y, decimals);
        return ProbeResult{
            x, y, trace.sphere,
            trace.sphere < 0 ? std::numeric_limits<long double>::infinity() : trace.t, trace.color};
    }
    return WithFormula(variant, [&]<typename T, typename Formula>() {
        const PixelProbe<T> p = ProbePixel<T, Formula>(scene, Cw, Ch, x, y);
        return ProbeResult{p.Cx, p.Cy, p.closest_sphere, static_cast<long double>(p.closest_t),
                           p.color};
    });
}

std::string ProbeSummary(const ProbeResult& r, const Variant& variant) {
    std::string text = "C = (" + std::to_string(r.Cx) + ", " + std::to_string(r.Cy) + "): ";
    if (r.sphere < 0)
        return text + "background";
    std::string t;
    switch (variant.precision) {
    case Precision::float_:
        t = Num(static_cast<float>(r.t));
        break;
    case Precision::double_:
        t = Num(static_cast<double>(r.t));
        break;
    case Precision::long_double:
    case Precision::exact:
        t = Num(r.t);
        break;
    }
    return text + "sphere " + std::to_string(r.sphere) + ", t = " + t;
}

void PrintProbe(std::ostream& out, const Scene& scene, int Cw, int Ch, int x, int y,
                const Variant& variant, const SceneDecimals* decimals) {
    if (variant.precision == Precision::exact) {
        CheckProbeCoordinates(Cw, Ch, x, y);
        return PrintExactProbe(out, scene, Cw, Ch, x, y, decimals);
    }
    WithFormula(variant, [&]<typename T, typename Formula>() {
        PrintPixelProbe(out, scene, Cw, Ch, ProbePixel<T, Formula>(scene, Cw, Ch, x, y), variant);
    });
}

} // namespace cgfs
