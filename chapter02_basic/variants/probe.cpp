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
ProbeReport PixelReport(const Scene& scene, int Cw, int Ch, const PixelProbe<T>& p,
                        const Variant& variant) {
    ProbeReport r;
    r.variant = Name(variant);
    r.Cw = Cw, r.Ch = Ch, r.Cx = p.Cx, r.Cy = p.Cy, r.Sx = p.Sx, r.Sy = p.Sy;
    r.Vw = Num(scene.Vw), r.Vh = Num(scene.Vh), r.d = Num(scene.d);
    r.fov_x = FieldOfViewDegrees(scene.Vw, scene.d);
    r.fov_y = FieldOfViewDegrees(scene.Vh, scene.d);
    r.O = Num(p.O);
    r.Vx = Num(p.V.x), r.Vy = Num(p.V.y), r.Vz = Num(p.V.z);
    r.D = Num(p.D);
    r.t_min = Num(p.t_min), r.t_max = Num(p.t_max);
    r.discriminant_name = variant.quadratic == Quadratic::book ? "discriminant = b^2 - 4ac"
                                                               : "discriminant = 4a(r^2 - <l, l>)";
    for (std::size_t i = 0; i < p.spheres.size(); ++i) {
        const Sphere& sphere = scene.spheres[i];
        const SphereProbe<T>& s = p.spheres[i];
        SphereReport& out = r.spheres.emplace_back();
        out.center = Num(sphere.center), out.radius = Num(sphere.radius);
        out.color = Num(sphere.color);
        out.CO = Num(s.quadratic.CO);
        out.a = Num(s.quadratic.a), out.b = Num(s.quadratic.b), out.c = Num(s.quadratic.c);
        out.discriminant = Num(s.discriminant);
        out.roots = {{"t1", Num(s.t1), TableRegion(s.t1),
                      InRange(s.t1_in_range, s.t1_closer, std::isinf(s.t1))},
                     {"t2", Num(s.t2), TableRegion(s.t2),
                      InRange(s.t2_in_range, s.t2_closer, std::isinf(s.t2))}};
    }
    r.closest_sphere = p.closest_sphere;
    r.closest_t_name = "closest_t";
    r.closest_t = Num(p.closest_t);
    r.color = p.color;
    return r;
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
    r.fov_x = FieldOfViewDegrees(scene.Vw, scene.d);
    r.fov_y = FieldOfViewDegrees(scene.Vh, scene.d);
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

ProbeResult Probe(const WrittenScene& written, int Cw, int Ch, int x, int y,
                  const Variant& variant) {
    const Scene& scene = written.scene;
    if (variant.precision == Precision::exact) {
        CheckProbeCoordinates(Cw, Ch, x, y);
        const ExactTrace trace = TraceRayExact(written, Cw, Ch, x, y);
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

ProbeReport Report(const WrittenScene& written, int Cw, int Ch, int x, int y,
                   const Variant& variant) {
    const Scene& scene = written.scene;
    CheckProbeCoordinates(Cw, Ch, x, y);
    if (variant.precision == Precision::exact)
        return ExactReport(written, Cw, Ch, x, y);
    return WithFormula(variant, [&]<typename T, typename Formula>() {
        return PixelReport(scene, Cw, Ch, ProbePixel<T, Formula>(scene, Cw, Ch, x, y), variant);
    });
}

void PrintProbe(std::ostream& out, const ProbeReport& r) {
    Line(out, "variant", r.variant);
    Line(out, "C_w", std::to_string(r.Cw));
    Line(out, "C_h", std::to_string(r.Ch));
    Line(out, "C_x", std::to_string(r.Cx));
    Line(out, "C_y", std::to_string(r.Cy));
    Line(out, "S_x", std::to_string(r.Sx));
    Line(out, "S_y", std::to_string(r.Sy));
    Line(out, "V_w", r.Vw);
    Line(out, "V_h", r.Vh);
    Line(out, "d", r.d);
    Line(out, "FOV_x = 2 atan(V_w / 2d), degrees", Num(r.fov_x));
    Line(out, "FOV_y = 2 atan(V_h / 2d), degrees", Num(r.fov_y));
    Line(out, "O", r.O);
    Line(out, "V_x = C_x * V_w / C_w", r.Vx);
    Line(out, "V_y = C_y * V_h / C_h", r.Vy);
    Line(out, "V_z = d", r.Vz);
    Line(out, "D = V - O", r.D);
    Line(out, "t_min", r.t_min);
    Line(out, "t_max", r.t_max);
    for (std::size_t i = 0; i < r.spheres.size(); ++i) {
        const SphereReport& s = r.spheres[i];
        Line(out, "sphere", std::to_string(i));
        Line(out, "  center C", s.center);
        Line(out, "  radius r", s.radius);
        Line(out, "  color", s.color);
        Line(out, "  CO = O - C", s.CO);
        Line(out, "  a = <D, D>", s.a);
        Line(out, "  b = 2<CO, D>", s.b);
        Line(out, "  c = <CO, CO> - r^2", s.c);
        Line(out, "  " + r.discriminant_name, s.discriminant);
        if (!s.count.empty())
            Line(out, "  roots", s.count);
        for (const RootReport& root : s.roots) {
            const std::string t = "  " + root.name.substr(0, 2);
            Line(out, "  " + root.name, root.value);
            Line(out, t + " in Table 2-1", root.region);
            Line(out, t + " in [t_min, t_max]", root.in_range);
        }
    }
    Line(out, "closest_sphere",
         r.closest_sphere < 0 ? "NULL (background)" : std::to_string(r.closest_sphere));
    Line(out, r.closest_t_name, r.closest_t);
    Line(out, "color", Num(r.color));
}

void PrintProbe(std::ostream& out, const WrittenScene& scene, int Cw, int Ch, int x, int y,
                const Variant& variant) {
    PrintProbe(out, Report(scene, Cw, Ch, x, y, variant));
}

} // namespace cgfs
