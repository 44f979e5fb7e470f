#include "chapter02_basic/program/live.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

namespace cgfs {

Variant NextPrecision(const Variant& variant, const Scene& scene) {
    const Precision order[] = {Precision::float_, Precision::double_, Precision::long_double,
                               Precision::exact};
    int i = 0;
    while (order[i] != variant.precision)
        ++i;
    Variant next = variant;
    for (int step = 1; step <= 4; ++step) {
        next.precision = order[(i + step) % 4];
        if (!CheckRange(next, scene))
            return next;
    }
    return variant;
}

Variant NextQuadratic(const Variant& variant) {
    if (variant.precision == Precision::exact)
        return variant; // the exact image has no formula
    Variant next = variant;
    next.quadratic = variant.quadratic == Quadratic::book ? Quadratic::stable : Quadratic::book;
    return next;
}

namespace {

std::string Fixed(double v, int digits) {
    char s[64];
    std::snprintf(s, sizeof s, "%.*f", digits, v);
    return s;
}

} // namespace

std::string WindowTitle(const Variant& variant, double render_ms) {
    return "Chapter 2: Basic Raytracing | " + Name(variant) + " | " + Fixed(render_ms, 1) + " ms";
}

std::vector<std::string> StripLines(const StripState& s) {
    const double mrays = s.render_ms > 0 ? s.rays / (s.render_ms * 1000) : 0;
    std::vector<std::string> lines = {s.scene_name + " | " + Name(s.variant) + " | view " +
                                          Name(s.view) + " | " + Fixed(s.render_ms, 1) + " ms, " +
                                          Fixed(mrays, 1) + " Mrays/s",
                                      Legend(s.view, s.stats)};
    if (!s.error.empty())
        lines.push_back(s.error);
    lines.insert(lines.end(), s.probe.begin(), s.probe.end());
    lines.push_back("keys: V view  P precision  F formula  R reload  S save  Q quit");
    return lines;
}

std::vector<std::string> StripProbe(const std::string& probe_text) {
    // "name    value" lines; a sphere's lines are indented under "sphere  N".
    std::map<std::string, std::string> top;
    std::vector<std::map<std::string, std::string>> spheres;
    std::istringstream in(probe_text);
    constexpr std::size_t kValueColumn = 36; // where --probe's values start
    for (std::string line; std::getline(in, line);) {
        if (line.size() <= kValueColumn)
            continue;
        const std::string value = line.substr(kValueColumn);
        const bool indented = line.rfind("  ", 0) == 0;
        std::string name = line.substr(indented ? 2 : 0, kValueColumn - (indented ? 2 : 0));
        name = name.substr(0, std::min({name.find(" ="), name.find(','), name.find("  ")}));
        if (!indented && name == "sphere")
            spheres.emplace_back();
        else if (indented && !spheres.empty())
            spheres.back().emplace(name, value);
        else
            top.emplace(name, value);
    }
    std::vector<std::string> lines = {
        "C = (" + top["C_x"] + ", " + top["C_y"] + ")  V = (" + top["V_x"] + ", " + top["V_y"] +
        ", " + top["V_z"] + ")  FOV " + Fixed(std::strtod(top["FOV_x"].c_str(), nullptr), 2) +
        " x " + Fixed(std::strtod(top["FOV_y"].c_str(), nullptr), 2) + " degrees"};
    // "NULL (background)" when TraceRay chose no sphere.
    const std::string& closest = top["closest_sphere"];
    const int chosen = !closest.empty() && std::isdigit(static_cast<unsigned char>(closest[0]))
                           ? std::atoi(closest.c_str())
                           : -1;
    if (chosen < 0 || chosen >= static_cast<int>(spheres.size())) {
        lines.push_back("TraceRay: background, no root in [t_min, t_max]; color " + top["color"]);
        return lines;
    }
    auto& s = spheres[static_cast<std::size_t>(chosen)];
    lines.push_back("sphere " + std::to_string(chosen) + ": a = " + s["a"] + "  b = " + s["b"] +
                    "  c = " + s["c"] + "  discriminant = " + s["discriminant"]);
    lines.push_back("t1 = " + s["t1"] + "  t2 = " + s["t2"] + "  color " + top["color"]);
    return lines;
}

FileWatch::FileWatch(std::string path, Clock::duration settle)
    : path_(std::move(path)), settle_(settle), loaded_(Read()), seen_(loaded_) {}

FileWatch::Signature FileWatch::Read() const {
    struct stat info {};
    if (::stat(path_.c_str(), &info) != 0)
        return {};
    return {true,
            info.st_dev,
            info.st_ino,
            info.st_size,
            static_cast<long>(info.st_mtim.tv_sec),
            static_cast<long>(info.st_mtim.tv_nsec)};
}

bool FileWatch::Poll(Clock::time_point now) {
    const Signature current = Read();
    if (!(current == seen_)) {
        seen_ = current;
        seen_at_ = now;
        return false;
    }
    if (!current.exists || current == loaded_ || now - seen_at_ < settle_)
        return false;
    loaded_ = current;
    return true;
}

} // namespace cgfs
