#pragma once
// The report of one pixel as --probe prints it, in words and digits, whatever the arithmetic:
// the rounded variants' probe (variants/probe.h) and the exact one (exact_probe.h) both write
// it, so it lives with the lower of the two.

#include "common/color.h"

#include <string>
#include <vector>

namespace cgfs {

// A root as the probe reports it: its value, its region of Table 2-1, and Listing 2-4's test.
struct RootReport {
    std::string name; // "t1", "t2"; "t1, rounded" under exact
    std::string value, region, in_range;
};

// Listing 2-5's values for one sphere as the probe prints them, in the variant's own
// digits (rationals under exact).
struct SphereReport {
    std::string center, radius, color, CO, a, b, c, discriminant;
    std::string count;             // exact only: how many roots ("two", ...)
    std::vector<RootReport> roots; // t1, t2; none under exact when the ray misses
};

// Every value --probe prints for one pixel, which the probe's text and the window's
// strip both read.
struct ProbeReport {
    std::string variant;
    int Cw = 0, Ch = 0, Cx = 0, Cy = 0, Sx = 0, Sy = 0;
    std::string Vw, Vh, d;
    double fov_x = 0, fov_y = 0; // degrees
    std::string O, Vx, Vy, Vz, D, t_min, t_max;
    std::string discriminant_name; // "discriminant = b^2 - 4ac", or the stable form
    std::vector<SphereReport> spheres;
    int closest_sphere = -1; // -1 for NULL, the background
    std::string closest_t_name, closest_t;
    Color color;
};

// The digits that round-trip each type, whatever its width (max_digits10: 9 for float,
// 17 for double, 21 for x87's long double, 36 for a 128-bit quad).
std::string Num(float v);
std::string Num(double v);
std::string Num(long double v);
std::string Num(Color c);
// "(x, y, z)".
std::string Triple(const std::string& x, const std::string& y, const std::string& z);
// Listing 2-4's test of one root: a bare "yes" only when it became closest_t, else why it did not.
std::string InRange(bool in_range, bool closer, bool infinite);
// Table 2-1's region of a root in the book's words, from the signs of t and of t - 1.
// The table puts t = 1 between the camera and the plane; Listing 2-4's t_min keeps it.
std::string TableRegion(int sign_t, int sign_t_minus_1);

} // namespace cgfs
