#include "chapter02_basic/diagrams/diagram.h"

#include "chapter02_basic/variants/probe.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace cgfs {

std::string Name(DiagramPlane plane) {
    return plane == DiagramPlane::side ? "side" : "top";
}

std::optional<DiagramPlane> ParseDiagramPlane(const std::string& text) {
    if (text == "side")
        return DiagramPlane::side;
    if (text == "top")
        return DiagramPlane::top;
    return std::nullopt;
}

namespace {

// The world's (x, y, z) in the plane, and the coordinate the plane leaves out.
PlanePoint Map(DiagramPlane plane, double x, double y, double z) {
    return plane == DiagramPlane::side ? PlanePoint{z, y} : PlanePoint{x, z};
}

double Off(DiagramPlane plane, const glm::dvec3& p) {
    return plane == DiagramPlane::side ? p.x : p.y;
}

// The depth z of a point of the plane.
double Depth(DiagramPlane plane, PlanePoint p) {
    return plane == DiagramPlane::side ? p.h : p.v;
}

std::string Short(double v) {
    char s[32];
    std::snprintf(s, sizeof s, "%.6g", v);
    return s;
}

std::string Hex(Color c) {
    char s[8];
    std::snprintf(s, sizeof s, "#%02x%02x%02x", c.r, c.g, c.b);
    return s;
}

} // namespace

Diagram MakeDiagram(const Scene& scene, int Cw, int Ch, DiagramPlane plane,
                    std::optional<std::pair<int, int>> pixel) {
    Diagram g{};
    g.plane = plane;
    g.viewport_side = plane == DiagramPlane::side ? scene.Vh : scene.Vw;
    g.d = scene.d;
    g.fov_degrees = FieldOfViewDegrees(g.viewport_side, scene.d);
    g.pixel = pixel;
    const double half = g.viewport_side / 2;
    std::vector<PlanePoint> shown = {Map(plane, 0, 0, 0), Map(plane, -half, -half, scene.d),
                                     Map(plane, half, half, scene.d)};
    for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
        const Sphere& s = scene.spheres[i];
        const double off = Off(plane, s.center);
        const bool cut = std::abs(off) < s.radius;
        const double r = cut ? std::sqrt(s.radius * s.radius - off * off) : s.radius;
        const PlanePoint c = Map(plane, s.center.x, s.center.y, s.center.z);
        g.circles.push_back({static_cast<int>(i), c, r, cut, s.color});
        shown.push_back({c.h - r, c.v - r});
        shown.push_back({c.h + r, c.v + r});
    }
    double t_far = 1;
    if (pixel) {
        const PixelProbe<double> p =
            ProbePixel<double, BookQuadratic>(scene, Cw, Ch, pixel->first, pixel->second);
        const auto at = [&](double t) { return Map(plane, t * p.D.x, t * p.D.y, t * p.D.z); };
        g.marks.push_back({"t = 1 (V)", -1, 1, at(1), false});
        for (std::size_t i = 0; i < p.spheres.size(); ++i) {
            const SphereProbe<double>& s = p.spheres[i];
            for (const auto& [name, t] : {std::pair{"t1", s.t1}, std::pair{"t2", s.t2}}) {
                if (!std::isfinite(t))
                    continue;
                // The root that last became closest_t in Listing 2-4: t2's when it did, else t1's.
                const bool chosen = static_cast<int>(i) == p.closest_sphere &&
                                    (std::string(name) == "t2") == s.t2_closer;
                g.marks.push_back({name, static_cast<int>(i), t, at(t), chosen});
                t_far = std::max(t_far, t);
            }
        }
        for (const DiagramMark& m : g.marks)
            shown.push_back(m.at);
        // Past the farthest root, and on to the far side of what else is shown.
        double depth_far = 0;
        for (const PlanePoint& q : shown)
            depth_far = std::max(depth_far, Depth(plane, q));
        g.ray_end = at(std::max(t_far * 1.15, depth_far / p.D.z));
    }
    g.low = g.high = shown.front();
    for (const PlanePoint& q : shown) {
        g.low = {std::min(g.low.h, q.h), std::min(g.low.v, q.v)};
        g.high = {std::max(g.high.h, q.h), std::max(g.high.v, q.v)};
    }
    return g;
}

std::string DiagramSvg(const Diagram& g) {
    constexpr double kWidth = 640, kMaxHeight = 560, kMargin = 48;
    const double span_h = std::max(g.high.h - g.low.h, 1e-300);
    const double span_v = std::max(g.high.v - g.low.v, 1e-300);
    const double scale =
        std::min((kWidth - 2 * kMargin) / span_h, (kMaxHeight - 2 * kMargin) / span_v);
    // Below the drawing, a legend: a line for each circle, and one for the ray.
    std::vector<std::pair<std::size_t, std::string>> legend; // circle, its label
    for (std::size_t i = 0; i < g.circles.size(); ++i) {
        const DiagramCircle& c = g.circles[i];
        // Spheres the plane shows as one circle share one line.
        const auto same = [&](const DiagramCircle& o) {
            return o.center.h == c.center.h && o.center.v == c.center.v && o.radius == c.radius;
        };
        if (std::any_of(g.circles.begin(), g.circles.begin() + static_cast<long>(i), same))
            continue;
        std::string names;
        int count = 0;
        for (const DiagramCircle& o : g.circles)
            if (same(o))
                names += (count++ == 0 ? "" : ", ") + std::to_string(o.sphere);
        legend.push_back(
            {i, (count > 1 ? "spheres " : "sphere ") + names +
                    (c.cut ? ": its cut by the plane" : " (off the plane): its outline, dashed")});
    }
    constexpr double kRow = 20;
    const double drawing = std::ceil(span_v * scale + 2 * kMargin);
    const double height = drawing + kRow * (legend.size() + (g.pixel ? 1 : 0)) + 8;
    const auto X = [&](double h) { return Short(kMargin + (h - g.low.h) * scale); };
    const auto Y = [&](double v) { return Short(kMargin + (g.high.v - v) * scale); };
    std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + Short(kWidth) +
                      "\" height=\"" + Short(height) + "\" viewBox=\"0 0 " + Short(kWidth) + " " +
                      Short(height) +
                      "\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"13\">\n";
    svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    const auto line = [&](PlanePoint a, PlanePoint b, const std::string& style) {
        svg += "<line x1=\"" + X(a.h) + "\" y1=\"" + Y(a.v) + "\" x2=\"" + X(b.h) + "\" y2=\"" +
               Y(b.v) + "\" " + style + "/>\n";
    };
    const auto page_text = [&](double x, double y, const std::string& words) {
        svg += "<text x=\"" + Short(x) + "\" y=\"" + Short(y) + "\">" + words + "</text>\n";
    };
    const auto text = [&](PlanePoint at, const std::string& words, const std::string& style) {
        svg += "<text x=\"" + X(at.h) + "\" y=\"" + Y(at.v) + "\" " + style + ">" + words +
               "</text>\n";
    };
    const bool side = g.plane == DiagramPlane::side;
    const auto P = [&](double across, double depth) {
        return side ? PlanePoint{depth, across} : PlanePoint{across, depth};
    };
    // The axes through O, and the field of view's edges out to the far side of the drawing.
    const double depth_far = side ? g.high.h : g.high.v;
    line(P(0, 0), P(0, depth_far), "stroke=\"#bbbbbb\"");
    text(P(0, depth_far), "z", "fill=\"#888888\" dx=\"4\" dy=\"-4\"");
    const double reach = depth_far / g.d;
    for (const double sign : {-1.0, 1.0})
        line(P(0, 0), P(sign * g.viewport_side / 2 * reach, g.d * reach),
             "class=\"fov\" stroke=\"#999999\" stroke-dasharray=\"5 4\"");
    for (const DiagramCircle& c : g.circles)
        svg += "<circle class=\"sphere\" data-sphere=\"" + std::to_string(c.sphere) + "\" cx=\"" +
               X(c.center.h) + "\" cy=\"" + Y(c.center.v) + "\" r=\"" + Short(c.radius * scale) +
               "\" fill=\"" + Hex(c.color) + "\" fill-opacity=\"0.3\" stroke=\"" + Hex(c.color) +
               "\" stroke-width=\"2\"" + (c.cut ? "" : " stroke-dasharray=\"6 4\"") + "/>\n";
    // The viewport, V_h (or V_w) across at z = d.
    line(P(-g.viewport_side / 2, g.d), P(g.viewport_side / 2, g.d),
         "class=\"viewport\" stroke=\"black\" stroke-width=\"4\"");
    text(P(-g.viewport_side / 2, g.d),
         "viewport: " + std::string(side ? "V_h" : "V_w") + " = " + Short(g.viewport_side) +
             " at d = " + Short(g.d),
         side ? "dy=\"18\" text-anchor=\"middle\"" : "dx=\"-6\" text-anchor=\"end\"");
    svg += "<circle cx=\"" + X(0) + "\" cy=\"" + Y(0) + "\" r=\"4\" fill=\"black\"/>\n";
    text(P(0, 0), "O", "dx=\"-14\" dy=\"5\"");
    text(P(0, 0), "FOV " + Short(g.fov_degrees) + "&#176;", "dx=\"10\" dy=\"22\"");
    if (g.pixel) {
        line(P(0, 0), g.ray_end, "class=\"ray\" stroke=\"black\" stroke-width=\"1.5\"");
        int row = 0;
        for (const DiagramMark& m : g.marks) {
            const std::string label =
                m.name +
                (m.sphere >= 0 ? " = " + Short(m.t) + " (sphere " + std::to_string(m.sphere) + ")"
                               : "") +
                (m.chosen ? ": closest_t" : "");
            svg += "<circle class=\"mark\" data-t=\"" + Short(m.t) + "\" data-sphere=\"" +
                   std::to_string(m.sphere) + "\" cx=\"" + X(m.at.h) + "\" cy=\"" + Y(m.at.v) +
                   "\" r=\"" + (m.chosen ? "6" : "4") + "\" fill=\"" +
                   (m.chosen ? "black" : "white") + "\" stroke=\"black\" stroke-width=\"1.5\"/>\n";
            // Labels alternate above and below the ray, so that near roots stay readable.
            text(m.at, label,
                 std::string(row++ % 2 == 0 ? "dy=\"-10\"" : "dy=\"20\"") + " dx=\"4\"" +
                     (m.chosen ? " font-weight=\"bold\"" : ""));
        }
    }
    double y = drawing;
    for (const auto& [i, label] : legend) {
        const DiagramCircle& c = g.circles[i];
        svg += "<rect x=\"" + Short(kMargin) + "\" y=\"" + Short(y - 11) +
               "\" width=\"14\" height=\"14\" fill=\"" + Hex(c.color) +
               "\" fill-opacity=\"0.3\" stroke=\"" + Hex(c.color) + "\" stroke-width=\"2\"" +
               (c.cut ? "" : " stroke-dasharray=\"3 2\"") + "/>\n";
        page_text(kMargin + 22, y, label);
        y += kRow;
    }
    if (g.pixel)
        page_text(kMargin, y,
                  "the ray of pixel C = (" + std::to_string(g.pixel->first) + ", " +
                      std::to_string(g.pixel->second) + "): P = O + t D, from O through V");
    svg += "</svg>\n";
    return svg;
}

} // namespace cgfs
