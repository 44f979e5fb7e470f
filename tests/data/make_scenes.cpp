// Writes the exact-cost scenes (tests/exact/test_exact_cost.cpp and the cross-checks) into
// the folder given: thousands of spheres each, so made at build time rather than kept.
//   make_scenes DIR

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace {

// The shortest decimal that reads back as v, without a leading 0: "1", ".5", "-.25".
std::string Num(double v) {
    char text[64];
    const auto end = std::to_chars(text, text + sizeof text, v).ptr;
    std::string s(text, end);
    if (s.rfind("0.", 0) == 0)
        s.erase(0, 1);
    else if (s.rfind("-0.", 0) == 0)
        s.erase(1, 1);
    return s;
}

// A random number with three decimals, as a scene would write it.
std::string Num3(double v) {
    char text[64];
    std::snprintf(text, sizeof text, "%.3f", v);
    std::string s = text;
    while (s.back() == '0')
        s.pop_back();
    if (s.back() == '.')
        s.pop_back();
    return Num(std::stod(s));
}

struct Sphere {
    std::string x, y, z, r;
    int red, green, blue;
};

// Sphere i's color: distinct for neighbours, so that a wrong choice shows.
Sphere Colored(std::string x, std::string y, std::string z, std::string r, int i) {
    return {std::move(x),
            std::move(y),
            std::move(z),
            std::move(r),
            50 + 37 * i % 200,
            50 + 101 * i % 200,
            0};
}

void Write(const std::filesystem::path& dir, const std::string& name, const std::string& comment,
           double V, double d, const std::vector<Sphere>& spheres) {
    std::ofstream out(dir / (name + ".scene"));
    out << comment << "viewport_size = " << Num(V) << " x " << Num(V)
        << "\nprojection_plane_d = " << Num(d) << "\n";
    for (const Sphere& s : spheres)
        out << "sphere{center=(" << s.x << "," << s.y << "," << s.z << ")radius=" << s.r
            << " color=(" << s.red << "," << s.green << "," << s.blue << ")}\n";
    if (!out)
        throw std::runtime_error("cannot write " + (dir / (name + ".scene")).string());
}

// n spheres sharing a center, radii r, then each one ulp above (or below) the last.
std::vector<Sphere> Concentric(int n, double x, double y, double z, double r, bool up) {
    std::vector<Sphere> spheres;
    for (int i = 0; i < n; ++i) {
        spheres.push_back(Colored(Num(x), Num(y), Num(z), Num(r), i));
        r = std::nextafter(r, up ? 2 * r : 0.0);
    }
    return spheres;
}

// n spheres behind the camera, from a fixed seed, with `special` at index `at`.
std::vector<Sphere> NearPlane(int n, int at, const Sphere& special, std::uint64_t seed) {
    std::mt19937_64 random(seed);
    const auto uniform = [&](double lo, double hi) {
        return std::uniform_real_distribution<double>(lo, hi)(random);
    };
    std::vector<Sphere> spheres;
    for (int i = 0; i < n; ++i) {
        if (i == at) {
            spheres.push_back(special);
            continue;
        }
        const double z = -uniform(2, 100);
        spheres.push_back(Colored(Num3(uniform(-2, 2) * z), Num3(uniform(-2, 2) * z), Num3(z),
                                  Num3(uniform(0.05, 0.45) * -z), i));
    }
    return spheres;
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: make_scenes DIR\n";
        return 2;
    }
    try {
        const std::filesystem::path dir = argv[1];
        std::filesystem::create_directories(dir);
        const std::string cost = "# Exact-cost scene (tests/exact/test_exact_cost.cpp).\n";
        using std::numbers::pi;
        Write(dir, "concentric_ulp_10000",
              "# 10000 spheres sharing the center (0, 0, 3), radii 1, 1 + 1 ulp, ... (each one ulp "
              "above the\n# last): every later sphere is nearer by about 1e-16, beyond what double "
              "can tell apart.\n# Exact-cost scene (tests/exact/test_exact_cost.cpp): not one of "
              "the chapter's scenes.\n",
              1, 1, Concentric(10000, 0, 0, 3, 1, true));
        Write(dir, "concentric_ulp_1000_inside",
              "# 1000 spheres sharing the center (0, 0, 0.5), radii 4, 4 + 1 ulp, ...: the camera "
              "is inside\n# all of them, each sees its far root t1, and the first (smallest) is "
              "the nearest.\n" +
                  cost,
              2, 1, Concentric(1000, 0, 0, 0.5, 4, true));
        Write(dir, "concentric_ulp_3000_down",
              "# 3000 spheres sharing the center (0.5, -0.25, 5), radii 2, 2 - 1 ulp, ... (each "
              "one ulp\n# below the last): the first is the nearest, each later one farther by "
              "about 2e-16.\n" +
                  cost,
              1, 1, Concentric(3000, 0.5, -0.25, 5, 2, false));
        Write(dir, "full_mantissa_10000",
              "# 10000 spheres sharing the center (0.3, -1.3, 2.9), each coordinate a double with "
              "all 53\n# bits of its significand in use (0x1.3333333333333p-2, ...), radii "
              "sqrt(2) rounded,\n# then each one ulp above the last: every later sphere is nearer "
              "by about 1e-16.\n" +
                  cost,
              1, 1, Concentric(10000, 0.3, -1.3, 2.9, std::sqrt(2.0), true));
        Write(dir, "full_mantissa_1500_inside",
              "# 1500 spheres sharing a full-mantissa center, radii pi rounded, then each one ulp "
              "above the\n# last; the camera is inside all of them.\n" +
                  cost,
              std::sqrt(2.0), std::log(2.5),
              Concentric(1500, 1.0 / 3, -1.0 / 7, std::log(2.0), pi, true));
        Write(
            dir, "full_mantissa_4000_down",
            "# 4000 spheres sharing a full-mantissa center, radii e rounded, then each one ulp "
            "below the\n# last: the first is the nearest.\n" +
                cost,
            std::sqrt(3.0), 1,
            Concentric(4000, -std::sqrt(0.5), std::sqrt(1.0 / 3), 2 * pi, std::numbers::e, false));
        const auto special = [](std::string x, std::string y, std::string z, std::string r) {
            return Sphere{std::move(x), std::move(y), std::move(z), std::move(r), 200, 200, 255};
        };
        Write(dir, "near_plane_10000",
              "# A sphere of radius 1e15 whose surface touches the projection plane z = 1 at the "
              "center of\n# the view and stays within 1e-16 of it across the viewport (f(1) is "
              "within the double\n# filter's error on every pixel), then 9999 spheres behind the "
              "camera.\n" +
                  cost,
              1, 1,
              NearPlane(10000, 0, special("0", "0", "1000000000000001", "1000000000000000"), 1));
        Write(
            dir, "near_plane_2000_inside",
            "# A sphere of radius about 7e14 that holds the camera, its far surface almost the\n"
            "# projection plane (through z = 1.25 on the axis), among 1999 spheres behind\n# the "
            "camera. The plane is 1e-15 before that surface: f(1) is about -1.4, within the\n# "
            "double filter's error, and t1 - 1 is about 8e-16.\n" +
                cost,
            1, 1.249999999999999,
            NearPlane(2000, 1000, special("0", ".01", "-700000000000000", "700000000000001.2"), 2));
        Write(dir, "near_plane_5000_last",
              "# 4999 spheres behind the camera, then a sphere of radius about 3e14 with "
              "full-mantissa\n# numbers whose surface is almost the projection plane z = 0.75: "
              "the one pass of the filter\n# meets it last.\n" +
                  cost,
              1, 0.75,
              NearPlane(5000, 4999,
                        special(".1", "-.05", "300000000000000.8", "300000000000000.06"), 3));
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "make_scenes: error: " << e.what() << "\n";
        return 1;
    }
}
