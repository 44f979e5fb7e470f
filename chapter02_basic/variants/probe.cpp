#include "chapter02_basic/variants/probe.h"

#include "chapter02_basic/exact/exact_probe.h"
#include "chapter02_basic/exact/render_exact.h"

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

using cgfs::Num; // the report's, beside this file's own
using cgfs::TableRegion;

template <typename T> std::string Num(const Vec3<T>& v) {
    return Triple(Num(v.x), Num(v.y), Num(v.z));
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
    if (variant.precision == Precision::exact) {
        ProbeReport r = ExactReport(written, Cw, Ch, x, y);
        r.fov_x = FieldOfViewDegrees(scene.Vw, scene.d);
        r.fov_y = FieldOfViewDegrees(scene.Vh, scene.d);
        return r;
    }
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
