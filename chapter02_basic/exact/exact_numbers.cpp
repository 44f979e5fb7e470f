#include "chapter02_basic/exact/exact_numbers.h"

#include "chapter02_basic/exact/rational.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

namespace cgfs {

void CheckExactScene(const Scene& scene) {
    auto finite = [](double v, const char* what) {
        if (!std::isfinite(v))
            throw std::invalid_argument(std::string("the exact image needs finite numbers; ") +
                                        what + " is " + std::to_string(v));
    };
    finite(scene.Vw, "the viewport width");
    finite(scene.Vh, "the viewport height");
    finite(scene.d, "projection_plane_d");
    for (const Sphere& sphere : scene.spheres) {
        finite(sphere.center.x, "a sphere's center x");
        finite(sphere.center.y, "a sphere's center y");
        finite(sphere.center.z, "a sphere's center z");
        finite(sphere.radius, "a sphere's radius");
    }
    if (!(scene.d > 0))
        throw std::invalid_argument("the exact image needs projection_plane_d > 0");
}

namespace {

// A decimal too large or too small for any finite nonzero double, or of too many digits to
// hold: none is the decimal of a scene double, so its rational need not be made.
bool BeyondDoubles(const Decimal& decimal) {
    const long digits = static_cast<long>(decimal.significand.size());
    return !decimal.significand.empty() &&
           (digits + decimal.exponent > 330 || digits + decimal.exponent < -345 ||
            digits > (1L << 24));
}

// The written value, after checking that the scene's double is its nearest.
mpq_class Written(const Decimal& decimal, double v, const std::string& what) {
    if (!BeyondDoubles(decimal)) {
        mpq_class q = Rational(decimal);
        if (NearestDouble(q) == v)
            return q;
    }
    char shortest[32];
    const auto end = std::to_chars(shortest, shortest + sizeof shortest, v).ptr;
    throw std::invalid_argument("the scene's decimals are not its numbers: " + what + " " +
                                std::string(shortest, end) + " is not its decimal rounded");
}

} // namespace

ExactNumbers NumbersOf(const WrittenScene& written) {
    const Scene& scene = written.scene;
    const SceneDecimals* decimals = written.decimals ? &*written.decimals : nullptr;
    CheckExactScene(scene);
    if (decimals != nullptr && decimals->spheres.size() != scene.spheres.size())
        throw std::invalid_argument("the scene's decimals are not its numbers: " +
                                    std::to_string(decimals->spheres.size()) + " spheres, not " +
                                    std::to_string(scene.spheres.size()));
    const auto number = [&](double v, const Decimal* written, const std::string& what) {
        return written != nullptr ? Written(*written, v, what) : mpq_class(v);
    };
    ExactNumbers numbers{number(scene.Vw, decimals ? &decimals->Vw : nullptr, "viewport_size Vw"),
                         number(scene.Vh, decimals ? &decimals->Vh : nullptr, "viewport_size Vh"),
                         number(scene.d, decimals ? &decimals->d : nullptr, "projection_plane_d"),
                         {}};
    static const char* const kNames[4] = {" center x", " center y", " center z", " radius"};
    for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
        const Sphere& s = scene.spheres[i];
        const double values[4] = {s.center.x, s.center.y, s.center.z, s.radius};
        std::array<mpq_class, 4> sphere;
        for (std::size_t k = 0; k < 4; ++k)
            sphere[k] = number(values[k], decimals ? &decimals->spheres[i][k] : nullptr,
                               "sphere " + std::to_string(i) + kNames[k]);
        numbers.spheres.push_back(std::move(sphere));
    }
    return numbers;
}
} // namespace cgfs
