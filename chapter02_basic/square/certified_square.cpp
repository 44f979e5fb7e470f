#include "chapter02_basic/square/certified_square.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <string>

namespace cgfs {

namespace {

// A written number's interval: exact for a scene built in code, else around its nearest double.
Interval Written(double v, bool from_text) {
    return from_text ? Interval::Around(v) : Interval::Exactly(v);
}

int PaletteIndex(std::vector<Color>& palette, Color color) {
    const auto at = std::find(palette.begin(), palette.end(), color);
    if (at != palette.end())
        return static_cast<int>(at - palette.begin());
    palette.push_back(color);
    return static_cast<int>(palette.size()) - 1;
}

// Channel k of a color.
int Channel(Color c, int k) {
    return k == 0 ? c.r : k == 1 ? c.g : c.b;
}

// Bounds of the area-weighted mean of channel k.
std::pair<double, double> MeanBounds(const SquareAreas& areas, const std::vector<Color>& palette,
                                     int k) {
    double sum = 0; // exact: dyadic areas times integers below 256
    int least = 255, most = 0;
    for (std::size_t p = 0; p < palette.size(); ++p) {
        sum += areas.low[p] * Channel(palette[p], k);
        least = std::min(least, Channel(palette[p], k));
        most = std::max(most, Channel(palette[p], k));
    }
    return {sum + areas.undecided * least, sum + areas.undecided * most};
}

} // namespace

CertifiedSquares::CertifiedSquares(const WrittenScene& written, int Cw, int Ch, int max_depth)
    : max_depth_(max_depth) {
    const Scene& scene = written.scene;
    const bool text = written.decimals.has_value();
    PaletteIndex(palette_, scene.background_color);
    Vw_over_Cw_ = Written(scene.Vw, text) / Interval::Exactly(Cw);
    Vh_over_Ch_ = Written(scene.Vh, text) / Interval::Exactly(Ch);
    d_ = Written(scene.d, text);
    std::set<std::string> seen; // the spheres so far, by their numbers
    for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
        const Sphere& s = scene.spheres[i];
        // A repeat of an earlier sphere never wins TraceRay's strict < : it shows nothing. The
        // same numbers as written, that is: two decimals with one nearest double are two spheres.
        std::string key;
        if (text)
            for (const Decimal& n : written.decimals->spheres[i])
                key.append(n.negative ? "-" : "+")
                    .append(n.significand)
                    .append("e")
                    .append(std::to_string(n.exponent) + " ");
        else
            for (double n : {s.center.x, s.center.y, s.center.z, s.radius}) {
                char hex[40];
                std::snprintf(hex, sizeof hex, "%a ", n);
                key += hex;
            }
        const int color = PaletteIndex(palette_, s.color);
        if (!seen.insert(key).second)
            continue;
        Ball b;
        b.cx = Written(s.center.x, text), b.cy = Written(s.center.y, text);
        b.cz = Written(s.center.z, text);
        const Interval r = Written(s.radius, text);
        b.c = Square(b.cx) + Square(b.cy) + Square(b.cz) - Square(r);
        b.color = color;
        balls_.push_back(b);
    }
}

std::optional<int> CertifiedSquares::ColorOf(double x0, double y0, double side) const {
    return ColorOf(x0, y0, side, nullptr, nullptr);
}

std::optional<int> CertifiedSquares::ColorOf(double x0, double y0, double side,
                                             const std::vector<int>* among,
                                             std::vector<int>* kept) const {
    // The rays through the box: D = (u, v, d) for u, v in the box scaled to the viewport (E1..E3).
    const Interval u = Interval{x0, x0 + side} * Vw_over_Cw_;
    const Interval v = Interval{y0, y0 + side} * Vh_over_Ch_;
    const Interval a = Square(u) + Square(v) + Square(d_);
    // The box's center and half-widths, for the discriminant's centered form below.
    const double half = side / 2;
    const Interval u0 = Interval::Exactly(x0 + half) * Vw_over_Cw_;
    const Interval v0 = Interval::Exactly(y0 + half) * Vh_over_Ch_;
    const Interval a0 = Square(u0) + Square(v0) + Square(d_);
    const Interval hu = Interval{-half, half} * Vw_over_Cw_,
                   hv = Interval{-half, half} * Vh_over_Ch_;
    // Per sphere, TraceRay's choice (Table 2-1) decided over the whole box: no root in [1, inf),
    // or the chosen root within an interval; or, undecided, every root it could give is at least
    // some bound. The box shows the sphere whose root is proven below every other's bound.
    const double inf = std::numeric_limits<double>::infinity();
    int chosen = -1;
    Interval nearest{inf, inf};
    double others_least = inf; // no other sphere's root in the box is below this
    if (kept != nullptr)
        kept->clear();
    const std::size_t count = among != nullptr ? among->size() : balls_.size();
    for (std::size_t k = 0; k < count; ++k) {
        const int i = among != nullptr ? (*among)[k] : static_cast<int>(k);
        const Ball& b = balls_[static_cast<std::size_t>(i)];
        const Interval beta = b.cx * u + b.cy * v + b.cz * d_; // <C, D>: the roots' -b/2
        // disc = (b^2 - 4ac) / 4 = beta^2 - a c over the box, twice: term by term, and as its
        // value at the center plus the gradient over the box times the half-widths (the mean
        // value theorem), which does not lose the cancellation between beta^2 and a c.
        const Interval naive = Square(beta) - a * b.c;
        const Interval beta0 = b.cx * u0 + b.cy * v0 + b.cz * d_;
        const Interval two = Interval::Exactly(2);
        const Interval du = two * (b.cx * beta - b.c * u), dv = two * (b.cy * beta - b.c * v);
        const Interval centered = (Square(beta0) - a0 * b.c) + du * hu + dv * hv;
        // Both hold; their intersection is tighter than either, and tight roots below need it.
        const Interval disc{std::max(naive.lo, centered.lo), std::min(naive.hi, centered.hi)};
        if (disc.Negative())
            continue; // misses the sphere everywhere in the box
        // The roots without cancellation (as arithmetic/intersect_ray_sphere_stable.h takes
        // them): the sum of like signs, then t_near t_far = c / a; one interval each.
        const Interval root = Sqrt(disc);
        Interval t_near = (beta - root) / a, t_far = (beta + root) / a;
        if (beta.lo > 0)
            t_near = b.c / Positive(beta + root);
        else if (beta.hi < 0)
            t_far = b.c / Negative(beta - root);
        // TraceRay takes roots in [1, inf): a root the sphere may give is at least this.
        const double least = std::max(1.0, t_near.lo); // 1 when t_near.lo is NaN
        Interval t{inf, inf};
        if (disc.lo > 0 && t_near.lo >= 1)
            t = t_near;
        else if (disc.lo > 0 && t_near.hi < 1 && t_far.lo >= 1)
            t = t_far;
        else if (disc.lo > 0 && t_far.hi < 1)
            continue; // both roots before the projection plane
        if (kept != nullptr)
            kept->push_back(i);
        if (!(t.hi < inf)) { // the silhouette or the plane may cross the box
            others_least = std::min(others_least, least);
        } else if (t.hi < nearest.hi) {
            others_least = std::min(others_least, nearest.lo);
            chosen = i;
            nearest = t;
        } else {
            others_least = std::min(others_least, t.lo);
        }
    }
    if (chosen < 0)
        return others_least == inf ? std::optional<int>(0) : std::nullopt; // 0: the background
    if (!(nearest.hi < others_least))
        return std::nullopt;
    return balls_[static_cast<std::size_t>(chosen)].color;
}

SquareAreas CertifiedSquares::Areas(int x, int y, SquareGoal goal,
                                    const std::vector<int>* among) const {
    SquareAreas areas;
    areas.low.assign(palette_.size(), 0.0);
    struct Box {
        double x0, y0;
    };
    // Each thread's own, kept from square to square: no allocation once they have grown.
    thread_local std::vector<Box> level, next;
    thread_local std::vector<int> relevant; // the spheres the square may show: enough for its parts
    level.assign(1, Box{double(x), double(y)});
    double side = 1;
    // The boxes a pixel may try in all: the silhouettes cross about 2^depth sub-squares each at
    // depth `depth`, so this reaches depth 10 or so along a few edges.
    constexpr std::size_t kMaxBoxes = std::size_t(1) << 14;
    std::size_t tried = 0;
    int idle = 0; // levels in a row that proved nothing: the intervals are too wide to help
    for (int depth = 0;; ++depth) {
        areas.depth = depth;
        next.clear();
        tried += level.size();
        const double undecided_before = areas.undecided;
        for (const Box& box : level) {
            const std::optional<int> color =
                depth == 0 ? ColorOf(box.x0, box.y0, side, among, &relevant)
                           : ColorOf(box.x0, box.y0, side, &relevant, nullptr);
            if (color) {
                areas.low[static_cast<std::size_t>(*color)] += side * side;
                areas.undecided -= side * side;
            } else {
                const double h = side / 2;
                next.push_back({box.x0, box.y0});
                next.push_back({box.x0 + h, box.y0});
                next.push_back({box.x0, box.y0 + h});
                next.push_back({box.x0 + h, box.y0 + h});
            }
        }
        if (next.empty() || GoalMet(areas, palette_, goal))
            return areas;
        idle = areas.undecided == undecided_before ? idle + 1 : 0;
        if (depth == max_depth_ || tried + next.size() > kMaxBoxes || (depth >= 4 && idle >= 4)) {
            areas.at_limit = true;
            return areas;
        }
        std::swap(level, next);
        side /= 2;
    }
}

bool GoalMet(const SquareAreas& areas, const std::vector<Color>& palette, SquareGoal goal) {
    if (areas.undecided == 0)
        return true;
    if (goal == SquareGoal::average) {
        for (int k = 0; k < 3; ++k) {
            const auto [lo, hi] = MeanBounds(areas, palette, k);
            if (!(hi - lo < 1))
                return false;
        }
        return true;
    }
    const auto best = std::max_element(areas.low.begin(), areas.low.end());
    for (auto it = areas.low.begin(); it != areas.low.end(); ++it)
        if (it != best && !(*best > *it + areas.undecided))
            return false;
    return true;
}

Color PredominantColor(const SquareAreas& areas, const std::vector<Color>& palette, bool* proven) {
    if (proven != nullptr)
        *proven = GoalMet(areas, palette, SquareGoal::predominant);
    const auto best = std::max_element(areas.low.begin(), areas.low.end()); // the first of equals
    return palette[static_cast<std::size_t>(best - areas.low.begin())];
}

Color AverageColor(const SquareAreas& areas, const std::vector<Color>& palette, bool* proven) {
    const bool faithful = GoalMet(areas, palette, SquareGoal::average);
    if (proven != nullptr)
        *proven = faithful;
    std::uint8_t channel[3];
    for (int k = 0; k < 3; ++k) {
        const auto [lo, hi] = MeanBounds(areas, palette, k);
        double value;
        if (!faithful)
            value = std::floor((lo + hi) / 2 + 0.5);
        else if (std::floor(hi) >= lo)
            value = std::floor(hi); // an integer within [lo, hi]: within 1 of every mean there
        else
            value = std::floor(lo); // [lo, hi] inside (k, k + 1): k is the mean's floor
        channel[k] = static_cast<std::uint8_t>(std::clamp(value, 0.0, 255.0));
    }
    return Color{channel[0], channel[1], channel[2]};
}

} // namespace cgfs
