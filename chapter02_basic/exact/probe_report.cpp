#include "chapter02_basic/exact/probe_report.h"

#include <cstdio>
#include <limits>

namespace cgfs {

namespace {

template <typename T> std::string RoundTrip(T v) {
    char s[96];
    std::snprintf(s, sizeof s, "%.*Lg", std::numeric_limits<T>::max_digits10,
                  static_cast<long double>(v));
    return s;
}
} // namespace

std::string Num(float v) {
    return RoundTrip(v);
}
std::string Num(double v) {
    return RoundTrip(v);
}
std::string Num(long double v) {
    return RoundTrip(v);
}

// Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "(" + string.
std::string Triple(const std::string& x, const std::string& y, const std::string& z) {
    std::string s = "(";
    s.append(x).append(", ").append(y).append(", ").append(z).append(")");
    return s;
}

std::string Num(Color c) {
    return Triple(std::to_string(c.r), std::to_string(c.g), std::to_string(c.b));
}

std::string InRange(bool in_range, bool closer, bool infinite) {
    if (!in_range)
        return "no";
    if (closer)
        return "yes";
    return infinite ? "yes, but inf is never < closest_t: no hit" : "yes, but not < closest_t";
}

std::string TableRegion(int sign_t, int sign_t_minus_1) {
    if (sign_t < 0)
        return "t < 0: behind the camera";
    if (sign_t_minus_1 < 0)
        return "0 <= t <= 1: between the camera and the projection plane";
    if (sign_t_minus_1 == 0)
        return "t = 1: on the projection plane (0 <= t <= 1; t_min = 1 keeps it)";
    return "t > 1: in front of the projection plane";
}

} // namespace cgfs
