#pragma once
// The window's live controls, apart from SDL so that tests can check them:
// which variant a key switches to, and what the title says.

#include "scene.h"
#include "variants/variant.h"

#include <optional>
#include <string>

namespace cgfs {

inline constexpr const char* kWindowTitle =
    "Computer Graphics from Scratch - Chapter 2: Basic Raytracing";

// P: the next precision (float, double, long-double, exact, around) whose
// range holds the scene; F: the other formula for the roots.
Variant NextPrecision(const Variant& variant, const Scene& scene);
Variant NextQuadratic(const Variant& variant);

// "<kWindowTitle> | <variant> <ms> ms | <what is under the mouse>"
std::string WindowTitle(const Variant& variant, double render_ms, const std::string& under_mouse);

} // namespace cgfs
