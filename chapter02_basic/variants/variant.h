#pragma once
// The variants of the chapter's arithmetic: the scalar type of CanvasToViewport
// through TraceRay, and the formula for the roots (docs/precision.md).

#include "chapter02_basic/arithmetic/intersect_ray_sphere_stable.h"
#include "chapter02_basic/arithmetic/magnitude_range.h"
#include "chapter02_basic/exact/written_scene.h"
#include "chapter02_basic/parallel/render_control.h"
#include "chapter02_basic/scene.h"
#include "chapter02_basic/trace_ray.h"
#include "common/canvas.h"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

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
// What long double is on this machine, for the pages: "x87, 64-bit significand", "IEEE quad,
// 113-bit significand", "double itself, 53-bit significand" (macOS, Windows), or "N-bit
// significand".
std::string LongDoubleKind();
std::optional<Quadratic> ParseQuadratic(const std::string& text);

// The one place that lists the formulas: f.template operator()<T, Formula>() for the
// variant's scalar type and quadratic (BookQuadratic in trace_ray.h, StableQuadratic in
// arithmetic/intersect_ray_sphere_stable.h). exact has neither; its renders and probe go their own
// way.
template <typename F> decltype(auto) WithFormula(const Variant& variant, F&& f) {
    const auto with = [&]<typename T>() -> decltype(auto) {
        if (variant.quadratic == Quadratic::stable)
            return f.template operator()<T, StableQuadratic>();
        return f.template operator()<T, BookQuadratic>();
    };
    switch (variant.precision) {
    case Precision::float_:
        return with.template operator()<float>();
    case Precision::long_double:
        return with.template operator()<long double>();
    case Precision::double_:
        break;
    case Precision::exact:
        throw std::logic_error("the exact variant has no formula");
    }
    return with.template operator()<double>();
}

// Every variant, double/book first, in the accuracy study's order (the window has its own),
// for a long double of `long_double_digits` significand bits: where long double is double
// itself (53 bits: macOS, Windows), its rows would repeat double's and are left out.
std::vector<Variant> VariantsFor(int long_double_digits);
// VariantsFor this machine's long double.
const std::vector<Variant>& AllVariants();

// The magnitudes each precision handles (arithmetic/magnitude_range.h): DerivedRange<T> of its
// type (every finite double for exact, whose rationals neither overflow nor underflow).
MagnitudeRange DerivedRange(Precision precision);
// The range each precision promises and CheckRange enforces, inside DerivedRange.
MagnitudeRange StatedRange(Precision precision);

// Why the scene's magnitudes fall outside what the precision handles without
// overflow or underflow (naming the value and a precision that holds it), or
// nothing when they are inside.
std::optional<std::string> CheckRange(const Variant& variant, const Scene& scene);

// Listing 2-2 with the variant's arithmetic. Outside CheckRange the image may be
// wrong, but nothing crashes.
// With control, on control.threads threads, with progress and cancel; the image is
// the same for every thread count. exact renders the scene as written (the scene file's
// numbers; a scene built in code, its doubles); the others take the doubles.
void RenderVariant(const Variant& variant, const WrittenScene& scene, Canvas& canvas,
                   const RenderControl& control = {});

} // namespace cgfs
