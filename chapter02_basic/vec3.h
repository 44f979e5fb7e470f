#pragma once
// Points and directions are GLM vectors of the chosen scalar type T
// (double by default, as in the book's demo).

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace cgfs {

template <typename T> using Vec3 = glm::vec<3, T, glm::defaultp>;

using glm::dot;

} // namespace cgfs
