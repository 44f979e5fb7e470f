#include "chapter02_basic/diagrams/diagram_picture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace cgfs {

namespace {

constexpr Color kPaper{255, 255, 255}, kInk{0, 0, 0}, kGrey{153, 153, 153}, kAxis{187, 187, 187};

class Painter {
  public:
    explicit Painter(Canvas& canvas) : canvas_(canvas) {}

    void Dot(int Sx, int Sy, Color c, double alpha = 1) {
        if (Sx < 0 || Sy < 0 || Sx >= canvas_.Cw() || Sy >= canvas_.Ch())
            return;
        Color& p = canvas_.Row(Sy)[Sx];
        const auto mix = [alpha](std::uint8_t under, std::uint8_t over) {
            return static_cast<std::uint8_t>(std::lround(under + alpha * (over - under)));
        };
        p = {mix(p.r, c.r), mix(p.g, c.g), mix(p.b, c.b)};
    }

    // A segment `width` pixels wide; with dash > 0, dash pixels drawn, dash pixels skipped.
    void Line(double x0, double y0, double x1, double y1, Color c, double width, int dash = 0) {
        // Far outside the canvas (a giant sphere's scale) only the part near it matters.
        const double far = 4.0 * (canvas_.Cw() + canvas_.Ch());
        if (!std::isfinite(x0 + y0 + x1 + y1))
            return;
        ClipTo(far, x0, y0, x1, y1);
        const double length = std::hypot(x1 - x0, y1 - y0);
        const int steps = static_cast<int>(std::min(std::ceil(length * 2), 1e5)) + 1;
        const int half = static_cast<int>(std::floor((width - 1) / 2));
        const int extra = width > 1 && static_cast<int>(width) % 2 == 0 ? 1 : 0;
        for (int i = 0; i <= steps; ++i) {
            const double s = static_cast<double>(i) / steps;
            if (dash > 0 && std::fmod(s * length / dash, 2.0) >= 1)
                continue;
            const int Sx = static_cast<int>(std::floor(x0 + s * (x1 - x0)));
            const int Sy = static_cast<int>(std::floor(y0 + s * (y1 - y0)));
            for (int dy = -half; dy <= half + extra; ++dy)
                for (int dx = -half; dx <= half + extra; ++dx)
                    Set(Sx + dx, Sy + dy, c);
        }
    }

    // A disc tinted with `fill` at `alpha`, its rim `rim` wide (dashed when asked).
    void Circle(double cx, double cy, double r, Color fill, double alpha, Color edge, double rim,
                bool dashed) {
        if (!std::isfinite(cx + cy + r))
            return;
        const double reach = r + rim;
        // The circle's box on the canvas (empty when it lies off it).
        const double W = canvas_.Cw(), H = canvas_.Ch();
        const int x0 = static_cast<int>(std::clamp(std::floor(cx - reach), 0.0, W));
        const int x1 = static_cast<int>(std::clamp(std::ceil(cx + reach), -1.0, W - 1));
        const int y0 = static_cast<int>(std::clamp(std::floor(cy - reach), 0.0, H));
        const int y1 = static_cast<int>(std::clamp(std::ceil(cy + reach), -1.0, H - 1));
        for (int Sy = y0; Sy <= y1; ++Sy)
            for (int Sx = x0; Sx <= x1; ++Sx) {
                const double dx = Sx + 0.5 - cx, dy = Sy + 0.5 - cy;
                const double dist = std::hypot(dx, dy);
                if (std::abs(dist - r) <= rim / 2) {
                    // Dashes of about 8 pixels along the rim.
                    const double along = (std::atan2(dy, dx) + std::numbers::pi) * r;
                    if (!dashed || std::fmod(along / 8, 2.0) < 1)
                        Set(Sx, Sy, edge);
                } else if (dist < r && alpha > 0) {
                    Dot(Sx, Sy, fill, alpha);
                }
            }
    }

  private:
    void Set(int Sx, int Sy, Color c) { Dot(Sx, Sy, c); }

    // Moves the ends of a segment that lie beyond `far` of the origin onto that square's
    // border along the segment, so that the pixels drawn are the ones near the canvas.
    static void ClipTo(double far, double& x0, double& y0, double& x1, double& y1) {
        const auto inside = [far](double x, double y) {
            return std::abs(x) <= far && std::abs(y) <= far;
        };
        // Bisection toward the near end: exact enough for pixels.
        const auto pull = [&](double& fx, double& fy, double nx, double ny) {
            if (inside(fx, fy) || !inside(nx, ny)) {
                fx = std::clamp(fx, -far, far), fy = std::clamp(fy, -far, far);
                return;
            }
            double lo = 0, hi = 1; // fractions from the near end toward the far one
            for (int i = 0; i < 200; ++i) {
                const double mid = (lo + hi) / 2;
                (inside(nx + mid * (fx - nx), ny + mid * (fy - ny)) ? lo : hi) = mid;
            }
            fx = nx + lo * (fx - nx), fy = ny + lo * (fy - ny);
        };
        pull(x1, y1, x0, y0);
        pull(x0, y0, x1, y1);
    }
    Canvas& canvas_;
};

} // namespace

DiagramFit FitDiagram(const Diagram& g, int Cw, int Ch) {
    const double margin = std::max(4.0, 0.06 * std::min(Cw, Ch));
    const double span_h = std::max(g.high.h - g.low.h, 1e-300);
    const double span_v = std::max(g.high.v - g.low.v, 1e-300);
    const double scale =
        std::max(std::min((Cw - 2 * margin) / span_h, (Ch - 2 * margin) / span_v), 1e-300);
    return {scale, (Cw - span_h * scale) / 2, (Ch - span_v * scale) / 2};
}

void DrawDiagram(const Diagram& g, Canvas& canvas) {
    for (int Sy = 0; Sy < canvas.Ch(); ++Sy)
        std::fill(canvas.Row(Sy), canvas.Row(Sy) + canvas.Cw(), kPaper);
    const DiagramFit fit = FitDiagram(g, canvas.Cw(), canvas.Ch());
    Painter paint(canvas);
    const auto X = [&](PlanePoint p) { return fit.Sx(g, p); };
    const auto Y = [&](PlanePoint p) { return fit.Sy(g, p); };
    const bool side = g.plane == DiagramPlane::side;
    const auto P = [&](double across, double depth) {
        return side ? PlanePoint{depth, across} : PlanePoint{across, depth};
    };
    const auto line = [&](PlanePoint a, PlanePoint b, Color c, double width, int dash = 0) {
        paint.Line(X(a), Y(a), X(b), Y(b), c, width, dash);
    };
    const double depth_far = side ? g.high.h : g.high.v;
    line(P(0, 0), P(0, depth_far), kAxis, 1);
    const double reach = depth_far / g.d;
    for (const double sign : {-1.0, 1.0})
        line(P(0, 0), P(sign * g.viewport_side / 2 * reach, g.d * reach), kGrey, 1, 5);
    for (const DiagramCircle& c : g.circles)
        paint.Circle(X(c.center), Y(c.center), c.radius * fit.scale, c.color, 0.3, c.color, 2,
                     !c.cut);
    line(P(-g.viewport_side / 2, g.d), P(g.viewport_side / 2, g.d), kInk, 4);
    paint.Circle(X(P(0, 0)), Y(P(0, 0)), 4, kInk, 1, kInk, 1, false);
    if (g.pixel) {
        line(P(0, 0), g.ray_end, kInk, 1);
        for (const DiagramMark& m : g.marks)
            paint.Circle(X(m.at), Y(m.at), m.chosen ? 6 : 4, m.chosen ? kInk : kPaper, 1, kInk, 2,
                         false);
    }
}

std::string DiagramLegend(const Diagram& g) {
    const bool side = g.plane == DiagramPlane::side;
    std::string legend = side ? "diagram, side (the y-z plane, z to the right): "
                              : "diagram, top (the x-z plane, z up): ";
    char fov[32];
    std::snprintf(fov, sizeof fov, "%.2f", g.fov_degrees);
    legend.append("O the black dot, the viewport the thick line at d, the FOV (")
        .append(fov)
        .append(" degrees) dashed, each sphere a tinted circle (dashed: off the plane)");
    // Spheres the plane shows as one circle, as the SVG's legend names them.
    for (std::size_t i = 0; i < g.circles.size(); ++i)
        for (std::size_t j = i + 1; j < g.circles.size(); ++j) {
            const DiagramCircle &a = g.circles[i], &b = g.circles[j];
            if (a.center.h == b.center.h && a.center.v == b.center.v && a.radius == b.radius)
                legend.append("; spheres ")
                    .append(std::to_string(a.sphere))
                    .append(" and ")
                    .append(std::to_string(b.sphere))
                    .append(" share one circle");
        }
    if (!g.pixel)
        return legend.append("; click a pixel of the image to draw its ray");
    legend.append("; pixel (")
        .append(std::to_string(g.pixel->first))
        .append(", ")
        .append(std::to_string(g.pixel->second))
        .append(")'s ray, rings at t = 1, t1 and t2, filled at closest_t");
    return legend;
}

} // namespace cgfs
