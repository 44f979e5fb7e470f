#include "bench/performance/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace cgfs::performance {

std::string Fixed(double v, int digits) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", digits, v);
    return text;
}

// A ratio as the page shows it: 3 significant digits.
std::string Ratio(double v) {
    return Fixed(v, v >= 100 ? 0 : v >= 10 ? 1 : v >= 1 ? 2 : 3) + "x";
}

std::string Ms(double v) {
    return Fixed(v, v >= 1000 ? 0 : v >= 100 ? 1 : v >= 1 ? 2 : 3);
}

// A log-log line plot as an SVG document, decades marked on both axes.
std::string Plot(const std::string& title, const std::string& x_label, const std::string& y_label,
                 const std::vector<Series>& series, bool log_y) {
    const double W = 640, H = 400, left = 70, right = 190, top = 40, bottom = 50;
    double x0 = 1e300, x1 = 0, y0 = 1e300, y1 = 0;
    for (const Series& s : series)
        for (auto [x, y] : s.points) {
            if (!std::isfinite(y))
                continue; // a value the page does not show
            x0 = std::min(x0, x), x1 = std::max(x1, x);
            y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
    const double lx0 = std::floor(std::log10(x0)), lx1 = std::ceil(std::log10(x1));
    const double ly0 = log_y ? std::floor(std::log10(y0)) : 0,
                 ly1 = log_y ? std::ceil(std::log10(y1)) : std::ceil(y1);
    const auto X = [&](double x) {
        return left + (std::log10(x) - lx0) / std::max(1.0, lx1 - lx0) * (W - left - right);
    };
    const auto Y = [&](double y) {
        const double v = log_y ? std::log10(y) : y;
        return H - bottom - (v - ly0) / std::max(1.0, ly1 - ly0) * (H - top - bottom);
    };
    std::ostringstream svg;
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
        << "\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"12\">\n"
        << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
        << "<text x=\"" << left << "\" y=\"22\" font-size=\"14\">" << title << "</text>\n";
    for (double e = lx0; e <= lx1; ++e)
        svg << "<line x1=\"" << X(std::pow(10, e)) << "\" y1=\"" << top << "\" x2=\""
            << X(std::pow(10, e)) << "\" y2=\"" << H - bottom << "\" stroke=\"#ddd\"/>\n"
            << "<text x=\"" << X(std::pow(10, e)) << "\" y=\"" << H - bottom + 16
            << "\" text-anchor=\"middle\">"
            << (e < 4 ? Fixed(std::pow(10, e), 0) : "1e" + Fixed(e, 0)) << "</text>\n";
    for (double e = ly0; e <= ly1; ++e) {
        const double v = log_y ? std::pow(10, e) : e;
        svg << "<line x1=\"" << left << "\" y1=\"" << Y(v) << "\" x2=\"" << W - right << "\" y2=\""
            << Y(v) << "\" stroke=\"#ddd\"/>\n"
            << "<text x=\"" << left - 6 << "\" y=\"" << Y(v) + 4 << "\" text-anchor=\"end\">"
            << (log_y ? (e >= 0 ? Fixed(v, 0) : Fixed(v, static_cast<int>(-e))) : Fixed(v, 0))
            << "</text>\n";
    }
    svg << "<text x=\"" << (left + W - right) / 2 << "\" y=\"" << H - 12
        << "\" text-anchor=\"middle\">" << x_label << "</text>\n"
        << "<text transform=\"translate(16," << (top + H - bottom) / 2
        << ") rotate(-90)\" text-anchor=\"middle\">" << y_label << "</text>\n";
    static const char* const kColors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd"};
    for (std::size_t k = 0; k < series.size(); ++k) {
        const char* color = kColors[k % 5];
        svg << "<polyline fill=\"none\" stroke=\"" << color << "\" stroke-width=\"2\" points=\"";
        for (auto [x, y] : series[k].points)
            if (std::isfinite(y))
                svg << X(x) << "," << Y(y) << " ";
        svg << "\"/>\n";
        for (auto [x, y] : series[k].points)
            if (std::isfinite(y))
                svg << "<circle cx=\"" << X(x) << "\" cy=\"" << Y(y) << "\" r=\"3\" fill=\""
                    << color << "\"/>\n";
        svg << "<line x1=\"" << W - right + 12 << "\" y1=\"" << top + 20 * k + 10 << "\" x2=\""
            << W - right + 32 << "\" y2=\"" << top + 20 * k + 10 << "\" stroke=\"" << color
            << "\" stroke-width=\"2\"/>\n<text x=\"" << W - right + 38 << "\" y=\""
            << top + 20 * k + 14 << "\">" << series[k].name << "</text>\n";
    }
    svg << "</svg>\n";
    return svg.str();
}
} // namespace cgfs::performance
