#pragma once
// What a Chapter 2 scene holds, and nothing more: the viewport, the projection
// plane's distance, the background, and spheres with center, radius and color.

#include "common/color.h"

#include <glm/vec3.hpp>

#include <vector>

namespace cgfs {

struct Sphere {
    glm::dvec3 center;
    double radius;
    Color color;
};

struct Scene {
    double Vw = 1, Vh = 1; // viewport_size = Vw x Vh
    double d = 1;          // projection_plane_d
    Color background_color{255, 255, 255};
    std::vector<Sphere> spheres;
};

// The scene of Figure 2-10, in the book's order: red, blue, green.
inline Scene Figure2_10Scene() {
    Scene scene;
    scene.spheres = {
        {{0, -1, 3}, 1, {255, 0, 0}}, // Red
        {{2, 0, 4}, 1, {0, 0, 255}},  // Blue
        {{-2, 0, 4}, 1, {0, 255, 0}}, // Green
    };
    return scene;
}

} // namespace cgfs
