#pragma once
// The scene as written, as exact rationals (docs/exact.md, "The scene as written").

#include "chapter02_basic/exact/written_scene.h"
#include "chapter02_basic/scene.h"

#include <gmpxx.h>

#include <array>
#include <vector>

namespace cgfs {

// The scene's numbers as exact rationals, in Scene's order (docs/exact.md, "The scene as
// written"): the decimals as written when there are any, else the doubles themselves.
struct ExactNumbers {
    mpq_class Vw, Vh, d;
    std::vector<std::array<mpq_class, 4>> spheres; // center x, y, z, then radius
};

// Throws std::invalid_argument as CheckExactScene does, and unless the decimals are those of
// the scene: one set per sphere, each decimal's nearest double the scene's.
ExactNumbers NumbersOf(const WrittenScene& written);

// Throws std::invalid_argument unless every number of the scene is finite and d > 0.
void CheckExactScene(const Scene& scene);

} // namespace cgfs
