#pragma once
// The variants of the chapter's arithmetic: the scalar type of CanvasToViewport
// through TraceRay, and the formula for the roots (docs/accuracy.md).

#include "canvas.h"
#include "scene.h"

#include <optional>
#include <string>

namespace cgfs {

enum class Precision { float_, double_, long_double, exact };
enum class Quadratic { book, stable };

struct Variant {
    Precision precision = Precision::double_;
    Quadratic quadratic = Quadratic::book; // ignored by exact, which has no formula
    friend bool operator==(const Variant&, const Variant&) = default;
};

// "float", "double", "long-double", "exact"; "book", "stable".
std::string Name(Precision precision);
std::string Name(Quadratic quadratic);
// "double/book", ..., "exact".
std::string Name(const Variant& variant);
std::optional<Precision> ParsePrecision(const std::string& text);
std::optional<Quadratic> ParseQuadratic(const std::string& text);

// Every variant, in the order the window cycles them and the study lists them.
const std::vector<Variant>& AllVariants();

// Why the scene's magnitudes fall outside what the precision handles without
// overflow or underflow (naming the value and a precision that holds it), or
// nothing when they are inside.
std::optional<std::string> CheckRange(const Variant& variant, const Scene& scene);

// Listing 2-2 with the variant's arithmetic.
void RenderVariant(const Variant& variant, const Scene& scene, Canvas& canvas);

} // namespace cgfs
