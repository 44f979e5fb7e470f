#pragma once
// Numbers as the performance page writes them, and its plots.

#include <string>
#include <utility>
#include <vector>

namespace cgfs::performance {

std::string Fixed(double v, int digits);
// A ratio as the page shows it: 3 significant digits and an x.
std::string Ratio(double v);
// Milliseconds with 3 or 4 significant digits.
std::string Ms(double v);

struct Series {
    std::string name;
    std::vector<std::pair<double, double>> points; // (x, y), both > 0
};

// A log-log line plot as an SVG document, decades marked on both axes (log_y false: a linear
// y axis); points that are not finite are left out.
std::string Plot(const std::string& title, const std::string& x_label, const std::string& y_label,
                 const std::vector<Series>& series, bool log_y = true);

} // namespace cgfs::performance
